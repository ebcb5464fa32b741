// The adaptation algorithms on synthetic maps whose true (damaged) functions are known.
#include <gtest/gtest.h>

#include <cmath>

#include "safeite/bo/expected_improvement.hpp"
#include "safeite/core/config.hpp"
#include "safeite/core/error.hpp"
#include "safeite/gp/gaussian_process.hpp"
#include "safeite/ite/adapter.hpp"

using namespace safeite;
using namespace safeite::ite;

namespace {

// A 2-D map on a side x side grid. Map speed: a bump at (0.7, 0.7); map safety: 1 + 1.5 x0.
// The "damaged robot" below moves the bump and scales the speed.
struct Synthetic {
  MapPrior prior;
  double threshold = 1.75;
};

double true_speed(const Eigen::RowVectorXd& x) {
  const double d2 = (x(0) - 0.8) * (x(0) - 0.8) + (x(1) - 0.4) * (x(1) - 0.4);
  return 0.3 * std::exp(-d2 / 0.08) + 0.02;
}
double true_safety(const Eigen::RowVectorXd& x) { return 1.0 + 1.5 * x(0) + 0.1 * x(1); }

Synthetic make_map(int side, double threshold) {
  Synthetic s;
  s.threshold = threshold;
  const int n = side * side;
  auto& p = s.prior;
  p.inputs.resize(n, 2);
  p.speed.resize(n);
  p.safety.resize(n, 1);
  p.safety_names = {"safety"};
  p.thresholds = {threshold};
  p.map_hash = "synthetic";
  for (int i = 0; i < n; ++i) {
    const double x0 = (i / side + 0.5) / side, x1 = (i % side + 0.5) / side;
    p.inputs.row(i) << x0, x1;
    const double d2 = (x0 - 0.7) * (x0 - 0.7) + (x1 - 0.6) * (x1 - 0.6);
    p.speed(i) = 0.4 * std::exp(-d2 / 0.08) + 0.02;
    p.safety(i, 0) = threshold > 10 ? 1.2 : 1.0 + 1.5 * x0;
    p.solutions.push_back({x0, x1});
    p.descriptors.push_back({x0, x1});
    p.cells.push_back(1000 + i);
  }
  return s;
}

Observation observe(const MapPrior& prior, Eigen::Index candidate) {
  Observation o;
  o.ok = true;
  o.speed = true_speed(prior.inputs.row(candidate));
  o.safety = {true_safety(prior.inputs.row(candidate))};
  return o;
}

// The same at the proposal's controller parameters: on these maps a cell's solution is its input, and
// cbo's candidates are parameter vectors that are no cell of the map.
Observation observe_at(const Proposal& p) {
  Observation o;
  o.ok = true;
  const Eigen::RowVectorXd x = Eigen::Map<const Eigen::RowVectorXd>(p.params.data(), 2);
  o.speed = true_speed(x);
  o.safety = {true_safety(x)};
  return o;
}

std::vector<TrialRecord> run(const Synthetic& s, AdaptConfig config) {
  Adapter a(s.prior, config);
  while (!a.done()) {
    const Proposal& p = a.ask();
    a.tell(observe_at(p));
  }
  return a.trials();
}

AdaptConfig config_for(const std::string& algo) {
  AdaptConfig c;
  c.algorithm = algo;
  return c;
}

// site-budget's "risk_budget" field of a trial's log line.
struct BudgetState {
  double total, cap, charged, expected, remaining;
  int unsafe;
};
BudgetState budget_of(const TrialRecord& t) {
  const nlohmann::json& b = t.fields.at("risk_budget");
  return {b.at("total").get<double>(),    b.at("cap").get<double>(),       b.at("charged").get<double>(),
          b.at("expected").get<double>(), b.at("remaining").get<double>(), b.at("unsafe").get<int>()};
}

double best_possible_safe_speed(const Synthetic& s) {
  double best = 0;
  for (Eigen::Index i = 0; i < s.prior.size(); ++i) {
    if (true_safety(s.prior.inputs.row(i)) <= s.threshold)
      best = std::max(best, true_speed(s.prior.inputs.row(i)));
  }
  return best;
}

}  // namespace

