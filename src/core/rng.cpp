#include "safeite/core/rng.hpp"

#include <cmath>
#include <cstring>
#include <sstream>

#include "safeite/core/error.hpp"

namespace safeite {

namespace {
inline std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
__extension__ typedef unsigned __int128 u128;
}  // namespace

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t s = seed ^ (0x632be59bd9b4e019ULL * (index + 1));
  splitmix64(s);
  return splitmix64(s);
}

Rng::Rng(std::uint64_t seed) : seed_(seed) {
  std::uint64_t sm = seed;
  for (auto& word : s_) word = splitmix64(sm);
}

Rng::result_type Rng::operator()() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::uniform() { return static_cast<double>((*this)() >> 11) * 0x1.0p-53; }

double Rng::uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

std::uint64_t Rng::below(std::uint64_t n) {
  if (n == 0) throw InvalidArgument("Rng::below: n must be > 0");
  // Lemire's nearly divisionless method.
  u128 m = static_cast<u128>((*this)()) * n;
  auto low = static_cast<std::uint64_t>(m);
  if (low < n) {
    const std::uint64_t threshold = (0 - n) % n;
    while (low < threshold) {
      m = static_cast<u128>((*this)()) * n;
      low = static_cast<std::uint64_t>(m);
    }
  }
  return static_cast<std::uint64_t>(m >> 64);
}

double Rng::normal() {
  if (has_cached_normal_) {
    has_cached_normal_ = false;
    return cached_normal_;
  }
  double u, v, s;
  do {
    u = uniform(-1.0, 1.0);
    v = uniform(-1.0, 1.0);
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double f = std::sqrt(-2.0 * std::log(s) / s);
  cached_normal_ = v * f;
  has_cached_normal_ = true;
  return u * f;
}

Rng Rng::split(std::uint64_t index) const { return Rng(mix_seed(seed_, index)); }

std::string Rng::state() const {
  std::uint64_t bits;
  std::memcpy(&bits, &cached_normal_, sizeof bits);
  std::ostringstream out;
  out << std::hex << seed_ << ' ' << s_[0] << ' ' << s_[1] << ' ' << s_[2] << ' ' << s_[3] << ' '
      << (has_cached_normal_ ? 1 : 0) << ' ' << bits;
  return out.str();
}

void Rng::set_state(const std::string& text) {
  std::istringstream in(text);
  std::uint64_t seed, a, b, c, d, bits;
  int cached;
  in >> std::hex >> seed >> a >> b >> c >> d >> cached >> bits;
  if (!in || (cached != 0 && cached != 1) || (a | b | c | d) == 0) {
    throw InvalidArgument("Rng::set_state: malformed RNG state '" + text + "'");
  }
  seed_ = seed;
  s_ = {a, b, c, d};
  has_cached_normal_ = cached == 1;
  std::memcpy(&cached_normal_, &bits, sizeof bits);
}

bool Rng::operator==(const Rng& o) const {
  return seed_ == o.seed_ && s_ == o.s_ && has_cached_normal_ == o.has_cached_normal_ &&
         (!has_cached_normal_ || cached_normal_ == o.cached_normal_);
}

}  // namespace safeite
