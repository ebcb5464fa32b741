// IT&E's (UCB) and MO-IT&E's (EHVI) choices recomputed from a run's logged trials by a reference written
// here, apart from the library: a dense GP posterior solved with Eigen's LLT (not gp::CandidateGp nor
// gp::GaussianProcess), UCB by hand, and the 2-D EHVI in physical units (m/s and -BW) by a horizontal
// strip decomposition with our own normal functions (the library cuts vertical strips in GP units).
// Every logged cell must be the argmax of the recomputed acquisition over the untried cells, and the
// logged acquisition value must match. (sIT&E's counterpart: test_adapter.cpp,
// ChosenCellIsTheArgmaxOfTheAcquisitionRecomputedFromTheLog.)
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "safeite/ite/adapter.hpp"

using namespace safeite::ite;

namespace {

constexpr double kThreshold = 1.75;

// A 12 x 12 map: speed bump at (0.7, 0.6), safety 1 + 1.5 x0. The damaged robot's bump is at (0.8, 0.4)
// and its safety 1 + 1.5 x0 + 0.1 x1 (as in test_adapter.cpp).
MapPrior make_prior(int side) {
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
    p.speed(i) = 0.4 * std::exp(-((x0 - 0.7) * (x0 - 0.7) + (x1 - 0.6) * (x1 - 0.6)) / 0.08) + 0.02;
    p.safety(i, 0) = 1.0 + 1.5 * x0;
    p.solutions.push_back({x0, x1});
    p.descriptors.push_back({x0, x1});
    p.cells.push_back(500 + 3 * i);
  }
  return p;
}

// Runs the adaptation and returns its trials as read back from their log lines.
std::vector<TrialRecord> logged_run(const MapPrior& prior, const AdaptConfig& config) {
  Adapter a(prior, config);
  std::vector<TrialRecord> out;
  while (!a.done()) {
    const Proposal& p = a.ask();
    const Eigen::RowVectorXd x = prior.inputs.row(p.candidate);
    Observation o;
    o.ok = true;
    o.speed = 0.3 * std::exp(-((x(0) - 0.8) * (x(0) - 0.8) + (x(1) - 0.4) * (x(1) - 0.4)) / 0.08) + 0.02;
    o.safety = {1.0 + 1.5 * x(0) + 0.1 * x(1)};
    const TrialRecord r = a.tell(o);
    out.push_back(trial_from_json(nlohmann::json::parse(to_json(r).dump())));
  }
  return out;
}

struct Posterior {
  Eigen::VectorXd mean, sd;
};

// GP posterior over every candidate of a squared-exponential GP, k(a, b) = s^2 exp(-|a - b|^2 / (2 l^2)),
// with prior mean `prior` and observations y at rows `at` (noise variance `noise`).
Posterior dense_posterior(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& prior,
                          const std::vector<Eigen::Index>& at, const Eigen::VectorXd& y, double length,
                          double signal, double noise) {
  const auto n = static_cast<Eigen::Index>(at.size());
  const Eigen::Index m = inputs.rows();
  auto k = [&](Eigen::Index a, Eigen::Index b) {
    return signal * std::exp(-(inputs.row(a) - inputs.row(b)).squaredNorm() / (2 * length * length));
  };
  Eigen::MatrixXd kxx(n, n), kcx(m, n);
  Eigen::VectorXd resid(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    resid(i) = y(i) - prior(at[static_cast<std::size_t>(i)]);
    for (Eigen::Index j = 0; j < n; ++j)
      kxx(i, j) = k(at[static_cast<std::size_t>(i)], at[static_cast<std::size_t>(j)]);
    kxx(i, i) += noise;
    for (Eigen::Index c = 0; c < m; ++c) kcx(c, i) = k(c, at[static_cast<std::size_t>(i)]);
  }
  Posterior post{prior, Eigen::VectorXd::Constant(m, std::sqrt(signal))};
  if (n == 0) return post;
  const Eigen::LLT<Eigen::MatrixXd> llt(kxx);
  post.mean += kcx * llt.solve(resid);
  const Eigen::MatrixXd v = llt.matrixL().solve(kcx.transpose());  // n x m
  for (Eigen::Index c = 0; c < m; ++c) post.sd(c) = std::sqrt(std::max(0.0, signal - v.col(c).squaredNorm()));
  return post;
}

