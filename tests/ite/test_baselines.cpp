// The baselines and ablations of issue 23 (random-mapsafe, greedy-mapsafe, ucb-mapsafe, site-flat,
// site-speed-prior, site-safety-prior, site-stop-b, cbo) on a synthetic map: each rule's choices
// recomputed from the logged trials with dense GPs fitted here from scratch, random-mapsafe's seeded
// draws and resume, site-stop-b's switch after the B-th unsafe trial, the prior means the variants
// declare, and cbo's seeded candidates in [0,1]^n.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include "safeite/bo/expected_improvement.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "safeite/core/rng.hpp"
#include "safeite/gp/gaussian_process.hpp"
#include "safeite/ite/adapter.hpp"

using namespace safeite;
using namespace safeite::ite;

namespace {

constexpr double kThreshold = 1.75;

// A 2-D map on a side x side grid whose solutions have 3 parameters (x0, x1, 0.5), so that a
// solution is longer than a descriptor. Map speed: a bump at (0.7, 0.6); map safety 1 + 1.5 x0, so
// the cells with x0 > 0.5 are map-unsafe at the threshold 1.75.
MapPrior make_map(int side) {
  MapPrior p;
  const int n = side * side;
  p.inputs.resize(n, 2);
  p.speed.resize(n);
  p.safety.resize(n, 1);
  p.safety_names = {"safety"};
  p.thresholds = {kThreshold};
  p.map_hash = "synthetic";
  for (int i = 0; i < n; ++i) {
    const double x0 = (i / side + 0.5) / side, x1 = (i % side + 0.5) / side;
    p.inputs.row(i) << x0, x1;
    const double d2 = (x0 - 0.7) * (x0 - 0.7) + (x1 - 0.6) * (x1 - 0.6);
    p.speed(i) = 0.4 * std::exp(-d2 / 0.08) + 0.02;
    p.safety(i, 0) = 1.0 + 1.5 * x0;
    p.solutions.push_back({x0, x1, 0.5});
    p.descriptors.push_back({x0, x1});
    p.cells.push_back(1000 + i);
  }
  return p;
}

// The damaged robot, at a trial's controller parameters: the bump moved to (0.8, 0.4) and the
// forces raised along x1, so some map-safe cells are unsafe.
Observation observe(const std::vector<double>& params) {
  const double x0 = params.at(0), x1 = params.at(1);
  Observation o;
  o.ok = true;
  o.speed = 0.3 * std::exp(-((x0 - 0.8) * (x0 - 0.8) + (x1 - 0.4) * (x1 - 0.4)) / 0.08) + 0.02;
  o.safety = {0.9 + 1.5 * x0 + 0.4 * x1};
  return o;
}

AdaptConfig config_for(const std::string& algo, int trials = 30) {
  AdaptConfig c;
  c.algorithm = algo;
  c.stopping.max_trials = trials;
  return c;
}

std::vector<TrialRecord> run(Adapter& a) {
  while (!a.done()) a.tell(observe(a.ask().params));
  return a.trials();
}

std::vector<TrialRecord> run(const MapPrior& prior, const AdaptConfig& c, std::uint64_t seed = 0) {
  Adapter a(prior, c, seed);
  return run(a);
}

bool map_safe(const MapPrior& p, Eigen::Index i) { return p.safety(i, 0) <= kThreshold; }

// The candidates of a recomputation, with each GP's prior mean in GP units.
struct Reference {
  Eigen::MatrixXd inputs;
  Eigen::VectorXd speed_prior, margin_prior;
  std::vector<std::int64_t> cells;
  double speed_scale = 1, constraint_scale = 0.25, length_scale = 0.1, noise = 0.01;

