// A NamedChoice (hyperspring/named_choice.hpp) as Python sees it: the enum value of a
// built-in, the name (str) of a plug-in; set from either, the name checked against the
// registry (ValueError listing the names).
#pragma once

#include <string>
#include <variant>

#include "common.hpp"
#include "common/registry.hpp"
#include "hyperspring/named_choice.hpp"

namespace hyperspring::bindings {

/// What Python passes and gets: the enum of a built-in or the name of a plug-in.
template <class Enum>
using ChoiceValue = std::variant<Enum, std::string>;

template <class Enum, class Entry>
ChoiceValue<Enum> choice_value(const NamedChoice<Enum>& choice, const detail::Registry<Entry>& registry) {
  const Entry* e = registry.find(choice.name());
  if (e && e->id) return *e->id;
  return choice.name();
}

template <class Enum, class Entry>
NamedChoice<Enum> choice_from(const ChoiceValue<Enum>& value, const detail::Registry<Entry>& registry,
                              const char* field) {
  if (const std::string* name = std::get_if<std::string>(&value)) return NamedChoice<Enum>(registry.get(*name, field).name);
  return NamedChoice<Enum>(std::get<Enum>(value));
}

}  // namespace hyperspring::bindings
