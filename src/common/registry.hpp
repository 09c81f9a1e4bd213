// One mechanism for every C++ extension point (obstacle models, robot models): a table of
// entries by name, in registration order. The built-ins are registered where their table is
// first used; a plug-in registers itself with one line in its own file, e.g. a namespace-scope
// `const bool registered = (register_robot_model({...}), true);`. Register before the first
// lookup from another thread. Private.
#pragma once

#include <deque>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace hyperspring::detail {

/// The entries of one extension point; Entry has a `name` (std::string or const char*).
/// References to entries and to names() stay valid as entries are added.
template <class Entry>
class Registry {
 public:
  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

  /// Adds `entry`; std::invalid_argument when its name is empty or already registered.
  const Entry& add(Entry entry) {
    const std::string name = entry.name;
    if (name.empty()) throw std::invalid_argument(kind_ + ": a registered name must not be empty");
    if (find(name)) throw std::invalid_argument(kind_ + " '" + name + "' is already registered");
    entries_.push_back(std::move(entry));
    names_.push_back(name);
    return entries_.back();
  }
  /// The entry named `name`, or nullptr.
  const Entry* find(const std::string& name) const {
    for (const Entry& e : entries_)
      if (name == e.name) return &e;
    return nullptr;
  }
  /// The entry named `name`; std::invalid_argument "<what> must be one of a, b, got 'x'".
  const Entry& get(const std::string& name, const std::string& what) const {
    if (const Entry* e = find(name)) return *e;
    throw std::invalid_argument(what + " must be one of " + listed() + ", got '" + name + "'");
  }
  const std::deque<Entry>& entries() const { return entries_; }
  /// The names in registration order (a scenario field's allowed values point here).
  const std::vector<std::string>& names() const { return names_; }
  /// "a, b, c": the names for messages.
  std::string listed() const {
    std::string out;
    for (const std::string& n : names_) out += (out.empty() ? "" : ", ") + n;
    return out;
  }
  const std::string& kind() const { return kind_; }

 private:
  std::string kind_;
  std::deque<Entry> entries_;
  std::vector<std::string> names_;
};

}  // namespace hyperspring::detail