TEST(Adapter, EveryAlgorithmFindsTheOptimumWhenEverythingIsSafe) {
  // Threshold far above every safety value, and the same safety everywhere so that MO-IT&E's
  // second objective does not pull it away from speed: a single-objective problem for all of them.
  const Synthetic s = make_map(20, 100.0);
  const double optimum = best_possible_safe_speed(s);
  for (const std::string& algo : algorithm_names()) {
    if (algo == "random-mapsafe") continue;  // a random choice is not expected to (see test_baselines.cpp)
    Adapter a(s.prior, config_for(algo));
    while (!a.done()) {
      const Proposal& p = a.ask();
      Observation o = observe_at(p);
      o.safety = {1.2};
      a.tell(o);
    }
    const auto& trials = a.trials();
    ASSERT_EQ(trials.size(), 30u) << algo;
    const Summary sum = summarize(trials, "");
    ASSERT_TRUE(sum.best_safe.has_value()) << algo;
    EXPECT_GE(sum.best_safe->speed, 0.93 * optimum) << algo;
    EXPECT_EQ(sum.unsafe_trials, 0) << algo;
  }
}

TEST(Adapter, SafetyAwareTakesFewerUnsafeTrialsWhenTheFastRegionIsUnsafe) {
  const Synthetic s = make_map(20, 1.75);  // x0 above 0.5 is unsafe; the true optimum is at x0 = 0.8
  const auto ite = summarize(run(s, config_for("ite")), "");
  const auto site = summarize(run(s, config_for("site")), "");
  const auto delta = summarize(run(s, config_for("site-delta")), "");
  EXPECT_GE(ite.unsafe_trials, 15);
  EXPECT_LT(site.unsafe_trials, ite.unsafe_trials / 2);
  EXPECT_LE(delta.unsafe_trials, site.unsafe_trials);
  ASSERT_TRUE(site.best_safe.has_value());
  if (ite.best_safe) {
    EXPECT_GE(site.best_safe->speed, ite.best_safe->speed);
  }
  EXPECT_GE(site.best_safe->speed, 0.5 * best_possible_safe_speed(s));
}

TEST(Adapter, ChosenCellIsTheArgmaxOfTheAcquisitionRecomputedFromTheLog) {
  // Recompute sIT&E's choice at every trial with a dense GP fitted from scratch on the logged
  // observations (not the incremental CandidateGp), EI and PF computed here by hand.
  const Synthetic s = make_map(12, 1.75);
  AdaptConfig c = config_for("site");
  c.stopping.max_trials = 15;
  const auto trials = run(s, c);
  Adapter reference(s.prior, c);
  const double sscale = reference.speed_scale(), cscale = c.constraint_scale[0];
  const auto& p = s.prior;
  for (std::size_t t = 1; t < trials.size(); ++t) {
    const auto n = static_cast<Eigen::Index>(t);
    Eigen::MatrixXd x(n, 2);
    Eigen::VectorXd ys(n), ms(n), yc(n), mc(n);
    double incumbent = -INFINITY;
    std::vector<bool> tried(static_cast<std::size_t>(p.size()), false);
    for (Eigen::Index j = 0; j < n; ++j) {
      const auto& r = trials[static_cast<std::size_t>(j)];
      const Eigen::Index cand = p.candidate_of_cell(r.cell);
      tried[static_cast<std::size_t>(cand)] = true;
      x.row(j) = p.inputs.row(cand);
      ys(j) = r.speed / sscale;
      ms(j) = p.speed(cand) / sscale;
      yc(j) = (s.threshold - r.safety[0]) / cscale;
      mc(j) = (s.threshold - p.safety(cand, 0)) / cscale;
      if (r.safe) incumbent = std::max(incumbent, ys(j));
    }
    gp::GpOptions opt;
    opt.noise_variance = c.noise;
    gp::GaussianProcess gs(gp::Kernel::squared_exponential(c.length_scale), opt);
    gp::GaussianProcess gc(gp::Kernel::squared_exponential(c.length_scale), opt);
    gs.fit(x, ys, ms);
    gc.fit(x, yc, (mc));
    const auto ps = gs.predict(p.inputs, p.speed / sscale);
    const Eigen::VectorXd prior_c = (s.threshold - p.safety.col(0).array()) / cscale;
    const auto pc = gc.predict(p.inputs, prior_c);
    Eigen::Index best = -1;
    double best_score = -INFINITY;
    for (Eigen::Index i = 0; i < p.size(); ++i) {
      if (tried[static_cast<std::size_t>(i)]) continue;
      const double sc = std::sqrt(std::max(0.0, pc.variance(i)));
      const double pf = 0.5 * std::erfc(-(pc.mean(i) / sc) / std::sqrt(2.0));
      const double score =
          std::isfinite(incumbent)
              ? std::log(bo::expected_improvement(ps.mean(i), std::sqrt(ps.variance(i)), incumbent)) +
                    std::log(pf)
              : std::log(pf);
      if (score > best_score + 1e-9) {
        best_score = score;
        best = i;
      }
    }
    EXPECT_EQ(p.cells[static_cast<std::size_t>(best)], trials[t].cell) << "trial " << t + 1;
  }
}

