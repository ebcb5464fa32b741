#pragma once
// The adaptation algorithms by name: each is a selection rule (selection_rule.hpp) with its
// description and the option sections it reads. The CLI, experiment configs, Python
// (safeite.algorithms()), the dashboard and help texts read names, descriptions and defaults
// here; nothing else lists the algorithms.
//
// Adding an algorithm: one file in src/ite/rules/ that returns its AlgorithmInfo, its declaration
// and list entry in src/ite/rules/builtin.cpp, the file in src/ite/CMakeLists.txt, and its tests. Code
// outside the library (a test, a user's program) may register its own with register_algorithm() before it
// parses a config that names it. Registration is not thread-safe: register at start-up, before any adaptation
// runs.

#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "safeite/core/field.hpp"
#include "safeite/ite/selection_rule.hpp"

namespace safeite::ite {

// Keys of the `adapt:` mapping that belong together, declared once by the algorithm that
// introduced them (and readable by others that list the section in AlgorithmInfo::uses).
struct OptionSection {
  std::string name;  // e.g. "risk_budget"
  std::vector<config::Field> fields;
  // Written in every log header, whatever the algorithm (sections older than this rule, whose
  // logs must keep their headers); otherwise written when the algorithm uses the section or a
  // value differs from its default.
  bool always_written = false;
  // In the log of an algorithm that uses the section, a key absent from the header reads as this
  // value (what the runs logged before the key existed did), not as its default.
  std::map<std::string, nlohmann::json> absent_in_old_logs;
  // Checks that involve other settings (e.g. a budget <= the trial budget); throws InvalidArgument.
  std::function<void(const AdaptConfig&)> check;
};

// Which models take the candidates' own values (the map's, for the map's elites) as their prior mean
// (Cully et al. 2015). A model that does not has a constant prior mean at every candidate: the mean of
// those values in its GP units, so that only the per-cell information is removed (site-flat,
// site-speed-prior, site-safety-prior; docs/adaptation.md, "Ablations of the map prior").
struct PriorMeans {
  bool speed = true;
  bool constraints = true;  // every constraint GP
};

// The candidates an algorithm's models are over when they are not the map's elites (cbo's random
// controllers): one row per candidate of `candidates` (GP inputs, prior values in physical units,
// controller parameters, descriptors, the ids logged as "cell"), with the safety names, thresholds and
// map hash of the map. `length_scale` is the kernel's in these inputs' units (0: the config's
// length_scale, which is the descriptor space's).
struct CandidateSet {
  MapPrior candidates;
  double length_scale = 0.0;
};

struct AlgorithmInfo {
  std::string name;                     // as typed: "site-budget"
  std::string title;                    // as written in papers and tables: "sIT&E (risk budget)"
  std::string description;              // one sentence for --help and `safe-ite algorithms`
  std::vector<OptionSection> sections;  // the option sections this algorithm declares
  std::vector<std::string> uses;        // other algorithms' sections it reads, by name
  // The best observation that counts is the best *safe* one (summaries, the ratio stop rule), and the
  // ratio rule's maximum runs over the cells predicted safe. False for IT&E only.
  bool safety_aware = true;
  std::function<std::unique_ptr<SelectionRule>(const RuleSetup&)> make;
  // The models' hooks (both read by the Adapter when it builds the models, before make()):
  // which GPs use the map as prior mean (default: all) ...
  PriorMeans map_prior_mean;
  // ... and, if set, the candidates the models are over instead of the map's elites. Called with the
  // map as setup.prior (and the run's seed); make() then gets the returned candidates as its prior.
  std::function<CandidateSet(const RuleSetup&)> candidates;
  // Whether the algorithm takes more maps than the adaptation's own (RuleSetup::maps; site-multi). The
  // Adapter refuses more maps for any other.
  bool multi_map = false;

  // This algorithm's sections and the ones it uses, by name.
  std::vector<std::string> section_names() const;
};

// Adds an algorithm and its sections; throws InvalidArgument if the name, a section or a key is
// taken, or a used section is unknown.
void register_algorithm(AlgorithmInfo info);
// Throws InvalidArgument "unknown algorithm 'x' (expected one of ite, moite, ...)".
const AlgorithmInfo& find_algorithm(const std::string& name);
bool has_algorithm(const std::string& name);
// Every algorithm's name, in registration order (the built-ins first).
std::vector<std::string> algorithm_names();
// The names joined for messages: "ite, moite, site, site-delta, site-budget, safeopt".
std::string algorithm_list();
// Checks that `name` is registered and returns it (throws as find_algorithm).
std::string parse_algorithm(const std::string& name);

// Every registered section, in registration order.
std::vector<const OptionSection*> option_sections();
const OptionSection& find_section(const std::string& name);
// The section declaring `key` (a top-level key such as "budget" or a dotted one such as
// "reference.speed"), with its field; nullptr if no algorithm declares it.
struct DeclaredField {
  const OptionSection* section = nullptr;
  const config::Field* field = nullptr;
};
DeclaredField find_option(const std::string& key);

// {name, title, description, safety_aware, options: {key: {default, expected, doc, section}}} for
// each algorithm, in order: `safe-ite algorithms --json`, safeite.algorithms() and the dashboard.
nlohmann::json describe_algorithms();
// The listing of `safe-ite algorithms`: each algorithm, its options with defaults, ranges and help,
// then the settings every algorithm shares.
std::string algorithms_text();
// A fingerprint of every registered algorithm's defaults (io::hex64 of FNV-1a over the resolved
// default config of each): an experiment records it, so that a held-out run can show which frozen
// defaults it ran with.
std::string defaults_fingerprint();
// The same over the algorithms `names` only (in any order; each must be registered): what an
// experiment records, so that adding an algorithm leaves the fingerprint of the others' runs as it was.
std::string defaults_fingerprint(const std::vector<std::string>& names);

}  // namespace safeite::ite