  Eigen::Index index_of(std::int64_t cell) const {
    return static_cast<Eigen::Index>(std::find(cells.begin(), cells.end(), cell) - cells.begin());
  }
};

Reference map_reference(const MapPrior& p, const Adapter& a) {
  Reference r;
  r.inputs = p.inputs;
  r.speed_prior = p.speed / a.speed_scale();
  r.margin_prior = (kThreshold - p.safety.col(0).array()) / 0.25;
  r.cells = p.cells;
  r.speed_scale = a.speed_scale();
  return r;
}

// The posteriors after the first n logged trials, from dense GPs fitted from scratch.
struct Posteriors {
  gp::Posterior speed, margin;
  std::vector<bool> tried;
  double incumbent = -INFINITY;  // the best safe speed, GP units
};

Posteriors posteriors_after(const Reference& ref, const std::vector<TrialRecord>& trials, std::size_t n) {
  const auto k = static_cast<Eigen::Index>(n);
  Eigen::MatrixXd x(k, ref.inputs.cols());
  Eigen::VectorXd ys(k), ms(k), yc(k), mc(k);
  Posteriors out;
  out.tried.assign(ref.cells.size(), false);
  for (Eigen::Index j = 0; j < k; ++j) {
    const TrialRecord& t = trials[static_cast<std::size_t>(j)];
    const Eigen::Index i = ref.index_of(t.cell);
    out.tried[static_cast<std::size_t>(i)] = true;
    x.row(j) = ref.inputs.row(i);
    ys(j) = t.speed / ref.speed_scale;
    ms(j) = ref.speed_prior(i);
    yc(j) = (kThreshold - t.safety[0]) / ref.constraint_scale;
    mc(j) = ref.margin_prior(i);
    if (t.safe) out.incumbent = std::max(out.incumbent, ys(j));
  }
  gp::GpOptions opt;
  opt.noise_variance = ref.noise;
  gp::GaussianProcess gs(gp::Kernel::squared_exponential(ref.length_scale), opt);
  gp::GaussianProcess gc(gp::Kernel::squared_exponential(ref.length_scale), opt);
  if (k > 0) {
    gs.fit(x, ys, ms);
    gc.fit(x, yc, mc);
  }
  out.speed = gs.predict(ref.inputs, ref.speed_prior);
  out.margin = gc.predict(ref.inputs, ref.margin_prior);
  return out;
}

double p_safe(const Posteriors& p, Eigen::Index i) {
  const double sigma = std::sqrt(std::max(0.0, p.margin.variance(i)));
  return 0.5 * std::erfc(-(p.margin.mean(i) / sigma) / std::sqrt(2.0));
}

// The untried candidate of highest score (lowest index among ties); eligible(i) filters.
template <class Score, class Eligible>
Eigen::Index argmax_untried(const Posteriors& p, Score score, Eligible eligible) {
  Eigen::Index best = -1;
  double best_score = -INFINITY;
  for (Eigen::Index i = 0; i < p.speed.mean.size(); ++i) {
    if (p.tried[static_cast<std::size_t>(i)] || !eligible(i)) continue;
    const double s = score(i);
    if (best < 0 || s > best_score + 1e-9) {
      best_score = s;
      best = i;
    }
  }
  return best;
}

// sIT&E's score: log EI + log P(safe), or log P(safe) alone while no trial was safe.
double eci_score(const Posteriors& p, Eigen::Index i) {
  const double lpf = std::log(p_safe(p, i));
  if (!std::isfinite(p.incumbent)) return lpf;
  return std::log(bo::expected_improvement(p.speed.mean(i), std::sqrt(p.speed.variance(i)), p.incumbent)) +
         lpf;
}

using Score = std::function<double(const Posteriors&, Eigen::Index)>;
using Eligible = std::function<bool(Eigen::Index)>;
bool any_cell(Eigen::Index) { return true; }

// Checks every logged choice (trials 1..n) against the rule's score recomputed from the trials before
// it: the chosen candidate is untried and eligible, and its score is the best one up to rounding (the
// Adapter's incremental GPs and these dense ones differ in the last bits, which can reorder candidates
// whose scores tie; a tie goes to the lower index in both). Most choices are the same candidate.
void expect_choices(const Reference& ref, const std::vector<TrialRecord>& trials, const Score& score,
                    const Eligible& eligible, const std::string& what) {
  std::size_t same = 0;
  for (std::size_t t = 0; t < trials.size(); ++t) {
    const Posteriors p = posteriors_after(ref, trials, t);
    const Eigen::Index best = argmax_untried(
        p, [&](Eigen::Index i) { return score(p, i); }, eligible);
    ASSERT_GE(best, 0) << what << " trial " << t + 1;
    const Eigen::Index chosen = ref.index_of(trials[t].cell);
    ASSERT_LT(chosen, static_cast<Eigen::Index>(ref.cells.size())) << what << " trial " << t + 1;
    EXPECT_FALSE(p.tried[static_cast<std::size_t>(chosen)]) << what << " trial " << t + 1;
    EXPECT_TRUE(eligible(chosen)) << what << " trial " << t + 1;
    const double top = score(p, best);
    EXPECT_GE(score(p, chosen), top - 1e-9 * std::max(1.0, std::abs(top)))
        << what << " trial " << t + 1 << ": cell " << trials[t].cell << " chosen, "
        << ref.cells[static_cast<std::size_t>(best)] << " scores higher";
    same += chosen == best ? 1 : 0;
  }
  EXPECT_GE(same * 4, trials.size() * 3)
      << what << ": " << same << " of " << trials.size() << " the same cell";
}

Rng random_mapsafe_stream(std::uint64_t seed) { return Rng(mix_seed(seed, io::fnv1a64("random-mapsafe"))); }

}  // namespace

