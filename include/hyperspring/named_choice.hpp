// One selector per extension point: a registered name (the registries' key), set from
// a built-in's enum value or from a name, and compared with either. A plug-in has a
// name only. The name is checked where the settings are validated.
#pragma once

#include <ostream>
#include <string>
#include <utility>

namespace hyperspring {

/// `Enum` has a `const char* choice_name(Enum)` in its namespace (the registered name of a
/// built-in, from the registry).
template <class Enum>
class NamedChoice {
 public:
  NamedChoice(Enum value) : name_(choice_name(value)) {}  // implicit: s.model = ObstacleModel::none
  NamedChoice(std::string name) : name_(std::move(name)) {}  // implicit: s.model = "none"
  NamedChoice(const char* name) : name_(name) {}
  const std::string& name() const { return name_; }
  friend bool operator==(const NamedChoice& a, const NamedChoice& b) { return a.name_ == b.name_; }
  friend bool operator!=(const NamedChoice& a, const NamedChoice& b) { return a.name_ != b.name_; }
  friend std::ostream& operator<<(std::ostream& os, const NamedChoice& c) { return os << c.name_; }

 private:
  std::string name_;
};

}  // namespace hyperspring
