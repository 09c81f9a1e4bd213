// The scenario reader of a declared struct (common/fields.hpp): a section's keys are its
// declared fields (those without a file_key), unknown keys are errors with a did-you-mean, and
// each given key is checked for its type only -- number, integer, bool, angle, choice, point,
// or a nested declared section. Values keep the struct's own (the C++ default, or a base
// scene's); value rules are the C++ validation's, which the loader runs on the filled structs.
#pragma once

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "common/fields.hpp"
#include "io/yaml_reader.hpp"

namespace hyperspring::io::detail {

template <class T>
void read_section(const Reader& r, const YAML::Node& v, const std::string& path, T* out,
                  std::vector<std::string>* given = nullptr);

template <class T, class M>
void read_value(const Reader& r, const YAML::Node& v, const std::string& path, const fields::Field<T, M>& f, M* out) {
  if constexpr (std::is_same_v<M, bool>) {
    *out = r.boolean(v, path);
  } else if constexpr (std::is_integral_v<M>) {  // an unsigned one from 0
    *out = static_cast<M>(std::is_unsigned_v<M> ? r.integer(v, path, 0) : r.integer(v, path));
  } else if constexpr (std::is_same_v<M, double>) {
    *out = f.angle ? r.angle(v, path) : r.number(v, path);
  } else if constexpr (std::is_same_v<M, std::string>) {
    *out = f.choices ? r.choice(v, path, *f.choices) : r.string(v, path, "a string");
  } else if constexpr (std::is_same_v<M, Vector2d>) {
    *out = r.vec2(v, path);
  } else if constexpr (std::is_same_v<M, RowMatrixX2d>) {
    *out = r.points(v, path, 1);
  } else if constexpr (fields::is_named_enum_v<M>) {
    const std::vector<std::string> names = fields::enum_names<M>();
    const bool on_off = std::find(names.begin(), names.end(), "on") != names.end();
    if (on_off && kind_of(v) == ScalarKind::boolean)  // YAML 1.1 reads bare on / off as booleans
      fields::enum_from_name(as_bool(v) ? "on" : "off", out);
    else
      fields::enum_from_name(r.choice(v, path, names), out);
  } else if constexpr (std::is_same_v<M, std::optional<double>>) {
    *out = r.number(v, path);
  } else if constexpr (fields::is_declared_v<M>) {
    read_section(r, v, path, out);
  } else {
    // Fields of other types (maps, undeclared structs) are read elsewhere: they carry a file_key.
    throw std::logic_error(std::string("no scenario reader for field ") + f.name);
  }
}

template <class T>
void read_section(const Reader& r, const YAML::Node& v, const std::string& path, T* out,
                  std::vector<std::string>* given) {
  std::vector<std::string> keys;
  fields::for_each_field<T>([&](const auto& f) {
    if (f.in_section()) keys.emplace_back(f.name);
  });
  const YAML::Node d = r.mapping(v, path, keys);
  const YAML::Node& cd = d;
  fields::for_each_field<T>([&](const auto& f) {
    if (!f.in_section() || !cd[f.name]) return;
    read_value(r, cd[f.name], join(path, f.name), f, &(out->*f.member));
    if (given) given->emplace_back(f.name);
  });
}

/// The entries of mapping `v` but `keys` (a section's keys that are no field of its struct).
inline YAML::Node without_keys(const YAML::Node& v, const std::vector<std::string>& keys) {
  if (!v || !v.IsMap()) return v;
  YAML::Node rest(YAML::NodeType::Map);
  for (const auto& kv : v)
    if (std::find(keys.begin(), keys.end(), kv.first.Scalar()) == keys.end()) rest[kv.first] = kv.second;
  return rest;
}

}  // namespace hyperspring::io::detail