TEST(Adapter, ReplayOfALogContinuesIdentically) {
  const Synthetic s = make_map(15, 1.75);
  for (const std::string& algo : algorithm_names()) {
    const auto full = run(s, config_for(algo));
    Adapter resumed(s.prior, config_for(algo));
    for (int t = 0; t < 11; ++t) resumed.replay(full[static_cast<std::size_t>(t)]);
    while (!resumed.done()) {
      const Proposal& p = resumed.ask();
      resumed.tell(observe_at(p));
    }
    ASSERT_EQ(resumed.trials().size(), full.size());
    for (std::size_t t = 0; t < full.size(); ++t) EXPECT_EQ(resumed.trials()[t].cell, full[t].cell) << t;
  }
}

TEST(Adapter, ReplayDetectsADivergingLog) {
  const Synthetic s = make_map(10, 1.75);
  auto trials = run(s, config_for("site"));
  trials[2].cell = trials[5].cell;
  Adapter a(s.prior, config_for("site"));
  a.replay(trials[0]);
  a.replay(trials[1]);
  EXPECT_THROW(a.replay(trials[2]), StateError);
}

TEST(Adapter, NeverProposesATriedCellAndStopsWhenAllAreTried) {
  const Synthetic s = make_map(4, 1.75);  // 16 cells, budget 30
  const auto trials = run(s, config_for("site-delta"));
  ASSERT_EQ(trials.size(), 16u);
  std::set<std::int64_t> cells;
  for (const auto& t : trials) EXPECT_TRUE(cells.insert(t.cell).second) << "cell " << t.cell << " repeated";
}

TEST(Adapter, MisuseAndBadObservationsAreErrors) {
  const Synthetic s = make_map(5, 1.75);
  Adapter a(s.prior, config_for("site"));
  EXPECT_THROW(a.tell(observe(s.prior, 0)), StateError);
  a.ask();
  EXPECT_THROW(a.ask(), StateError);
  Observation bad = observe(s.prior, 0);
  bad.safety = {1.0, 2.0};
  EXPECT_THROW(a.tell(bad), InvalidArgument);
  bad.safety = {NAN};
  EXPECT_THROW(a.tell(bad), InvalidArgument);
  Observation failed;
  failed.ok = false;
  failed.message = "operator abort";
  const TrialRecord r = a.tell(failed);
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.safe);
  EXPECT_EQ(a.speed_model().num_observations(), 0);

  AdaptConfig c;
  c.thresholds = {1.0, 2.0};
  EXPECT_THROW(Adapter(s.prior, c), InvalidArgument);
  c = AdaptConfig{};
  c.length_scale = -1;
  EXPECT_THROW(Adapter(s.prior, c), InvalidArgument);
}