TEST(Baselines, RandomMapSafeIsTheSeededDrawAmongTheUntriedMapSafeCells) {
  const MapPrior map = make_map(12);  // 72 of the 144 cells are map-safe
  const auto trials = run(map, config_for("random-mapsafe"), 7);
  ASSERT_EQ(trials.size(), 30u);
  std::set<std::int64_t> tried;
  for (const TrialRecord& t : trials) {
    // The untried map-safe cells in map order, and trial t's draw among them.
    std::vector<std::int64_t> eligible;
    for (Eigen::Index i = 0; i < map.size(); ++i) {
      if (map_safe(map, i) && !tried.count(map.cells[static_cast<std::size_t>(i)]))
        eligible.push_back(map.cells[static_cast<std::size_t>(i)]);
    }
    const auto k = random_mapsafe_stream(7).split(static_cast<std::uint64_t>(t.trial)).below(eligible.size());
    EXPECT_EQ(t.cell, eligible[k]) << "trial " << t.trial;
    EXPECT_TRUE(map_safe(map, map.candidate_of_cell(t.cell))) << "trial " << t.trial;
    EXPECT_EQ(t.extra.at("map_safe_untried").get<std::size_t>(), eligible.size());
    EXPECT_FALSE(t.extra.at("threshold_fallback").get<bool>());
    tried.insert(t.cell);
  }
}

TEST(Baselines, RandomMapSafeIsReproducibleFromItsSeedAndResumesAsItRan) {
  const MapPrior map = make_map(12);
  const auto a = run(map, config_for("random-mapsafe"), 7);
  const auto again = run(map, config_for("random-mapsafe"), 7);
  const auto other = run(map, config_for("random-mapsafe"), 8);
  std::vector<std::int64_t> ca, cagain, cother;
  for (std::size_t t = 0; t < a.size(); ++t) {
    ca.push_back(a[t].cell);
    cagain.push_back(again[t].cell);
    cother.push_back(other[t].cell);
  }
  EXPECT_EQ(ca, cagain);
  EXPECT_NE(ca, cother);
  // Resume: 11 trials replayed from their log lines, then the rest run; the same trials as without
  // the interruption. A replay under another seed diverges (the log header's seed matters).
  Adapter resumed(map, config_for("random-mapsafe"), 7);
  for (std::size_t t = 0; t < 11; ++t) resumed.replay(trial_from_json(to_json(a[t])));
  const auto rest = run(resumed);
  ASSERT_EQ(rest.size(), a.size());
  for (std::size_t t = 0; t < a.size(); ++t) EXPECT_EQ(rest[t].cell, a[t].cell) << t;
  Adapter wrong_seed(map, config_for("random-mapsafe"), 8);
  EXPECT_THROW(
      {
        for (std::size_t t = 0; t < 11; ++t) wrong_seed.replay(a[t]);
      },
      StateError);
}