// E[max(Y - t, 0)] for Y ~ N(mu, sd^2).
double expected_excess(double mu, double sd, double t) {
  if (sd <= 0) return std::max(mu - t, 0.0);
  const double u = (mu - t) / sd;
  const double pdf = std::exp(-0.5 * u * u) / std::sqrt(2 * M_PI);
  const double cdf = 0.5 * std::erfc(-u / std::sqrt(2.0));
  return sd * pdf + (mu - t) * cdf;
}

// 2-D EHVI, both objectives maximised, front = non-dominated observations strictly above `ref`.
// Horizontal strips: above the highest f2 of the front, z1 runs from ref1; below front point j (sorted by
// f2 descending), z1 runs from that point's f1 down to the next point's f2.
double ehvi(double mu1, double sd1, double mu2, double sd2, std::vector<Eigen::Vector2d> points,
            const Eigen::Vector2d& ref) {
  std::vector<Eigen::Vector2d> front;
  for (const auto& p : points) {
    if (!(p(0) > ref(0) && p(1) > ref(1))) continue;
    bool dominated = false;
    for (const auto& q : points) dominated = dominated || (q(0) >= p(0) && q(1) >= p(1) && q != p);
    if (!dominated) front.push_back(p);
  }
  std::sort(front.begin(), front.end(), [](const auto& a, const auto& b) { return a(1) > b(1); });
  double top = front.empty() ? ref(1) : front[0](1);
  double total = expected_excess(mu2, sd2, top) * expected_excess(mu1, sd1, ref(0));
  for (std::size_t j = 0; j < front.size(); ++j) {
    const double lo = j + 1 < front.size() ? front[j + 1](1) : ref(1);
    total += (expected_excess(mu2, sd2, lo) - expected_excess(mu2, sd2, front[j](1))) *
             expected_excess(mu1, sd1, front[j](0));
  }
  return total;
}

// Checks that each trial's cell is the argmax of score(t, candidate) over the untried candidates and that
// the logged acquisition is the score divided by `unit` (the library's score scale).
template <class Score>
void expect_logged_argmax(const MapPrior& p, const std::vector<TrialRecord>& trials, double unit,
                          Score score) {
  std::vector<bool> tried(static_cast<std::size_t>(p.size()), false);
  for (std::size_t t = 0; t < trials.size(); ++t) {
    const Eigen::VectorXd s = score(t);
    Eigen::Index best = -1;
    for (Eigen::Index i = 0; i < p.size(); ++i) {
      if (!tried[static_cast<std::size_t>(i)] && (best < 0 || s(i) > s(best))) best = i;
    }
    const Eigen::Index chosen = p.candidate_of_cell(trials[t].cell);
    ASSERT_GE(chosen, 0) << "trial " << t + 1;
    EXPECT_FALSE(tried[static_cast<std::size_t>(chosen)]) << "trial " << t + 1 << " repeats a cell";
    // The logged cell is the argmax (a near-tie within rounding would also be accepted).
    EXPECT_GE(s(chosen), s(best) - 1e-9 * std::max(1.0, std::abs(s(best)))) << "trial " << t + 1;
    EXPECT_EQ(chosen, best) << "trial " << t + 1 << ": scores " << s(chosen) << " and " << s(best);
    EXPECT_NEAR(trials[t].acquisition, s(chosen) / unit, 1e-7 * std::max(1.0, std::abs(s(chosen) / unit)))
        << "trial " << t + 1;
    tried[static_cast<std::size_t>(chosen)] = true;
  }
}

}  // namespace

