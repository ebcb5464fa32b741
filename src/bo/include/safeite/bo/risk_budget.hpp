#pragma once
// A whole-run risk budget (site-budget): the user accepts B unsafe trials in expectation over a run of T
// trials. By linearity of expectation the expected number of unsafe trials is the sum of each trial's
// P(unsafe), so a run whose trials' P(unsafe) never sum past B keeps E[#unsafe] <= B when the models are
// calibrated. This is the joint chance constraint of risk allocation (Ono & Williams 2008, "Iterative risk
// allocation"; Blackmore & Ono 2009), applied to the trials of a run instead of the steps of a plan; the
// sum here is exact, not Boole's bound.
//
// Allocation: trial t (1-based) may take a candidate with P(unsafe) <= cap_t,
//   cap_t = R_t * w_t / sum_{s=t..T} w_s,   w_s = s^-gamma,   R_t = max(0, B - spent_t),
// i.e. the remaining budget shared over the remaining trials in proportion to a weight that decreases
// with the trial number. gamma = 0 spends evenly (cap = R / trials left); gamma = 1 (default) is
// front-loaded like 1/t: the first of 30 trials may take a quarter of B (P(unsafe) 0.5 for B = 2),
// because a trial early in the run informs every later choice, a late one few. A cap that is not used
// (the chosen cell was safer) stays in R and is shared again.
// Allowances (site-budget's defaults: floor 0.4, tolerance 0; docs/adaptation.md): while R_t > 0 the cap is
// at least min(floor, R_t), so that risk is not hoarded for the last trials; and it is never below the
// tolerance, so that a spent budget still lets ECI choose among cells the models call nearly safe.
//
// Spent (accounting):
//   observed (default): the unsafe trials observed so far. A trial's predicted P(unsafe) is what it may
//     take (<= its cap); once it has run, its charge settles to the outcome (1 unsafe, 0 safe), so
//     R_t = B - U_t is what the run may still expect to spend given what is known. With calibrated models
//     E[unsafe trials] <= B (up to the overshoot of one trial taken with less than 1 left); whatever the
//     models' bias the count stays below B + 1 (but for the safest-cell fallback once R = 0); and
//     pessimistic models (risk predicted, never realised) do not exhaust the budget on safe trials.
//   predicted: the larger of the sum of the predicted charges and the unsafe trials observed: predictions
//     spend the budget even when the trials were safe (stricter and slower).
//
// Calibration (optional, budget_calibration): the damage moves the robot away from the map, so the
// models' P(unsafe) can be optimistic. When U_t unsafe trials have been observed against E_t predicted,
// the cap (share and floor) is multiplied by min(1, E_t / U_t): a run whose falls came sooner than
// predicted takes smaller risks per trial and keeps its budget for later, better informed trials; a
// run whose models were right or pessimistic is unchanged. A heuristic inspired by adaptive conformal
// inference (Gibbs & Candes 2021), whose additive update carries a long-run guarantee; this
// multiplicative one does not (docs/adaptation.md).

namespace safeite::bo {

enum class RiskAccounting { kObserved, kPredicted };

class RiskBudget {
 public:
  // total: B >= 0 (finite, <= horizon); horizon: T >= 1; spending: gamma >= 0 (finite, <= 10).
  // Throws InvalidArgument naming the bad value.
  // floor: while budget is left, a trial may take at least min(floor, what is left); tolerance: a
  // P(unsafe) every trial may take, even once the budget is spent. Both in [0, 1], default 0.
  // calibrate: scale the cap by min(1, expected / unsafe observed) once a trial was unsafe.
  RiskBudget(double total, int horizon, double spending = 1.0,
             RiskAccounting accounting = RiskAccounting::kObserved, double floor = 0.0,
             double tolerance = 0.0, bool calibrate = false);

  // The cap on P(unsafe) for trial `trial` (1-based), from what is left now. Trials beyond the horizon
  // get the whole remainder. In [0, 1].
  double cap(int trial) const;
  // Charges a finished trial: its predicted P(unsafe) (clipped to [0, 1]) and whether it was unsafe.
  void charge(double p_unsafe, bool observed_unsafe);

  double total() const { return total_; }
  int horizon() const { return horizon_; }
  double spending() const { return spending_; }
  double floor() const { return floor_; }
  double tolerance() const { return tolerance_; }
  bool calibrate() const { return calibrate_; }
  // min(1, expected / unsafe observed) with calibration once a trial was unsafe; 1 otherwise.
  double calibration() const;
  RiskAccounting accounting() const { return accounting_; }
  double expected() const { return expected_; }  // sum of the predicted P(unsafe) charged
  int unsafe_observed() const { return unsafe_; }
  double spent() const;
  double remaining() const;

 private:
  double weight(int trial) const;

  double total_;
  int horizon_;
  double spending_;
  RiskAccounting accounting_;
  double floor_;
  double tolerance_;
  bool calibrate_;
  double expected_ = 0.0;
  int unsafe_ = 0;
};

}  // namespace safeite::bo
