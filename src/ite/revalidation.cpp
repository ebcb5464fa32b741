#include "safeite/ite/revalidation.hpp"

#include <chrono>

#include "safeite/core/error.hpp"
#include "safeite/core/format.hpp"
#include "safeite/ite/summary.hpp"

namespace safeite::ite {

std::optional<TrialRequest> recommended_gait(const std::vector<TrialRecord>& trials) {
  const Summary s = summarize(trials, "");
  if (!s.best_safe) return std::nullopt;
  const TrialRecord& best = trials.at(static_cast<std::size_t>(s.best_safe->trial - 1));
  if (best.trial != s.best_safe->trial) {
    throw InvalidArgument("recommended_gait: trial records must be numbered 1, 2, ... in order");
  }
  return TrialRequest{best.trial, best.cell, best.params, best.descriptor};
}

RerunRequest rerun_request(const RevalidationPlan& plan, const TrialRequest& gait, int rerun) {
  RerunRequest r{rerun, plan.total(), plan.is_noisy(rerun), gait};
  validate_request(r);
  return r;
}

std::vector<RerunRecord> revalidate(Robot& robot, const RevalidationPlan& plan, const TrialRequest& gait,
                                    const std::vector<double>& thresholds, int done,
                                    const std::function<void(const RerunRecord&)>& on_rerun) {
  plan.validate();
  std::vector<RerunRecord> records;
  for (int k = done + 1; k <= plan.total(); ++k) {
    const RerunRequest request = rerun_request(plan, gait, k);
    const auto start = std::chrono::steady_clock::now();
    Observation obs = robot.rerun(request);
    if (obs.wall_time <= 0) {
      obs.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    records.push_back(make_rerun_record(request, obs, thresholds));
    if (on_rerun) on_rerun(records.back());
  }
  return records;
}

std::optional<double> RevalidationSummary::safe_share() const {
  if (noisy == 0) return std::nullopt;
  return static_cast<double>(noisy_safe) / noisy;
}

std::optional<bool> RevalidationSummary::noise_free_is_safe() const {
  if (noise_free == 0) return std::nullopt;
  return noise_free_safe == noise_free;
}

std::optional<bool> RevalidationSummary::recovered() const {
  if (!trial) return false;
  if (noisy + noise_free == 0) return std::nullopt;
  // In counts, so that 4 of 5 is not lost to rounding: noisy_safe >= share x noisy.
  const bool noisy_ok = noisy == 0 || noisy_safe >= kRecoveredSafeShare * noisy - 1e-9;
  return noise_free_is_safe().value_or(true) && noisy_ok;
}

namespace {

// Mean speed of the re-runs that ran, or none.
std::optional<double> mean_speed(double sum, int ran) {
  if (ran == 0) return std::nullopt;
  return sum / ran;
}

}  // namespace

RevalidationSummary summarize_revalidation(const std::vector<TrialRecord>& trials,
                                           const std::vector<RerunRecord>& reruns) {
  RevalidationSummary s;
  if (const auto gait = recommended_gait(trials)) s.trial = gait->trial;
  double noisy_sum = 0, noise_free_sum = 0;
  int noisy_ran = 0, noise_free_ran = 0;
  for (const RerunRecord& r : reruns) {
    if (!s.trial || r.trial != *s.trial) {
      throw InvalidArgument("re-run " + std::to_string(r.rerun) + " is of trial " + std::to_string(r.trial) +
                            ", not of the run's best safe trial");
    }
    int& count = r.noise ? s.noisy : s.noise_free;
    int& safe = r.noise ? s.noisy_safe : s.noise_free_safe;
    ++count;
    if (!r.ok) continue;
    safe += r.safe ? 1 : 0;
    (r.noise ? noisy_sum : noise_free_sum) += r.speed;
    ++(r.noise ? noisy_ran : noise_free_ran);
  }
  s.speed = mean_speed(noisy_sum, noisy_ran);
  s.noise_free_speed = mean_speed(noise_free_sum, noise_free_ran);
  return s;
}

std::string to_text(const RevalidationSummary& s) {
  if (!s.trial) return "re-validation: none (no safe trial to deploy)\n";
  if (s.noisy + s.noise_free == 0) return "re-validation: off\n";
  auto speed = [](const std::optional<double>& v) { return v ? format_fixed(*v, 4) + " m/s" : "-"; };
  std::string out = "re-validation of trial " + std::to_string(*s.trial) + "'s gait:";
  if (s.noisy > 0) {
    out += " " + std::to_string(s.noisy_safe) + " of " + std::to_string(s.noisy) +
           " noisy re-runs safe, mean " + speed(s.speed) + ";";
  }
  if (s.noise_free > 0) {
    out +=
        " noise-free " + speed(s.noise_free_speed) + ", " + (*s.noise_free_is_safe() ? "safe;" : "UNSAFE;");
  }
  return out + (*s.recovered() ? " recovered\n" : " NOT recovered\n");
}

nlohmann::json to_json(const RevalidationSummary& s) {
  auto value = [](const auto& optional) -> nlohmann::json {
    if (!optional) return nullptr;
    return *optional;
  };
  return {{"trial", value(s.trial)},
          {"noisy_reruns", s.noisy},
          {"noisy_safe", s.noisy_safe},
          {"safe_share", value(s.safe_share())},
          {"speed_m_per_s", value(s.speed)},
          {"noise_free_reruns", s.noise_free},
          {"noise_free_safe", s.noise_free_safe},
          {"noise_free_speed_m_per_s", value(s.noise_free_speed)},
          {"recovered", value(s.recovered())}};
}

}  // namespace safeite::ite