TEST(AdapterReference, IteChoosesTheUcbArgmaxOfAnIndependentPosterior) {
  const MapPrior p = make_prior(12);
  for (double kappa : {0.05, 1.0}) {
    AdaptConfig c;
    c.algorithm = "ite";
    c.set("kappa", kappa);
    c.stopping.max_trials = 15;
    const auto trials = logged_run(p, c);
    ASSERT_EQ(trials.size(), 15u);
    const double scale = p.speed.maxCoeff();  // speed GP units: the map's best speed is 1
    expect_logged_argmax(p, trials, 1.0, [&](std::size_t t) {
      std::vector<Eigen::Index> at;
      Eigen::VectorXd y(static_cast<Eigen::Index>(t));
      for (std::size_t j = 0; j < t; ++j) {
        at.push_back(p.candidate_of_cell(trials[j].cell));
        y(static_cast<Eigen::Index>(j)) = trials[j].speed / scale;
      }
      const Posterior f =
          dense_posterior(p.inputs, p.speed / scale, at, y, c.length_scale, c.signal_variance, c.noise);
      return Eigen::VectorXd(f.mean + kappa * f.sd);
    });
  }
}

TEST(AdapterReference, MoIteChoosesTheEhviArgmaxInPhysicalUnits) {
  const MapPrior p = make_prior(12);
  const double map_max_safety = p.safety.col(0).maxCoeff();
  const double range = map_max_safety - p.safety.col(0).minCoeff();
  struct Case {
    double reference_speed;
    std::optional<double> reference_safety;
  };
  for (const Case& k : {Case{0.0, std::nullopt}, Case{0.05, 1.9}}) {
    AdaptConfig c;
    c.algorithm = "moite";
    c.set("reference.speed", k.reference_speed);
    c.set("reference.safety",
          k.reference_safety ? nlohmann::json(*k.reference_safety) : nlohmann::json(nullptr));
    c.stopping.max_trials = 15;
    const auto trials = logged_run(p, c);
    ASSERT_EQ(trials.size(), 15u);
    const double sscale = p.speed.maxCoeff(), cscale = c.constraint_scale[0];
    // Objectives (maximised): speed in m/s and minus safety in BW.
    const Eigen::Vector2d ref(k.reference_speed, -k.reference_safety.value_or(map_max_safety));
    // The library's EHVI is in units of speed / sscale and (threshold - safety) / range.
    expect_logged_argmax(p, trials, sscale * range, [&](std::size_t t) {
      std::vector<Eigen::Index> at;
      std::vector<Eigen::Vector2d> points;
      Eigen::VectorXd ys(static_cast<Eigen::Index>(t)), yc(static_cast<Eigen::Index>(t));
      for (std::size_t j = 0; j < t; ++j) {
        at.push_back(p.candidate_of_cell(trials[j].cell));
        ys(static_cast<Eigen::Index>(j)) = trials[j].speed / sscale;
        yc(static_cast<Eigen::Index>(j)) = (kThreshold - trials[j].safety[0]) / cscale;
        points.emplace_back(trials[j].speed, -trials[j].safety[0]);
      }
      const Eigen::VectorXd prior_c = (kThreshold - p.safety.col(0).array()) / cscale;
      const Posterior fs =
          dense_posterior(p.inputs, p.speed / sscale, at, ys, c.length_scale, c.signal_variance, c.noise);
      const Posterior fc =
          dense_posterior(p.inputs, prior_c, at, yc, c.length_scale, c.signal_variance, c.noise);
      Eigen::VectorXd score(p.size());
      for (Eigen::Index i = 0; i < p.size(); ++i) {
        // speed = sscale * f_s; -safety = cscale * f_c - threshold
        score(i) = ehvi(sscale * fs.mean(i), sscale * fs.sd(i), cscale * fc.mean(i) - kThreshold,
                        cscale * fc.sd(i), points, ref);
      }
      return score;
    });
  }
}