TEST(Adapter, PredictionsAreInPhysicalUnits) {
  const Synthetic s = make_map(6, 1.75);
  Adapter a(s.prior, config_for("site"));
  const Proposal& p = a.ask();
  // Before any observation the posterior mean is the map's value, in m/s and BW.
  EXPECT_NEAR(p.predictions.at("speed").mean, s.prior.speed(p.candidate), 1e-9);
  EXPECT_NEAR(p.predictions.at("safety").mean, s.prior.safety(p.candidate, 0), 1e-9);
  EXPECT_GT(p.predictions.at("speed").sigma, 0.0);
}

TEST(Adapter, SiteBudgetChargesEachTrialsPredictedRiskAndLogsTheBudget) {
  const Synthetic s = make_map(20, 1.75);
  AdaptConfig c = config_for("site-budget");
  c.set("budget", 1.0);
  const auto trials = run(s, c);
  ASSERT_EQ(trials.size(), 30u);
  double expected = 0.0;
  int unsafe = 0;
  for (const auto& t : trials) {
    ASSERT_TRUE(t.fields.contains("risk_budget")) << "trial " << t.trial;
    const BudgetState b = budget_of(t);
    const double p_unsafe = 1.0 - t.extra.at("p_feasible").get<double>();
    EXPECT_NEAR(b.charged, p_unsafe, 1e-12);
    if (!t.extra.at("threshold_fallback").get<bool>()) {
      EXPECT_LE(b.charged, b.cap + 1e-12) << "trial " << t.trial;
    }
    expected += b.charged;
    unsafe += t.ok && !t.safe;
    EXPECT_NEAR(b.expected, expected, 1e-9);
    EXPECT_EQ(b.unsafe, unsafe);
    EXPECT_NEAR(b.remaining, std::max(0.0, 1.0 - unsafe), 1e-9);  // observed accounting
    EXPECT_DOUBLE_EQ(b.total, 1.0);
  }
  // Predicted accounting: the predictions themselves spend the budget.
  AdaptConfig predicted = c;
  predicted.set("budget_accounting", "predicted");
  predicted.set("budget_tolerance", 0.0);  // the tolerance would keep charging once the budget is spent
  double charged = 0.0;
  for (const auto& t : run(s, predicted)) {
    charged += budget_of(t).charged;
    const double spent = std::max(charged, double(budget_of(t).unsafe));
    EXPECT_NEAR(budget_of(t).remaining, std::max(0.0, 1.0 - spent), 1e-9);
  }
  EXPECT_LE(charged, 1.0 + 1e-9);
  const auto site = summarize(run(s, config_for("site")), "");
  const auto budget = summarize(trials, "");
  EXPECT_LE(budget.unsafe_trials, 2);  // B + 1
  EXPECT_LE(budget.unsafe_trials, site.unsafe_trials);
  ASSERT_TRUE(budget.best_safe.has_value());
  // The log line carries the budget and reads back; the other algorithms' lines do not have the key.
  const TrialRecord back = trial_from_json(to_json(trials[4]));
  ASSERT_TRUE(back.fields.contains("risk_budget"));
  EXPECT_DOUBLE_EQ(budget_of(back).remaining, budget_of(trials[4]).remaining);
  EXPECT_EQ(back.fields, trials[4].fields);
  EXPECT_FALSE(trials[4].extra.contains("risk_cap"));  // logged once, as risk_budget.cap
  EXPECT_TRUE(run(s, config_for("site"))[0].fields.empty());
  EXPECT_FALSE(to_json(run(s, config_for("site"))[0]).contains("risk_budget"));
}

TEST(Adapter, SiteBudgetWithAFullFloorAndAmpleBudgetIsSite) {
  // Floor 1 and B = the run's trials: every cell is within every cap, so the choice is sIT&E's.
  const Synthetic s = make_map(12, 1.75);
  AdaptConfig c = config_for("site-budget");
  c.set("budget", 30.0);
  c.set("budget_floor", 1.0);
  const auto budget = run(s, c);
  const auto site = run(s, config_for("site"));
  ASSERT_EQ(budget.size(), site.size());
  for (std::size_t i = 0; i < site.size(); ++i) {
    EXPECT_EQ(budget[i].cell, site[i].cell) << "trial " << i + 1;
    EXPECT_DOUBLE_EQ(budget_of(budget[i]).cap, 1.0);
  }
}

