# safeite::bo: acquisition functions over a finite candidate set (UCB, EI, PF, ECI, EHVI), argmax with
# deterministic tie-breaking and exclusion masks, Pareto-front and hypervolume utilities.
safeite_add_library(NAME bo
  SOURCES normal.cpp ucb.cpp expected_improvement.cpp incumbent.cpp feasibility.cpp constrained_ei.cpp
          argmax.cpp pareto.cpp ehvi.cpp risk_budget.cpp safeopt.cpp
  DEPS safeite::gp safeite::core Eigen3::Eigen)
