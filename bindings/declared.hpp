// Python classes from field declarations (common/fields.hpp): one property per declared field
// (points through to_xy), the keyword constructor (T() defaults, each keyword through its
// property), a repr of every field, and the field listing that hyperspring._core.fields(cls)
// returns. Enumerations are bound from their EnumNames table.
#pragma once

#include <functional>
#include <string>
#include <type_traits>

#include "common.hpp"
#include "common/field_checks.hpp"
#include "common/fields.hpp"

namespace hyperspring::bindings {

/// The listing of every declared class, by Python type: fields(cls) reads it.
std::vector<std::pair<PyObject*, std::function<py::list()>>>& declared_listings();

template <class M>
struct is_vector : std::false_type {};

/// Fixed-width double matrices of any row count: "(N, C) float", or "(R, C) float" when fixed.
template <class M>
struct is_double_matrix : std::false_type {};
template <int R, int C, int O, int MR, int MC>
struct is_double_matrix<Eigen::Matrix<double, R, C, O, MR, MC>> : std::bool_constant<(C > 1)> {
  static std::string name() {
    return "(" + (R == Eigen::Dynamic ? std::string("N") : std::to_string(R)) + ", " + std::to_string(C) + ") float";
  }
};
template <class U>
struct is_vector<std::vector<U>> : std::true_type {};

/// The Python-side type name of a declared field's C++ type.
template <class M>
std::string field_type_name() {
  if constexpr (std::is_same_v<M, bool>) return "bool";
  else if constexpr (std::is_integral_v<M>) return "int";
  else if constexpr (std::is_same_v<M, double>) return "float";
  else if constexpr (std::is_same_v<M, std::string>) return "str";
  else if constexpr (std::is_same_v<M, Vector2d>) return "(2,) float";
  else if constexpr (std::is_same_v<M, Pose2>) return "(3,) float";
  else if constexpr (std::is_same_v<M, RowMatrixX2d>) return "(N, 2) float";
  else if constexpr (std::is_same_v<M, PoseMatrix>) return "(N, 3) float";
  else if constexpr (std::is_same_v<M, VectorXd>) return "(N,) float";
  else if constexpr (is_double_matrix<M>::value) return is_double_matrix<M>::name();
  else if constexpr (fields::is_named_enum_v<M>) return fields::EnumNames<M>::name;
  else if constexpr (fields::is_declared_v<M>) return fields::Declared<M>::name;
  else if constexpr (std::is_same_v<M, std::optional<double>>) return "float | None";
  else if constexpr (is_vector<M>::value) return "list[" + field_type_name<typename M::value_type>() + "]";
  else return py::detail::make_caster<M>::name.text;
}

template <class F>
std::string field_docstring(const F& f) {
  std::string s = f.doc;
  if (f.unit[0] != '\0') s += " [" + std::string(f.unit) + "]";
  const std::string range = fields::bounds_text(f.bounds);
  if (!range.empty()) s += ", " + range;
  if (f.rule[0] != '\0') s += (range.empty() ? ", " : "; ") + std::string(f.rule);
  if (f.choices) {
    std::string c;
    for (const std::string& x : *f.choices) c += (c.empty() ? "" : ", ") + ("'" + x + "'");
    s += ": " + c;
  }
  return s;
}

/// One row of fields(cls): name, type, unit, range (text, lo, hi), rule, default, doc, key.
template <class T, class F>
py::dict field_row(const F& f, const T& defaults) {
  using M = typename F::Type;
  py::dict d;
  d["name"] = f.name;
  d["type"] = field_type_name<M>();
  d["unit"] = f.unit;
  d["range"] = fields::bounds_text(f.bounds);
  d["lo"] = f.bounds.lo;
  d["hi"] = f.bounds.hi;
  d["rule"] = f.rule;
  d["default"] = py::cast(defaults.*f.member);
  d["doc"] = f.doc;
  d["key"] = f.file_key;
  if (f.choices) d["choices"] = py::cast(*f.choices);
  if constexpr (fields::is_named_enum_v<M>) d["choices"] = py::cast(fields::enum_names<M>());
  return d;
}

template <class T>
std::string declared_repr(const T& value) {
  py::object self = py::cast(value);
  std::string s = std::string(fields::Declared<T>::name) + "(";
  bool first = true;
  fields::for_each_field<T>([&](const auto& f) {
    s += (first ? "" : ", ") + std::string(f.name) + "=" + std::string(py::str(py::repr(self.attr(f.name))));
    first = false;
  });
  return s + ")";
}

/// Adds the declared fields of T as properties of `cls` and lists them for fields(cls). With
/// `checked`, a numeric field's setter refuses a value outside its declared range.
template <class T, class... Options>
void def_declared_fields(py::class_<T, Options...>& cls, bool writable = true, bool checked = false) {
  fields::for_each_field<T>([&](const auto& f) {
    using M = typename std::decay_t<decltype(f)>::Type;
    const std::string doc = field_docstring(f);
    if constexpr (std::is_same_v<M, Vector2d> || std::is_same_v<M, Pose2>) {  // any array-like, checked
      const auto member = f.member;
      const char* name = f.name;
      if (writable)
        cls.def_property(
            f.name, [member](const T& o) { return o.*member; },
            [member, name](T& o, ArrayLike v) {
              if constexpr (std::is_same_v<M, Pose2>) o.*member = to_pose(v, name);
              else o.*member = to_xy(v, name);
            },
            doc.c_str());
      else
        cls.def_property_readonly(f.name, [member](const T& o) { return o.*member; }, doc.c_str());
    } else if constexpr (std::is_arithmetic_v<M> && !std::is_same_v<M, bool>) {
      if (writable && checked)
        cls.def_property(
            f.name, [member = f.member](const T& o) { return o.*member; },
            [f](T& o, M v) {  // ValueError "<name> must be <range>, got <v>" (common/field_checks.hpp)
              if constexpr (std::is_integral_v<M>) fields::check_integer(f.name, v, f.bounds);
              else fields::check_number(f.name, v, f.bounds);
              o.*(f.member) = v;
            },
            doc.c_str());
      else if (writable)
        cls.def_readwrite(f.name, f.member, doc.c_str());
      else
        cls.def_readonly(f.name, f.member, doc.c_str());
    } else if (writable) {
      cls.def_readwrite(f.name, f.member, doc.c_str());
    } else {
      cls.def_readonly(f.name, f.member, doc.c_str());
    }
  });
  declared_listings().emplace_back(cls.ptr(), [] {
    py::list rows;
    const T defaults{};
    fields::for_each_field<T>([&](const auto& f) { rows.append(field_row(f, defaults)); });
    return rows;
  });
}

/// A settings class: keyword constructor, a property per declared field, a repr of them all.
template <class T>
py::class_<T> bind_declared(py::module_& m, const char* doc, bool checked = false) {
  py::class_<T> cls(m, fields::Declared<T>::name, doc);
  cls.def(py::init([](const py::kwargs& kw) { return from_kwargs<T>(kw, fields::Declared<T>::name); }));
  def_declared_fields(cls, true, checked);
  cls.def("__repr__", [](const T& v) { return declared_repr(v); });
  return cls;
}

/// A Python enum from its EnumNames table.
template <class E>
py::enum_<E> bind_enum(py::module_& m) {
  py::enum_<E> e(m, fields::EnumNames<E>::name, fields::EnumNames<E>::doc);
  for (const auto& entry : fields::EnumNames<E>::entries) e.value(entry.name, entry.value, entry.doc);
  return e;
}

}  // namespace hyperspring::bindings