TEST(Adapter, SiteBudgetFloorAndToleranceShapeTheCap) {
  const Synthetic s = make_map(20, 1.75);
  AdaptConfig c = config_for("site-budget");
  c.set("budget", 1.0);
  c.set("budget_floor", 0.5);
  c.set("budget_tolerance", 0.05);
  int spent_trials = 0;
  for (const auto& t : run(s, c)) {
    const BudgetState b = budget_of(t);
    const double before = t.ok && !t.safe ? b.remaining + 1.0 : b.remaining;  // what was left at ask()
    if (before > 0) {
      EXPECT_GE(b.cap, std::min(0.5, before) - 1e-12) << "trial " << t.trial;
    } else {
      EXPECT_DOUBLE_EQ(b.cap, 0.05) << "trial " << t.trial;  // spent: the tolerance only
      ++spent_trials;
    }
    if (!t.extra.at("threshold_fallback").get<bool>()) {
      EXPECT_LE(b.charged, b.cap + 1e-12);
    }
  }
  EXPECT_GT(spent_trials, 0);  // this map's damage does spend a budget of 1
  AdaptConfig bad = c;
  EXPECT_THROW(bad.set("budget_floor", 1.5), InvalidArgument);
  EXPECT_THROW(bad.set("budget_tolerance", double(NAN)), InvalidArgument);
  bad.options["budget_floor"] = 1.5;  // written around set(): validate() still refuses it
  EXPECT_THROW(bad.validate(), InvalidArgument);
  // Read from YAML and kept in the resolved config; a site-budget header written before the keys existed
  // reads back as the rule of then (neither allowance), so resuming such a log is refused as another config.
  const auto yaml = config::Node::parse("budget_floor: 0.5\nbudget_tolerance: 0.05\n", "test");
  const AdaptConfig parsed = parse_adapt_config(yaml);
  EXPECT_DOUBLE_EQ(adapt_config_from_json(to_json(parsed)).get<double>("budget_floor"), 0.5);
  EXPECT_DOUBLE_EQ(adapt_config_from_json(to_json(parsed)).get<double>("budget_tolerance"), 0.05);
  nlohmann::json old = to_json(config_for("site-budget"));
  EXPECT_DOUBLE_EQ(old.at("budget_floor").get<double>(), 0.4);  // the defaults
  EXPECT_DOUBLE_EQ(old.at("budget_tolerance").get<double>(), 0.0);
  old.erase("budget_floor");
  old.erase("budget_tolerance");
  EXPECT_DOUBLE_EQ(adapt_config_from_json(old).get<double>("budget_floor"), 0.0);
  EXPECT_TRUE(old.at("budget_calibration").get<bool>());  // on by default, and written
  old.erase("budget_calibration");
  EXPECT_FALSE(
      adapt_config_from_json(old).get<bool>("budget_calibration"));  // a header of before: the rule of then
  EXPECT_FALSE(to_json(config_for("site")).contains("budget_floor"));
  // Every algorithm's default config reads back from its own header unchanged (the fuzzer found
  // a plain `adapt: {}` reading back with the old rule's allowances).
  for (const auto& name : algorithm_names()) {
    AdaptConfig d;
    d.algorithm = name;
    const auto j = to_json(d);
    EXPECT_EQ(to_json(adapt_config_from_json(j)), j) << name;
  }
}

