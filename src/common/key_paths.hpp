// How a settings struct's fields are named in validation messages: bare field
// names by default ("k"), or the key paths of a scenario file ("method.optimizer.k",
// "method.baseline.radius" for optimizer.baseline_radius, "method.adaptive.B_max" for
// optimizer.adaptive.B_max). Private.
#pragma once

#include <map>
#include <string>

namespace hyperspring {

struct KeyPaths {
  std::string prefix;                          ///< prepended to a field's name, e.g. "method.optimizer."
  std::map<std::string, std::string> renamed;  ///< field → full key path, for fields the file names differently
  /// A nested struct's prefix → its own key path prefix, e.g. "adaptive." → "method.adaptive."
  /// (OptimizerSettings::adaptive is the file's method.adaptive section, not method.optimizer.adaptive).
  std::map<std::string, std::string> sections;
  std::string operator()(const std::string& field) const {
    const auto it = renamed.find(field);
    if (it != renamed.end()) return it->second;
    for (const auto& [from, to] : sections)
      if (field.compare(0, from.size(), from) == 0) return to + field.substr(from.size());
    return prefix + field;
  }
};

}  // namespace hyperspring
