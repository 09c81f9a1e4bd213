// Parameter checks shared by every registry (registry.hpp).
#include "common/registry.hpp"

#include "common/validation.hpp"

namespace hyperspring::detail {


void check_parameters(const std::vector<ParameterSpec>& specs, const std::map<std::string, double>& values,
                      const std::string& field, const std::string& owner) {
  std::string names;
  for (const ParameterSpec& p : specs) names += (names.empty() ? "" : ", ") + p.name;
  for (const auto& [key, value] : values) {
    const ParameterSpec* spec = nullptr;
    for (const ParameterSpec& p : specs)
      if (p.name == key) spec = &p;
    if (!spec)
      throw_invalid(field + ": '" + key + "' is not a parameter of " + owner +
                    (names.empty() ? " (it takes none)" : " (it takes " + names + ")"));
    const std::string at = field + "['" + key + "']";
    require_finite(at.c_str(), value);
    if (value < spec->min || value > spec->max)
      throw_invalid(at + " must be in [" + format_value(spec->min) + ", " + format_value(spec->max) + "], got " + format_value(value));
  }
}

}  // namespace hyperspring::detail