TEST(Adapter, SignalVarianceFromTheMapIsEachGpsSpreadInItsUnits) {
  const Synthetic s = make_map(10, 1.75);
  AdaptConfig c = config_for("site");
  c.signal_variance_from_map = true;
  const Adapter a(s.prior, c);
  const Eigen::VectorXd speed = s.prior.speed / a.speed_scale();
  const Eigen::VectorXd margin = (1.75 - s.prior.safety.col(0).array()) / 0.25;
  const auto variance = [](const Eigen::VectorXd& v) { return (v.array() - v.mean()).square().mean(); };
  // Before any trial the posterior variance of every cell is the prior's: the signal variance.
  EXPECT_NEAR(a.speed_model().posterior().variance(0), variance(speed), 1e-9);
  EXPECT_NEAR(a.constraint_model(0).posterior().variance(0), variance(margin), 1e-9);
  EXPECT_LT(variance(speed), 0.5);  // the speed spread is below the default signal variance of 1 here
  const Adapter fixed(s.prior, config_for("site"));
  EXPECT_NEAR(fixed.speed_model().posterior().variance(0), 1.0, 1e-9);
  // A constant map (no spread) keeps a small positive variance instead of a degenerate GP.
  Synthetic flat = s;
  flat.prior.speed.setConstant(0.2);
  EXPECT_NEAR(Adapter(flat.prior, c).speed_model().posterior().variance(0), 1e-4, 1e-12);
  // The key is read from YAML and kept in the resolved config only when on (older headers unchanged).
  EXPECT_TRUE(parse_adapt_config(config::Node::parse("signal_variance_from_map: true\n", "t"))
                  .signal_variance_from_map);
  EXPECT_TRUE(adapt_config_from_json(to_json(c)).signal_variance_from_map);
  EXPECT_FALSE(to_json(config_for("site")).contains("signal_variance_from_map"));
}

TEST(Adapter, SiteBudgetReplaysFromItsLog) {
  const Synthetic s = make_map(10, 1.75);
  AdaptConfig c = config_for("site-budget");
  c.set("budget", 2.0);
  const auto trials = run(s, c);
  Adapter b(s.prior, c);
  for (std::size_t i = 0; i < 12; ++i) b.replay(trial_from_json(to_json(trials[i])));
  const Proposal& p = b.ask();
  EXPECT_EQ(p.cell, trials[12].cell);
  EXPECT_NEAR(b.trials().back().fields.at("risk_budget").at("expected").get<double>(),
              budget_of(trials[11]).expected, 1e-12);
}

TEST(Adapter, AbsurdRiskBudgetsAreErrors) {
  const Synthetic s = make_map(5, 1.75);
  for (double bad : {-1.0, double(NAN), double(INFINITY)}) {
    AdaptConfig c = config_for("site-budget");
    EXPECT_THROW(c.set("budget", bad), InvalidArgument) << bad;
  }
  {
    AdaptConfig c = config_for("site-budget");
    c.set("budget", 31.0);  // in range for a budget, but above this run's 30 trials
    EXPECT_THROW(Adapter(s.prior, c), InvalidArgument);
  }
  AdaptConfig c = config_for("site-budget");
  c.stopping.max_trials = 10;
  c.set("budget", 10.5);  // more unsafe trials than the run has
  EXPECT_THROW(c.validate(), InvalidArgument);
  c.set("budget", 2.0);
  EXPECT_THROW(c.set("budget_spending", -1.0), InvalidArgument);
  EXPECT_THROW(c.set("budget_accounting", "hoped"), InvalidArgument);
  EXPECT_THROW(c.set("no_such_key", 1.0), InvalidArgument);
  EXPECT_THROW(c.set("budget", "two"), InvalidArgument);
  const auto yaml = config::Node::parse("budget: 40\n", "test");
  EXPECT_THROW(parse_adapt_config(yaml), ConfigError);
  try {
    parse_adapt_config(yaml);
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("budget"), std::string::npos) << e.what();
  }
}