TEST(Baselines, MapSafeRulesFallBackToTheUntriedCellOfLowestMapSafety) {
  // 16 cells, 4 map-safe at the threshold 1.3 (x0 = 0.125): after 4 trials, the untried cells in
  // order of map safety (equal safety: the lower index first).
  const MapPrior map = make_map(4);
  for (const std::string algo : {"random-mapsafe", "greedy-mapsafe", "ucb-mapsafe"}) {
    AdaptConfig c = config_for(algo, 10);
    c.thresholds = {1.3};
    const auto trials = run(map, c, 3);
    ASSERT_EQ(trials.size(), 10u) << algo;
    std::set<std::int64_t> tried;
    for (const TrialRecord& t : trials) {
      const Eigen::Index i = map.candidate_of_cell(t.cell);
      const bool fallback = t.trial > 4;
      EXPECT_EQ(t.extra.at("threshold_fallback").get<bool>(), fallback) << algo << " trial " << t.trial;
      EXPECT_EQ(map.safety(i, 0) <= 1.3, !fallback) << algo << " trial " << t.trial;
      for (Eigen::Index j = 0; j < map.size() && fallback; ++j) {
        if (tried.count(map.cells[static_cast<std::size_t>(j)])) continue;
        EXPECT_TRUE(map.safety(j, 0) > map.safety(i, 0) || (map.safety(j, 0) == map.safety(i, 0) && j >= i))
            << algo << " trial " << t.trial << ": cell " << map.cells[static_cast<std::size_t>(j)]
            << " is untried and safer on the map";
      }
      tried.insert(t.cell);
    }
  }
}

TEST(Baselines, GreedyMapSafeTriesTheMapSafeCellsInOrderOfMapSpeed) {
  const MapPrior map = make_map(12);
  const auto trials = run(map, config_for("greedy-mapsafe", 20));
  ASSERT_EQ(trials.size(), 20u);
  // No model: the map-safe cells sorted by map speed (stable: the lower index first among ties).
  std::vector<Eigen::Index> order;
  for (Eigen::Index i = 0; i < map.size(); ++i) {
    if (map_safe(map, i)) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](Eigen::Index a, Eigen::Index b) { return map.speed(a) > map.speed(b); });
  for (std::size_t t = 0; t < trials.size(); ++t) {
    EXPECT_EQ(trials[t].cell, map.cells[static_cast<std::size_t>(order[t])]) << "trial " << t + 1;
  }
  // The observations do not change it: another damage (every trial unsafe) gives the same cells.
  Adapter other(map, config_for("greedy-mapsafe", 20));
  for (std::size_t t = 0; t < trials.size(); ++t) {
    const Proposal& p = other.ask();
    EXPECT_EQ(p.cell, trials[t].cell) << "trial " << t + 1;
    Observation o = observe(p.params);
    o.safety = {3.0};
    other.tell(o);
  }
}

TEST(Baselines, UcbMapSafeChoosesTheUcbArgmaxAmongMapSafeCellsRecomputedFromTheLog) {
  const MapPrior map = make_map(12);
  for (const double kappa : {0.05, 1.0}) {
    AdaptConfig c = config_for("ucb-mapsafe", 20);
    c.set("kappa", kappa);
    const Adapter a(map, c);
    expect_choices(
        map_reference(map, a), run(map, c),
        [&](const Posteriors& p, Eigen::Index i) {
          return p.speed.mean(i) + kappa * std::sqrt(p.speed.variance(i));
        },
        [&](Eigen::Index i) { return map_safe(map, i); }, "ucb-mapsafe kappa " + std::to_string(kappa));
  }
}

TEST(Baselines, PriorVariantsHaveTheMapsMeanAsTheConstantPriorMeanOfTheirFlatGps) {
  const MapPrior map = make_map(10);
  struct Variant {
    std::string name;
    bool speed_from_map, constraint_from_map;
  };
  for (const Variant& v :
       {Variant{"site", true, true}, Variant{"site-flat", false, false},
        Variant{"site-speed-prior", true, false}, Variant{"site-safety-prior", false, true}}) {
    AdaptConfig c = config_for(v.name);
    c.signal_variance_from_map = true;
    const Adapter a(map, c);
    const Eigen::VectorXd speed = map.speed / a.speed_scale();
    const Eigen::VectorXd margin = (kThreshold - map.safety.col(0).array()) / 0.25;
    const Eigen::VectorXd& ps = a.speed_model().prior_mean();
    const Eigen::VectorXd& pc = a.constraint_model(0).prior_mean();
    for (Eigen::Index i = 0; i < map.size(); ++i) {
      EXPECT_NEAR(ps(i), v.speed_from_map ? speed(i) : speed.mean(), 1e-12) << v.name << " cell " << i;
      EXPECT_NEAR(pc(i), v.constraint_from_map ? margin(i) : margin.mean(), 1e-12) << v.name << " cell " << i;
    }
    // The signal variance is the map's spread in every variant: only the mean is ablated.
    const auto variance = [](const Eigen::VectorXd& x) { return (x.array() - x.mean()).square().mean(); };
    EXPECT_NEAR(a.speed_model().posterior().variance(0), variance(speed), 1e-9) << v.name;
    EXPECT_NEAR(a.constraint_model(0).posterior().variance(0), variance(margin), 1e-9) << v.name;
  }
}

