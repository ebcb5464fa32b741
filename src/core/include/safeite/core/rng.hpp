#pragma once
// Explicit, seeded random number generator passed down to every component
// that draws random numbers: there is no global RNG in safe-ite.
//
// xoshiro256** (Blackman & Vigna 2018, "Scrambled linear pseudorandom number
// generators") seeded through splitmix64. The distributions are our own, so a
// seed gives bit-identical streams on every platform and standard library, and
// the whole state (4 words + a cached normal deviate) can be checkpointed.

#include <array>
#include <cstdint>
#include <string>

namespace safeite {

class Rng {
 public:
  using result_type = std::uint64_t;
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }

  explicit Rng(std::uint64_t seed = 0);

  // Raw 64 random bits (satisfies UniformRandomBitGenerator).
  result_type operator()();

  // Uniform in [0, 1).
  double uniform();
  // Uniform in [lo, hi).
  double uniform(double lo, double hi);
  // Uniform integer in [0, n); n must be > 0. Unbiased (Lemire's method).
  std::uint64_t below(std::uint64_t n);
  // Standard normal deviate (polar Box-Muller; the second deviate is cached).
  double normal();
  double normal(double mean, double stddev) { return mean + stddev * normal(); }

  // An independent generator for sub-task `index` (worker, replicate, trial):
  // its stream depends only on this generator's seed and the index, not on
  // how many numbers were drawn so far.
  Rng split(std::uint64_t index) const;

  std::uint64_t seed() const { return seed_; }

  // Full state, for checkpoints: "seed s0 s1 s2 s3 has_cached cached_bits" in hex.
  std::string state() const;
  // Restores a state written by state(); throws InvalidArgument if malformed.
  void set_state(const std::string& text);

  bool operator==(const Rng& other) const;
  bool operator!=(const Rng& other) const { return !(*this == other); }

 private:
  std::uint64_t seed_;
  std::array<std::uint64_t, 4> s_{};
  bool has_cached_normal_ = false;
  double cached_normal_ = 0.0;
};

// splitmix64 step, also useful for hashing seeds together.
std::uint64_t splitmix64(std::uint64_t& state);
// Combines a seed with an index into a new well-mixed seed.
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t index);

}  // namespace safeite