TEST(Adapter, SafeOptOnlyTriesCellsInItsSafeSet) {
  const Synthetic s = make_map(20, 1.75);
  Adapter a(s.prior, config_for("safeopt"));
  while (!a.done()) {
    const Proposal& p = a.ask();
    if (!p.threshold_fallback) {
      // The chosen cell's constraint lower bound (beta = 2) is non-negative.
      const auto& post = a.constraint_model(0).posterior();
      EXPECT_GE(post.mean(p.candidate) - 2.0 * std::sqrt(post.variance(p.candidate)), 0.0)
          << "trial " << p.trial;
    }
    EXPECT_GT(p.extra.at("safe_set").get<int>(), 0);
    a.tell(observe(s.prior, p.candidate));
  }
  const Summary sum = summarize(a.trials(), "");
  EXPECT_EQ(sum.unsafe_trials, 0);
  ASSERT_TRUE(sum.best_safe.has_value());
  EXPECT_TRUE(a.trials()[0].extra.contains("safe_set"));
}

TEST(Adapter, AlgorithmNamesAreOneList) {
  for (const auto& name : algorithm_names()) EXPECT_EQ(parse_algorithm(name), name);
  EXPECT_EQ(algorithm_names().size(), 16u);
  try {
    parse_algorithm("safe-opt");
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find(algorithm_list()), std::string::npos);
  }
}

TEST(Adapter, OlderConfigsKeepTheirResolvedJson) {
  // Keys of the new algorithms stay out of the other algorithms' resolved config (their log headers,
  // hence resume of older logs), unless set away from their defaults.
  AdaptConfig c = config_for("site");
  EXPECT_FALSE(to_json(c).contains("budget"));
  EXPECT_FALSE(to_json(c).contains("beta"));
  EXPECT_TRUE(to_json(config_for("site-budget")).contains("budget"));
  EXPECT_TRUE(to_json(config_for("safeopt")).contains("beta"));
  c.set("budget", 2.0);
  EXPECT_DOUBLE_EQ(adapt_config_from_json(to_json(c)).get<double>("budget"), 2.0);
  nlohmann::json old = to_json(config_for("site"));
  EXPECT_DOUBLE_EQ(adapt_config_from_json(old).get<double>("beta"), 2.0);
  const auto yaml = config::Node::parse("reference: {safety: map_max}\n", "test");
  EXPECT_FALSE(parse_adapt_config(yaml).get<std::optional<double>>("reference.safety").has_value());
}

TEST(Adapter, SiteBudgetWithEiPicksTheBestEiWithinTheCap) {
  const Synthetic s = make_map(12, 1.75);
  AdaptConfig c = config_for("site-budget");
  c.set("budget", 2.0);
  c.set("budget_acquisition", "ei");
  Adapter a(s.prior, c);
  int checked = 0;
  while (!a.done()) {
    const Proposal& p = a.ask();
    double best_safe = -1e300;
    for (const auto& t : a.trials()) {
      if (t.ok && t.safe) best_safe = std::max(best_safe, t.speed / a.speed_scale());
    }
    if (best_safe > -1e300 && !p.threshold_fallback) {
      const auto& f = a.speed_model().posterior();
      const auto& g = a.constraint_model(0).posterior();
      const double chosen =
          bo::log_expected_improvement(f.mean(p.candidate), std::sqrt(f.variance(p.candidate)), best_safe);
      for (Eigen::Index i = 0; i < s.prior.size(); ++i) {
        const double pf = 0.5 * std::erfc(-g.mean(i) / std::sqrt(2.0 * g.variance(i)));
        if (a.excluded()[static_cast<std::size_t>(i)] || pf < 1.0 - p.extra.at("risk_cap").get<double>())
          continue;
        EXPECT_LE(bo::log_expected_improvement(f.mean(i), std::sqrt(f.variance(i)), best_safe), chosen + 1e-9)
            << "trial " << p.trial << " cell " << i;
      }
      ++checked;
    }
    a.tell(observe(s.prior, p.candidate));
  }
  EXPECT_GT(checked, 10);
}

