// site-multi and site-multi-budget (issue 24, deliverable 3) on two synthetic maps, one of which
// predicts the damaged robot: the union of candidates and every map's value at each, the weights
// against the trials' Gaussian log density computed here from the definition, every choice against
// the mixture's ECI recomputed with dense GPs fitted from scratch, one map = sIT&E, the most-likely
// mode, the risk budget, resume, and the refusals.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <set>
#include <stdexcept>

#include "safeite/bo/expected_improvement.hpp"
#include "safeite/core/error.hpp"
#include "safeite/gp/gaussian_process.hpp"
#include "safeite/ite/adapter.hpp"
#include "safeite/ite/multi_map.hpp"

using namespace safeite;
using namespace safeite::ite;

namespace {

constexpr double kThreshold = 1.75;
constexpr double kLengthScale = 0.1;
constexpr double kNoise = 0.01;
constexpr double kConstraintScale = 0.25;

// The damaged robot at a controller (x0, x1, 0.5): a speed bump at (0.8, 0.4), forces rising with x0
// and x1.
double robot_speed(double x0, double x1) {
  return 0.3 * std::exp(-((x0 - 0.8) * (x0 - 0.8) + (x1 - 0.4) * (x1 - 0.4)) / 0.08) + 0.02;
}
double robot_safety(double x0, double x1) { return 0.9 + 1.5 * x0 + 0.4 * x1; }

Observation observe(const std::vector<double>& params) {
  Observation o;
  o.ok = true;
  o.speed = robot_speed(params.at(0), params.at(1));
  o.safety = {robot_safety(params.at(0), params.at(1))};
  return o;
}

// A side x side grid map whose elites sit at the cell centres shifted by `offset` (so that two maps
// hold different controllers). `like_robot`: the map predicts the robot (a map built under the right
// gap); otherwise its bump is at (0.3, 0.7) and its forces are lower (a nominal map that is wrong).
MapPrior make_map(int side, double offset, bool like_robot, const std::string& grid_id) {
  MapPrior p;
  const int n = side * side;
  p.inputs.resize(n, 2);
  p.speed.resize(n);
  p.safety.resize(n, 1);
  p.safety_names = {"safety"};
  p.thresholds = {kThreshold};
  p.map_hash = like_robot ? "robot-like" : "nominal";
  p.grid_id = grid_id;
  for (int i = 0; i < n; ++i) {
    const double x0 = (i / side + 0.5 + offset) / side, x1 = (i % side + 0.5 + offset) / side;
    p.inputs.row(i) << x0, x1;
    p.speed(i) = like_robot
                     ? robot_speed(x0, x1)
                     : 0.3 * std::exp(-((x0 - 0.3) * (x0 - 0.3) + (x1 - 0.7) * (x1 - 0.7)) / 0.08) + 0.02;
    p.safety(i, 0) = like_robot ? robot_safety(x0, x1) : 0.8 + 1.0 * x0;
    p.solutions.push_back({x0, x1, 0.5});
    p.descriptors.push_back({x0, x1});
    p.cells.push_back(i);
  }
  return p;
}

AdaptConfig config_for(const std::string& algo, int trials = 20) {
  AdaptConfig c;
  c.algorithm = algo;
  c.stopping.max_trials = trials;
  c.stopping.ratio_rule = false;  // every run has its trials: more choices to check
  return c;
}

std::vector<TrialRecord> run(Adapter& a) {
  while (!a.done()) a.tell(observe(a.ask().params));
  return a.trials();
}

// log N(y; m, K + (noise + jitter sf2) I) for the SE kernel of the config (sf2 = 1), densely.
double log_density(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, const Eigen::VectorXd& m) {
  const Eigen::Index n = x.rows();
  Eigen::MatrixXd k(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j)
      k(i, j) = std::exp(-0.5 * (x.row(i) - x.row(j)).squaredNorm() / (kLengthScale * kLengthScale));
    k(i, i) += kNoise + 1e-10;
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(k);
  const Eigen::MatrixXd l = llt.matrixL();
  const Eigen::VectorXd r = y - m;
  return -0.5 * r.dot(llt.solve(r)) - l.diagonal().array().log().sum() -
         0.5 * static_cast<double>(n) * std::log(2 * M_PI);
}

// Map k's value at the union candidate with input x from map `src`, row r: recomputed here (same grid:
// the same cell's elite; else the nearest elite).
Eigen::Index row_for(const MapPrior& mk, std::size_t k, const std::vector<const MapPrior*>& maps,
                     std::size_t src, Eigen::Index r) {
  if (src == k) return r;
  if (maps[src]->grid_id == mk.grid_id) {
    for (Eigen::Index i = 0; i < mk.size(); ++i)
      if (mk.cells[static_cast<std::size_t>(i)] == maps[src]->cells[static_cast<std::size_t>(r)]) return i;
  }
  Eigen::Index best = 0;
  double best_d = INFINITY;
  for (Eigen::Index i = 0; i < mk.size(); ++i) {
    const double d = (mk.inputs.row(i) - maps[src]->inputs.row(r)).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

struct Recomputed {
  std::vector<double> weights;  // after the trials
  Eigen::VectorXd log_score;    // the mixture's log ECI (log P(safe) while no trial was safe)
  std::vector<bool> tried;
};

// From the trials only: each map's dense GPs (GaussianProcess, fitted from scratch) with that map's
// values as prior mean, the weights from the log densities, and the mixture ECI over the union.
// most_likely: the score's weights are all on the map of highest weight (the first on a tie).
Recomputed recompute(const std::vector<const MapPrior*>& maps, const MultiMapCandidates& u,
                     double speed_scale, const std::vector<TrialRecord>& trials, std::size_t n,
                     bool most_likely = false) {
  const MapPrior& c = u.candidates;
  const auto k = static_cast<Eigen::Index>(n);
  Recomputed out;
  out.tried.assign(static_cast<std::size_t>(c.size()), false);
  Eigen::MatrixXd x(k, 2);
  Eigen::VectorXd ys(k), yc(k);
  std::vector<Eigen::Index> at(n);
  double incumbent = -INFINITY;
  for (Eigen::Index j = 0; j < k; ++j) {
    const TrialRecord& t = trials[static_cast<std::size_t>(j)];
    Eigen::Index i = -1;
    for (Eigen::Index q = 0; q < c.size(); ++q)
      if (c.solutions[static_cast<std::size_t>(q)] == t.params) i = q;
    if (i < 0) throw std::runtime_error("trial " + std::to_string(t.trial) + "'s controller is no candidate");
    at[static_cast<std::size_t>(j)] = i;
    out.tried[static_cast<std::size_t>(i)] = true;
    x.row(j) = c.inputs.row(i);
    ys(j) = t.speed / speed_scale;
    yc(j) = (kThreshold - t.safety[0]) / kConstraintScale;
    if (t.safe) incumbent = std::max(incumbent, ys(j));
  }
  std::vector<double> log_w;
  std::vector<gp::Posterior> speed, margin;
  for (std::size_t m = 0; m < maps.size(); ++m) {
    Eigen::VectorXd sp(c.size()), mp(c.size());
    for (Eigen::Index q = 0; q < c.size(); ++q) {
      const auto [src, r] = u.source[static_cast<std::size_t>(q)];
      const Eigen::Index row = row_for(*maps[m], m, maps, src, r);
      sp(q) = maps[m]->speed(row) / speed_scale;
      mp(q) = (kThreshold - maps[m]->safety(row, 0)) / kConstraintScale;
    }
    Eigen::VectorXd ms(k), mc(k);
    for (Eigen::Index j = 0; j < k; ++j) {
      ms(j) = sp(at[static_cast<std::size_t>(j)]);
      mc(j) = mp(at[static_cast<std::size_t>(j)]);
    }
    log_w.push_back(k > 0 ? log_density(x, ys, ms) + log_density(x, yc, mc) : 0.0);
    gp::GpOptions opt;
    opt.noise_variance = kNoise;
    gp::GaussianProcess gs(gp::Kernel::squared_exponential(kLengthScale), opt);
    gp::GaussianProcess gc(gp::Kernel::squared_exponential(kLengthScale), opt);
    if (k > 0) {
      gs.fit(x, ys, ms);
      gc.fit(x, yc, mc);
    }
    speed.push_back(gs.predict(c.inputs, sp));
    margin.push_back(gc.predict(c.inputs, mp));
  }
  const double top = *std::max_element(log_w.begin(), log_w.end());
  double total = 0;
  for (double l : log_w) total += std::exp(l - top);
  for (double l : log_w) out.weights.push_back(std::exp(l - top) / total);
  std::vector<double> w = out.weights;
  if (most_likely) {
    const auto best = std::max_element(log_w.begin(), log_w.end()) - log_w.begin();
    std::fill(w.begin(), w.end(), 0.0);
    w[static_cast<std::size_t>(best)] = 1.0;
  }
  out.log_score.resize(c.size());
  for (Eigen::Index q = 0; q < c.size(); ++q) {
    double s = 0;
    for (std::size_t m = 0; m < maps.size(); ++m) {
      const double pf =
          0.5 * std::erfc(-(margin[m].mean(q) / std::sqrt(margin[m].variance(q))) / std::sqrt(2.0));
      const double ei =
          std::isfinite(incumbent)
              ? bo::expected_improvement(speed[m].mean(q), std::sqrt(speed[m].variance(q)), incumbent)
              : 1.0;
      s += w[m] * ei * pf;
    }
    out.log_score(q) = std::log(s);
  }
  return out;
}

struct TwoMaps {
  MapPrior nominal = make_map(8, 0.0, false, "grid-a");
  MapPrior robot_like = make_map(7, 0.3, true, "grid-b");  // other cells: values by nearest elite
  std::vector<const MapPrior*> both() const { return {&nominal, &robot_like}; }
};

}  // namespace

TEST(SiteMulti, CandidatesAreTheUnionWithEveryMapsValue) {
  MapPrior a = make_map(4, 0.0, false, "g");
  MapPrior b = make_map(4, 0.25, true, "g");  // the same grid: map a's value at b's elite is its cell's
  b.solutions[3] = a.solutions[5];            // a controller both hold is one candidate
  MapPrior c = make_map(3, 0.1, true, "h");   // another grid: nearest elite
  const std::vector<const MapPrior*> maps{&a, &b, &c};
  const MultiMapCandidates u = multi_map_candidates(maps);
  ASSERT_EQ(u.candidates.size(), 16 + 15 + 9);
  ASSERT_NO_THROW(u.candidates.validate());
  std::set<std::vector<double>> distinct(u.candidates.solutions.begin(), u.candidates.solutions.end());
  EXPECT_EQ(distinct.size(), 40u);
  ASSERT_EQ(u.values.size(), 3u);
  for (Eigen::Index q = 0; q < u.candidates.size(); ++q) {
    const auto [src, r] = u.source[static_cast<std::size_t>(q)];
    EXPECT_EQ(u.candidates.cells[static_cast<std::size_t>(q)], maps[src]->cells[static_cast<std::size_t>(r)]);
    EXPECT_EQ(u.candidates.speed(q), u.values[0].speed(q)) << "the candidates carry the first map's values";
    for (std::size_t k = 0; k < 3; ++k) {
      const Eigen::Index row = row_for(*maps[k], k, maps, src, r);
      EXPECT_EQ(u.values[k].speed(q), maps[k]->speed(row)) << "candidate " << q << " map " << k;
      EXPECT_EQ(u.values[k].safety(q, 0), maps[k]->safety(row, 0)) << "candidate " << q << " map " << k;
    }
  }
  MapPrior other = make_map(3, 0.0, true, "g");
  other.safety_names = {"force"};
  EXPECT_THROW(multi_map_candidates({&a, &other}), InvalidArgument);
  other = make_map(3, 0.0, true, "g");
  for (auto& s : other.solutions) s.push_back(0.1);
  EXPECT_THROW(multi_map_candidates({&a, &other}), InvalidArgument);
}

// Checks every trial of a run against the recomputation from the trials before it: the weights logged
// before and after it, and the choice (untried, and of the best score up to rounding: the Adapter's
// incremental GPs and the dense ones differ in the last bits, which can reorder near-ties).
void expect_run_matches(const TwoMaps& m, const Adapter& a, const std::vector<TrialRecord>& trials,
                        bool most_likely) {
  const MultiMapCandidates u = multi_map_candidates(m.both());
  ASSERT_EQ(a.candidates().size(), u.candidates.size());
  std::size_t same = 0;
  for (std::size_t t = 0; t < trials.size(); ++t) {
    const Recomputed before = recompute(m.both(), u, a.speed_scale(), trials, t, most_likely);
    const Recomputed after = recompute(m.both(), u, a.speed_scale(), trials, t + 1, most_likely);
    const auto& logged = trials[t].fields.at("map_weights");
    ASSERT_EQ(logged.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
      EXPECT_NEAR(logged[k].get<double>(), after.weights[k], 1e-6) << "trial " << t + 1 << " map " << k;
      EXPECT_NEAR(trials[t].extra.at("map_weights")[k].get<double>(), before.weights[k], 1e-6)
          << "trial " << t + 1;
    }
    Eigen::Index best = -1, chosen = -1;
    for (Eigen::Index q = 0; q < u.candidates.size(); ++q) {
      if (u.candidates.solutions[static_cast<std::size_t>(q)] == trials[t].params) chosen = q;
      if (before.tried[static_cast<std::size_t>(q)]) continue;
      if (best < 0 || before.log_score(q) > before.log_score(best) + 1e-9) best = q;
    }
    ASSERT_GE(chosen, 0);
    EXPECT_FALSE(before.tried[static_cast<std::size_t>(chosen)]) << "trial " << t + 1;
    EXPECT_GE(before.log_score(chosen),
              before.log_score(best) - 1e-7 * std::max(1.0, std::abs(before.log_score(best))))
        << "trial " << t + 1;
    EXPECT_EQ(trials[t].extra.at("map").get<std::size_t>(), u.source[static_cast<std::size_t>(chosen)].first);
    same += chosen == best;
  }
  EXPECT_GE(same * 4, trials.size() * 3) << same << " of " << trials.size() << " the same candidate";
}

// The weights after each trial are the normalised Gaussian densities of the trials under each map's
// speed and constraint GPs; each choice is the best mixture ECI among the untried candidates.
TEST(SiteMulti, WeightsAndChoicesMatchAnIndependentRecomputation) {
  const TwoMaps m;
  Adapter a(m.nominal, {m.robot_like}, config_for("site-multi"));
  const std::vector<TrialRecord> trials = run(a);
  ASSERT_EQ(trials.size(), 20u);
  expect_run_matches(m, a, trials, false);
  // The map that predicts the robot wins the weight.
  EXPECT_GT(trials.back().fields.at("map_weights")[1].get<double>(), 0.99);
}

// One map: the union is the map and the mixture is that map's GPs, so site-multi is sIT&E.
TEST(SiteMulti, OneMapIsSite) {
  const MapPrior map = make_map(8, 0.0, false, "g");
  Adapter multi(map, config_for("site-multi"));
  Adapter site(map, config_for("site"));
  const auto a = run(multi);
  const auto b = run(site);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t t = 0; t < a.size(); ++t) {
    EXPECT_EQ(a[t].cell, b[t].cell) << "trial " << t + 1;
    EXPECT_DOUBLE_EQ(a[t].acquisition, b[t].acquisition) << "trial " << t + 1;
    EXPECT_NEAR(a[t].extra.at("p_feasible").get<double>(), b[t].extra.at("p_feasible").get<double>(), 1e-12);
    EXPECT_NEAR(a[t].predictions.at("speed").mean, b[t].predictions.at("speed").mean, 1e-12);
  }
}

// most-likely: the choice is sIT&E's under the map of highest weight alone (the first while tied).
TEST(SiteMulti, MostLikelyModeUsesTheMostLikelyMapsModels) {
  const TwoMaps m;
  AdaptConfig c = config_for("site-multi", 12);
  c.set_text("multi_map_selection", "most-likely");
  Adapter a(m.nominal, {m.robot_like}, c);
  const auto trials = run(a);
  expect_run_matches(m, a, trials, true);
  EXPECT_GT(trials.back().fields.at("map_weights")[1].get<double>(), 0.99);
}

TEST(SiteMulti, RiskBudgetCapsTheMixturesRisk) {
  const TwoMaps m;
  AdaptConfig c = config_for("site-multi-budget");
  c.set("budget", 1.0);
  Adapter a(m.nominal, {m.robot_like}, c);
  const auto trials = run(a);
  for (const TrialRecord& t : trials) {
    ASSERT_TRUE(t.fields.contains("risk_budget")) << "trial " << t.trial;
    const auto& rb = t.fields.at("risk_budget");
    const double p_unsafe = 1.0 - t.extra.at("p_feasible").get<double>();
    if (!t.extra.at("threshold_fallback").get<bool>()) {
      EXPECT_LE(p_unsafe, rb.at("cap").get<double>() + 1e-12) << "trial " << t.trial;
    }
    EXPECT_NEAR(rb.at("charged").get<double>(), std::clamp(p_unsafe, 0.0, 1.0), 1e-12);
    EXPECT_TRUE(t.fields.contains("map_weights"));
  }
}

TEST(SiteMulti, ResumeReplaysTheSameRun) {
  const TwoMaps m;
  Adapter a(m.nominal, {m.robot_like}, config_for("site-multi"));
  const auto trials = run(a);
  Adapter b(m.nominal, {m.robot_like}, config_for("site-multi"));
  for (std::size_t t = 0; t < 8; ++t) b.replay(trials[t]);
  const auto rest = run(b);
  ASSERT_EQ(rest.size(), trials.size());
  for (std::size_t t = 0; t < trials.size(); ++t) {
    EXPECT_EQ(rest[t].params, trials[t].params) << "trial " << t + 1;
    EXPECT_EQ(rest[t].fields.at("map_weights"), trials[t].fields.at("map_weights")) << "trial " << t + 1;
  }
}

TEST(SiteMulti, OtherAlgorithmsRefuseMoreMaps) {
  const TwoMaps m;
  for (const std::string algo : {"site", "ite", "site-budget", "cbo"}) {
    try {
      Adapter a(m.nominal, {m.robot_like}, config_for(algo));
      ADD_FAILURE() << algo << " took two maps";
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find("adapts on one map"), std::string::npos) << e.what();
    }
  }
}
