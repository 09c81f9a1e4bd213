// One mechanism for every extension point (obstacle models, robot models,
// localisers): a table of entries by name, in registration order, each entry
// declaring the parameters it reads. The built-in entries are registered where
// their table is first used; a plug-in registers itself with one line, e.g. a
// namespace-scope `const bool registered = (register_obstacle_model(...), true);`
// in its own file. Register before the first lookup from another thread. Private.
#pragma once

#include <cmath>
#include <deque>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace hyperspring::detail {

/// One numeric parameter an entry reads: name, default, inclusive range, unit, one-line doc.
struct ParameterSpec {
  std::string name;
  double default_value = 0.0;
  double min = -HUGE_VAL;
  double max = HUGE_VAL;
  std::string unit;  ///< SI unit, "" if non-dimensional
  std::string doc;
};

/// `values` checked against `specs`: every key declared, every value finite and in range;
/// std::invalid_argument naming `field`['key'] and `owner` (e.g. "model example").
void check_parameters(const std::vector<ParameterSpec>& specs, const std::map<std::string, double>& values,
                      const std::string& field, const std::string& owner);

/// The entries of one extension point. Entry has a `std::string name` and a
/// `std::vector<ParameterSpec> parameters`. References stay valid as entries are added.
template <class Entry>
class Registry {
 public:
  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

  /// Adds `entry`; std::invalid_argument when its name is empty or already registered.
  const Entry& add(Entry entry) {
    if (entry.name.empty()) throw std::invalid_argument(kind_ + ": a registered name must not be empty");
    if (find(entry.name)) throw std::invalid_argument(kind_ + " '" + entry.name + "' is already registered");
    entries_.push_back(std::move(entry));
    return entries_.back();
  }
  /// The entry named `name`, or nullptr.
  const Entry* find(const std::string& name) const {
    for (const Entry& e : entries_)
      if (e.name == name) return &e;
    return nullptr;
  }
  /// The entry named `name`; std::invalid_argument "<field> must be one of a, b, got 'x'".
  const Entry& get(const std::string& name, const std::string& field) const {
    if (const Entry* e = find(name)) return *e;
    throw std::invalid_argument(field + " must be one of " + listed() + ", got '" + name + "'");
  }
  const std::deque<Entry>& entries() const { return entries_; }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const Entry& e : entries_) out.push_back(e.name);
    return out;
  }
  /// "a, b, c": the names for messages.
  std::string listed() const {
    std::string out;
    for (const Entry& e : entries_) out += (out.empty() ? "" : ", ") + e.name;
    return out;
  }
  const std::string& kind() const { return kind_; }

 private:
  std::string kind_;
  std::deque<Entry> entries_;
};

}  // namespace hyperspring::detail
