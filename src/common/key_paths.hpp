// How a settings struct's fields are named in validation messages: bare field
// names by default ("k"), or the key paths of a scenario file ("method.optimizer.k",
// "method.baseline.radius" for optimizer.baseline_radius). Private.
#pragma once

#include <map>
#include <string>

namespace hyperspring {

struct KeyPaths {
  std::string prefix;                          ///< prepended to a field's name, e.g. "method.optimizer."
  std::map<std::string, std::string> renamed;  ///< field → full key path, for fields the file names differently
  std::string operator()(const std::string& field) const {
    const auto it = renamed.find(field);
    return it != renamed.end() ? it->second : prefix + field;
  }
};

}  // namespace hyperspring
