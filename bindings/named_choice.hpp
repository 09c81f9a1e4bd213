// A NamedChoice (hyperspring/named_choice.hpp) as Python sees it: the enum value of a
// built-in, the name (str) of a plug-in; set from either, the name checked against the
// registry (ValueError listing the names).
#pragma once

#include <string>

#include "common.hpp"
#include "common/registry.hpp"
#include "hyperspring/named_choice.hpp"

namespace hyperspring::bindings {

template <class Enum, class Entry>
py::object choice_value(const NamedChoice<Enum>& choice, const detail::Registry<Entry>& registry) {
  const Entry* e = registry.find(choice.name());
  if (e && e->id) return py::cast(*e->id);
  return py::str(choice.name());
}

template <class Enum, class Entry>
NamedChoice<Enum> choice_from(const py::object& value, const detail::Registry<Entry>& registry, const char* field) {
  if (py::isinstance<py::str>(value)) return NamedChoice<Enum>(registry.get(value.cast<std::string>(), field).name);
  return NamedChoice<Enum>(value.cast<Enum>());
}

}  // namespace hyperspring::bindings