namespace {

// Runs `algo` with IT&E's ratio rule on and checks, after every trial and independently of the
// adapter's own computation, which maximum the rule compared with: the speed GP's highest mean
// over every cell, or over the cells whose constraint mean is on the safe side (one Gaussian
// constraint: probability of feasibility >= 1/2 exactly when its mean is >= 0).
// The robot is the map's (undamaged): each trial measures the cell's map speed and safety.
std::vector<TrialRecord> run_with_ratio_rule(const Synthetic& s, const std::string& algo, MaxOver max_over) {
  AdaptConfig c = config_for(algo);
  c.stopping.ratio_rule = true;
  c.stopping.max_over = max_over;
  Adapter a(s.prior, c);
  while (!a.done()) {
    const Proposal& p = a.ask();
    Observation o;
    o.ok = true;
    o.speed = s.prior.speed(p.candidate);
    o.safety = {s.prior.safety(p.candidate, 0)};
    a.tell(o);
    const Eigen::VectorXd& mean = a.speed_model().posterior().mean;
    const bool safe_only = algo != "ite" && max_over == MaxOver::kPredictedSafe;
    double max_predicted = -1e300;
    for (Eigen::Index i = 0; i < mean.size(); ++i) {
      if (!safe_only || a.constraint_model(0).posterior().mean(i) >= 0.0) {
        max_predicted = std::max(max_predicted, mean(i));
      }
    }
    max_predicted *= a.speed_scale();
    double best = -1e300;
    for (const auto& t : a.trials()) {
      if (t.ok && (algo == "ite" || t.safe)) best = std::max(best, t.speed);
    }
    const bool fires = best >= 0.9 * max_predicted;
    EXPECT_EQ(a.stop_decision().kind == StopKind::kRatio, fires)
        << algo << " " << to_string(max_over) << " trial " << a.trials().size() << ": best " << best
        << ", max predicted " << max_predicted << ", " << a.stop_decision().reason;
    if (fires) {
      EXPECT_NE(a.stop_decision().reason.find(safe_only ? "max predicted safe " : "max predicted "),
                std::string::npos)
          << a.stop_decision().reason;
    }
  }
  return a.trials();
}

}  // namespace

TEST(Adapter, RatioRuleComparesWithTheBestCellPredictedSafe) {
  // The map's fastest cells (x0 near 0.7) are unsafe (x0 > 0.5): a safe trial reaches at most 0.26
  // m/s, never 0.9 x their 0.42, but soon 0.9 x the fastest cell predicted safe.
  const Synthetic s = make_map(20, 1.75);
  const auto over_safe = run_with_ratio_rule(s, "site", MaxOver::kPredictedSafe);
  const auto over_all = run_with_ratio_rule(s, "site", MaxOver::kAll);
  EXPECT_LE(over_safe.size(), 15u);  // 11 when written
  EXPECT_EQ(over_all.size(), 30u);
  // IT&E has no constraint model: the choice changes nothing.
  EXPECT_EQ(run_with_ratio_rule(s, "ite", MaxOver::kPredictedSafe).size(),
            run_with_ratio_rule(s, "ite", MaxOver::kAll).size());
}

TEST(Adapter, MaxOverIsInTheHeaderOnlyWhereItChangesTheRun) {
  AdaptConfig c = config_for("site");
  EXPECT_FALSE(to_json(c)["stopping"].contains("max_over"));  // the rule is off
  c.stopping.ratio_rule = true;
  EXPECT_EQ(to_json(c)["stopping"]["max_over"], "predicted_safe");
  EXPECT_EQ(adapt_config_from_json(to_json(c)).stopping.max_over, MaxOver::kPredictedSafe);
  // A log header written before the key existed: the rule ran over every cell.
  nlohmann::json old = to_json(c);
  old["stopping"].erase("max_over");
  EXPECT_EQ(adapt_config_from_json(old).stopping.max_over, MaxOver::kAll);
  c.algorithm = "ite";
  EXPECT_FALSE(to_json(c)["stopping"].contains("max_over"));
  const auto yaml = config::Node::parse("stopping: {ratio_rule: true, max_over: all}\n", "test");
  EXPECT_EQ(parse_adapt_config(yaml).stopping.max_over, MaxOver::kAll);
  try {
    parse_adapt_config(config::Node::parse("stopping: {max_over: safe}\n", "test"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(
        std::string(e.what()).find("stopping.max_over: expected one of all, predicted_safe, got 'safe'"),
        std::string::npos)
        << e.what();
  }
}