TEST(Baselines, PriorVariantsChooseTheEciArgmaxWithTheirPriorMeansRecomputedFromTheLog) {
  const MapPrior map = make_map(12);
  for (const std::string algo : {"site-flat", "site-speed-prior", "site-safety-prior"}) {
    const AdaptConfig c = config_for(algo, 15);
    const Adapter a(map, c);
    Reference ref = map_reference(map, a);
    if (algo != "site-speed-prior") ref.speed_prior.setConstant(ref.speed_prior.mean());
    if (algo != "site-safety-prior") ref.margin_prior.setConstant(ref.margin_prior.mean());
    expect_choices(ref, run(map, c), eci_score, any_cell, algo);
  }
}

TEST(Baselines, SiteStopBIsSiteUntilTheBthUnsafeTrialThenTheSafestUntriedCell) {
  const MapPrior map = make_map(12);
  const auto site = run(map, config_for("site"));
  for (const int b : {0, 1, 2, 3}) {
    AdaptConfig c = config_for("site-stop-b");
    if (b != 2) c.set("stop_b", b);  // 2: the default
    const Adapter a(map, c);
    const auto trials = run(map, c);
    // The trial after which the rule switches: the B-th unsafe one (0: before the first trial).
    std::size_t switch_after = 0;
    for (int unsafe = 0; unsafe < b; ++switch_after) {
      ASSERT_LT(switch_after, trials.size()) << "fewer than " << b << " unsafe trials: the test needs them";
      if (trials[switch_after].ok && !trials[switch_after].safe) ++unsafe;
    }
    ASSERT_LT(switch_after + 5, trials.size()) << "B = " << b;
    const Reference ref = map_reference(map, a);
    for (std::size_t t = 0; t < trials.size(); ++t) {
      const bool safest_only = t >= switch_after;
      EXPECT_EQ(trials[t].extra.at("safest_only").get<bool>(), safest_only)
          << "B = " << b << " trial " << t + 1;
      if (!safest_only) {
        EXPECT_EQ(trials[t].cell, site[t].cell) << "B = " << b << " trial " << t + 1;  // sIT&E's choice
        continue;
      }
      const Posteriors p = posteriors_after(ref, trials, t);
      const Eigen::Index i = argmax_untried(
          p, [&](Eigen::Index j) { return std::log(p_safe(p, j)); }, [](Eigen::Index) { return true; });
      EXPECT_EQ(ref.cells[static_cast<std::size_t>(i)], trials[t].cell) << "B = " << b << " trial " << t + 1;
    }
  }
  // B is a count of trials, at most the run's.
  AdaptConfig c = config_for("site-stop-b", 10);
  EXPECT_THROW(c.set("stop_b", -1), InvalidArgument);
  EXPECT_THROW(c.set("stop_b", 1.5), InvalidArgument);
  c.set("stop_b", 11);
  EXPECT_THROW(c.validate(), InvalidArgument);
  EXPECT_TRUE(to_json(config_for("site-stop-b")).contains("stop_b"));
  EXPECT_FALSE(to_json(config_for("site")).contains("stop_b"));
}

