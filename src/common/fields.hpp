// Field declarations: every settings and result struct states its fields once -- name,
// member, unit, range, one-line doc -- in a Declared<T> specialisation (the defaults are the
// struct's own). The scenario reader (io/field_reader.hpp), the Python bindings
// (bindings/declared.hpp), the Python field listing and the generated docs tables all walk
// that one list. Enumerations state their names once in an EnumNames<E> specialisation.
//
// A plain constexpr tuple rather than a reflection library: the declarations carry what no
// C++17 reflection library does (units, ranges, docs, where a key lives in a file), and each
// consumer visits the typed member pointers, so nothing is type-erased.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace hyperspring::fields {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A value range: [lo, hi] with either end open; infinite ends are unbounded.
struct Bounds {
  double lo = -kInf;
  double hi = kInf;
  bool lo_open = false;
  bool hi_open = false;
};
constexpr Bounds any{};
constexpr Bounds positive{0.0, kInf, true, false};
constexpr Bounds non_negative{0.0, kInf, false, false};
constexpr Bounds at_least(double lo) { return Bounds{lo, kInf, false, false}; }
constexpr Bounds closed(double lo, double hi) { return Bounds{lo, hi, false, false}; }
constexpr Bounds half_open(double lo, double hi) { return Bounds{lo, hi, false, true}; }

/// "> 0", ">= 1", "in [0, 1)", "" for any.
inline std::string bounds_text(const Bounds& b) {
  const auto num = [](double x) {
    std::string s = std::to_string(x);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  };
  const bool lo = b.lo > -kInf, hi = b.hi < kInf;
  if (lo && hi) return "in " + std::string(b.lo_open ? "(" : "[") + num(b.lo) + ", " + num(b.hi) + (b.hi_open ? ")" : "]");
  if (lo) return (b.lo_open ? "> " : ">= ") + num(b.lo);
  if (hi) return (b.hi_open ? "< " : "<= ") + num(b.hi);
  return "";
}

/// One declared field of struct T with C++ type M.
template <class T, class M>
struct Field {
  using Owner = T;
  using Type = M;
  const char* name;
  M T::*member;
  const char* unit;  ///< SI unit ("m", "rad/s", ...); "" for non-dimensional or non-numeric
  Bounds bounds;
  const char* doc;
  const char* rule = "";      ///< a rule naming other fields ("<= controller.control_rate"), checked by validate
  const char* file_key = "";  ///< set: the field is not a key of its section; the file gives it here
  bool angle = false;         ///< read as an angle (radians or "20deg")
  const std::vector<std::string>* choices = nullptr;  ///< a string field's allowed values

  constexpr Field with_rule(const char* r) const { Field f = *this; f.rule = r; return f; }
  constexpr Field from_key(const char* k) const { Field f = *this; f.file_key = k; return f; }
  constexpr Field as_angle() const { Field f = *this; f.angle = true; return f; }
  Field one_of(const std::vector<std::string>* c) const { Field f = *this; f.choices = c; return f; }
  /// A key of its own section in a scenario file.
  constexpr bool in_section() const { return file_key[0] == '\0'; }
};

template <class T, class M>
constexpr Field<T, M> field(const char* name, M T::*member, const char* unit, Bounds bounds, const char* doc) {
  return Field<T, M>{name, member, unit, bounds, doc};
}

/// Specialised for every declared struct: `name` (the Python class name) and `fields()`, a
/// tuple of Field<T, M>.
template <class T>
struct Declared;

template <class T, class = void>
struct is_declared : std::false_type {};
template <class T>
struct is_declared<T, std::void_t<decltype(Declared<T>::fields())>> : std::true_type {};
template <class T>
constexpr bool is_declared_v = is_declared<T>::value;

/// Calls `f(field)` for every declared field of T, in declaration order.
template <class T, class F>
void for_each_field(F&& f) {
  std::apply([&](const auto&... each) { (f(each), ...); }, Declared<T>::fields());
}

// ---- enumerations ----

template <class E>
struct EnumEntry {
  E value;
  const char* name;
  const char* doc;
};

/// Specialised for every enum a file or Python names: `name` and `entries` (std::array of EnumEntry).
template <class E>
struct EnumNames;

template <class E, class = void>
struct is_named_enum : std::false_type {};
template <class E>
struct is_named_enum<E, std::void_t<decltype(EnumNames<E>::entries)>> : std::true_type {};
template <class E>
constexpr bool is_named_enum_v = is_named_enum<E>::value;

template <class E>
std::vector<std::string> enum_names() {
  std::vector<std::string> out;
  for (const auto& e : EnumNames<E>::entries) out.emplace_back(e.name);
  return out;
}

/// The name of `value`, or "" for a value outside the table.
template <class E>
const char* enum_name(E value) {
  for (const auto& e : EnumNames<E>::entries)
    if (e.value == value) return e.name;
  return "";
}

/// The value named `name`; false when there is none.
template <class E>
bool enum_from_name(const std::string& name, E* out) {
  for (const auto& e : EnumNames<E>::entries)
    if (name == e.name) {
      *out = e.value;
      return true;
    }
  return false;
}

}  // namespace hyperspring::fields
