#pragma once
// Variation operators on solutions in [0, 1]^n. Every child is clipped back into [0, 1].

#include <cstddef>
#include <string>

#include "safeite/core/config.hpp"
#include "safeite/core/rng.hpp"

namespace safeite::qd {

enum class VariationKind {
  // x_i += sigma * N(0, 1) for each gene with probability `rate`.
  kGaussian,
  // Deb & Agrawal's polynomial mutation (as in sferes2 / NSGA-II) for each gene with probability
  // `rate`: u ~ U[0,1), delta = (2u)^(1/(eta+1)) - 1 if u < 0.5 else 1 - (2(1-u))^(1/(eta+1)),
  // x_i += delta (the domain's width is 1).
  kPolynomial,
  // Iso+line-dd (Vassiliades & Mouret 2018, "Discovering the elite hypervolume by leveraging
  // interspecies correlation", GECCO): x + iso_sigma * N(0, I) + line_sigma * N(0, 1) * (y - x),
  // with y a second elite chosen uniformly.
  kIsoLineDD,
};

VariationKind parse_variation_kind(const std::string& name);  // "gaussian", "polynomial", "iso_line_dd"
const char* variation_kind_name(VariationKind kind);

struct VariationConfig {
  VariationKind kind = VariationKind::kIsoLineDD;
  double sigma = 0.1;       // gaussian: standard deviation per gene
  double rate = 1.0;        // gaussian, polynomial: per-gene mutation probability in (0, 1]
  double eta = 20.0;        // polynomial: distribution index (> 0; larger = smaller steps)
  double iso_sigma = 0.01;  // iso_line_dd: isotropic standard deviation
  double line_sigma = 0.2;  // iso_line_dd: standard deviation along the line between the parents
};

// Throws InvalidArgument naming the bad parameter.
void validate(const VariationConfig& config);

// Parses {operator: iso_line_dd, iso_sigma: 0.01, line_sigma: 0.2} (or gaussian: sigma, rate;
// polynomial: eta, rate); parameters of other operators are rejected as unknown keys.
VariationConfig parse_variation_config(const config::Node& node);
// The inverse of parse_variation_config: the operator and its own parameters only.
YAML::Node to_yaml_node(const VariationConfig& config);

class Variation {
 public:
  explicit Variation(const VariationConfig& config);

  // Writes a child of `parent` (and `other`, used by iso_line_dd only; may equal parent) into
  // `child`; all three hold n values, `child` must not alias the parents.
  void apply(const double* parent, const double* other, double* child, std::size_t n, Rng& rng) const;

  bool needs_second_parent() const { return config_.kind == VariationKind::kIsoLineDD; }
  const VariationConfig& config() const { return config_; }

 private:
  VariationConfig config_;
  double inv_eta1_;
};

// Clips a value into [0, 1].
inline double clip01(double x) { return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x); }

}  // namespace safeite::qd
