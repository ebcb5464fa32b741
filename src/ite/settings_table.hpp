#pragma once
// The field table of AdaptConfig's model and run settings (the members shared by every
// algorithm): how each is read, written and checked. Private to src/ite; the algorithms' own
// options are declared in their option sections (algorithm_registry.hpp).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "safeite/core/field.hpp"
#include "safeite/ite/adapt_config.hpp"

namespace safeite::ite {

struct ModelSetting {
  // How a log header without the key reads: an error (keys every header has), the default, or
  // `legacy` (what runs logged before the key existed did).
  enum class InLog { kRequired, kDefault, kLegacy };

  config::Field field;
  nlohmann::json (*get)(const AdaptConfig&);
  void (*set)(AdaptConfig&, const nlohmann::json&);  // the value already checked by `field`
  InLog in_log = InLog::kRequired;
  nlohmann::json legacy = nullptr;
  bool (*written)(const AdaptConfig&) = nullptr;  // nullptr: written in every header
};

const std::vector<ModelSetting>& model_settings();
const ModelSetting* find_model_setting(const std::string& key);

}  // namespace safeite::ite