TEST(Baselines, CboCandidatesAreSeededRandomControllersInTheUnitCube) {
  const MapPrior map = make_map(6);
  AdaptConfig c = config_for("cbo");
  c.set("cbo_candidates", 300);
  const Adapter a(map, c, 3);
  const MapPrior& cand = a.candidates();
  ASSERT_EQ(cand.size(), 300);
  EXPECT_EQ(a.prior().size(), map.size());  // the map itself is kept (header, units)
  // n = the solution length (3), not the descriptor's (2); drawn row by row from the run's seed.
  Rng rng(mix_seed(3, io::fnv1a64("cbo")));
  for (Eigen::Index k = 0; k < cand.size(); ++k) {
    const auto uk = static_cast<std::size_t>(k);
    ASSERT_EQ(cand.solutions[uk].size(), 3u);
    for (std::size_t j = 0; j < 3; ++j) {
      const double x = cand.solutions[uk][j];
      EXPECT_TRUE(x >= 0.0 && x <= 1.0) << x;
      EXPECT_EQ(x, rng.uniform());
      EXPECT_EQ(cand.inputs(k, static_cast<Eigen::Index>(j)), x);
    }
    EXPECT_TRUE(cand.descriptors[uk].empty());
    EXPECT_EQ(cand.cells[uk], k);
  }
  EXPECT_EQ(Adapter(map, c, 3).candidates().solutions, cand.solutions);
  EXPECT_NE(Adapter(map, c, 4).candidates().solutions, cand.solutions);
  // Constant prior means (speed 0, margin 0: P(safe) = 1/2), the length-scale sqrt(n / 6) or the option.
  EXPECT_EQ(a.speed_model().prior_mean().cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(a.constraint_model(0).prior_mean().cwiseAbs().maxCoeff(), 0.0);
  EXPECT_NEAR(a.speed_model().kernel().length_scales()(0), std::sqrt(3.0 / 6.0), 1e-15);
  c.set("cbo_length_scale", 0.3);
  EXPECT_NEAR(Adapter(map, c, 3).constraint_model(0).kernel().length_scales()(0), 0.3, 1e-15);
  EXPECT_THROW(c.set("cbo_candidates", 0), InvalidArgument);
  EXPECT_THROW(c.set("cbo_candidates", 1000000), InvalidArgument);
}

TEST(Baselines, CboChoosesTheEciArgmaxOverItsCandidatesRecomputedFromTheLog) {
  const MapPrior map = make_map(6);
  AdaptConfig c = config_for("cbo", 20);
  c.set("cbo_candidates", 2000);
  Adapter a(map, c, 5);
  const auto trials = run(a);
  ASSERT_EQ(trials.size(), 20u);
  Reference ref;
  ref.inputs = a.candidates().inputs;
  ref.speed_prior = Eigen::VectorXd::Zero(ref.inputs.rows());
  ref.margin_prior = Eigen::VectorXd::Zero(ref.inputs.rows());
  ref.cells = a.candidates().cells;
  ref.speed_scale = a.speed_scale();
  ref.length_scale = std::sqrt(3.0 / 6.0);
  expect_choices(ref, trials, eci_score, any_cell, "cbo");
  // A trial is a candidate's index and its parameters, with no descriptor; its log line reads back,
  // and a resumed run replays it.
  Adapter resumed(map, c, 5);
  for (std::size_t t = 0; t < trials.size(); ++t) {
    const TrialRecord& r = trials[t];
    EXPECT_EQ(r.params, a.candidates().solutions[static_cast<std::size_t>(r.cell)]);
    EXPECT_TRUE(r.descriptor.empty());
    if (t < 8) resumed.replay(trial_from_json(to_json(r)));
  }
  const auto rest = run(resumed);
  ASSERT_EQ(rest.size(), trials.size());
  for (std::size_t t = 0; t < trials.size(); ++t) {
    EXPECT_EQ(rest[t].cell, trials[t].cell) << t;
    EXPECT_EQ(rest[t].params, trials[t].params) << t;
  }
  // A logged controller that is not this run's candidate (another seed's set) is refused on replay.
  TrialRecord forged = trials[0];
  forged.params[0] = forged.params[0] > 0.5 ? 0.1 : 0.9;
  Adapter check(map, c, 5);
  EXPECT_THROW(check.replay(forged), StateError);
  // It learns: the best safe speed of the run beats the first safe trial's.
  const Summary sum = summarize(trials, "");
  ASSERT_TRUE(sum.best_safe.has_value());
  EXPECT_GT(sum.best_safe->speed, trials[static_cast<std::size_t>(*sum.first_safe_trial - 1)].speed);
}
