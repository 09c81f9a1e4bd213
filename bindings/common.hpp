// Shared conversion helpers for the bindings. Array inputs: a C-contiguous
// float64 (N, 2) array is viewed in place (no copy); any other numeric
// array-like (lists, float32, Fortran order, ...) is converted once to that
// layout. Non-numeric input raises TypeError; a wrong shape or a non-finite
// value raises ValueError naming the argument.
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

#include "hyperspring/method/spring_path_optimizer.hpp"
#include "hyperspring/types.hpp"
#include "common/validation.hpp"

namespace hyperspring::bindings {

namespace py = pybind11;
using CArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// ---- typed handles: what a parameter accepts, as the signature (and so the stub) says it.
// A binding that converts its argument itself (to_points, to_pose, ... below) takes a py::handle,
// which pybind11 names `object` and pybind11-stubgen writes as `typing.Any`. These py::object
// subclasses accept every object exactly like py::handle (the converters still do all the
// checking and raise the errors that name the argument) but carry a type hint: Hinted<H>
// appears in signatures as H::name. Types come from here, at the source, so regenerating the
// stub (scripts/check_stubs.py --write) keeps them; tests/test_stubs.py fails on an array
// parameter typed Any. A hint naming a bound class composes its caster's name
// (py::detail::make_caster<ConvexPolygon>::name), which pybind11 resolves to the Python name.
inline int accept_any_object(PyObject*) { return 1; }

template <class Hint>
class Hinted : public py::object {
 public:
  PYBIND11_OBJECT_DEFAULT(Hinted, object, accept_any_object)
};

struct ArrayLikeHint {
  static constexpr auto name = py::detail::const_name("numpy.typing.ArrayLike");
};
struct OptionalArrayLikeHint {
  static constexpr auto name = py::detail::const_name("numpy.typing.ArrayLike | None");
};
/// Any numeric array-like (list, tuple, ndarray of any real dtype): numpy.typing.ArrayLike.
using ArrayLike = Hinted<ArrayLikeHint>;
/// An array-like or None: `numpy.typing.ArrayLike | None`.
using OptionalArrayLike = Hinted<OptionalArrayLikeHint>;

inline std::string type_name(py::handle obj) { return py::str(py::type::of(obj).attr("__name__")).cast<std::string>(); }

inline std::string shape_string(const CArray& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

/// Converts (or views) `obj` as a C-contiguous float64 array.
inline CArray to_array(py::handle obj, const char* name) {
  if (obj.is_none()) throw py::type_error(std::string(name) + " must be a numeric array, got None");
  // Strings, bytes, datetimes, timedeltas, complex and structured values are not numbers
  // (forcecast would parse or truncate them silently).
  if (const py::array raw = py::array::ensure(obj)) {
    const char kind = raw.dtype().kind();
    if (kind == 'U' || kind == 'S' || kind == 'M' || kind == 'm' || kind == 'c' || kind == 'V')
      throw py::type_error(std::string(name) + " must be a real numeric array, got dtype " +
                           py::str(raw.dtype()).cast<std::string>());
  }
  CArray a = CArray::ensure(obj);
  if (!a) throw py::type_error(std::string(name) + " must be a numeric array-like convertible to float64, got " + type_name(obj));
  return a;
}

/// An (N, 2) float64 array; the returned array owns (or borrows) the data that `points_view` maps.
inline CArray to_points(py::handle obj, const char* name) {
  CArray a = to_array(obj, name);
  if (a.ndim() != 2 || a.shape(1) != 2)
    throw py::value_error(std::string(name) + " must have shape (N, 2), got " + shape_string(a));
  return a;
}

inline Eigen::Map<const RowMatrixX2d> points_view(const CArray& a) {
  return Eigen::Map<const RowMatrixX2d>(a.data(), a.shape(0), 2);
}

/// An (N,) float64 array.
inline CArray to_vector(py::handle obj, const char* name) {
  CArray a = to_array(obj, name);
  if (a.ndim() != 1) throw py::value_error(std::string(name) + " must have shape (N,), got " + shape_string(a));
  return a;
}

inline Eigen::Map<const VectorXd> vector_view(const CArray& a) { return Eigen::Map<const VectorXd>(a.data(), a.shape(0)); }

/// A pose (x, y, θ) from any length-3 sequence.
inline Pose2 to_pose(py::handle obj, const char* name) {
  CArray a = to_array(obj, name);
  if (a.size() != 3) throw py::value_error(std::string(name) + " must be (x, y, theta), got shape " + shape_string(a));
  return Pose2(a.data()[0], a.data()[1], a.data()[2]);
}

// ---- the one settings style: T() defaults from the C++ struct, keyword arguments
// set through the Python properties (each setter's checks apply), a repr of fields.
inline Vector2d to_xy(py::handle obj, const char* name) {
  CArray a = to_array(obj, name);
  if (a.size() != 2) throw py::value_error(std::string(name) + " must be (x, y), got shape " + shape_string(a));
  return Vector2d(a.data()[0], a.data()[1]);
}

inline RowMatrixX2d to_rows(py::handle obj, const char* name) {
  CArray a = to_array(obj, name);
  if (a.ndim() == 1 && a.shape(0) == 0) return RowMatrixX2d(0, 2);
  if (a.ndim() != 2 || a.shape(1) != 2)
    throw py::value_error(std::string(name) + " must have shape (N, 2), got " + shape_string(a));
  return RowMatrixX2d(points_view(a));
}

/// T() with every keyword set through its Python property (so each setter's checks apply).
template <class T>
T from_kwargs(const py::kwargs& kwargs, const char* cls) {
  T value{};
  {
    py::object self = py::cast(&value, py::return_value_policy::reference);
    py::object type = py::type::of(self);
    for (const auto& item : kwargs) {
      const std::string key = py::str(item.first);
      const bool is_field = py::hasattr(type, key.c_str()) &&
                            PyObject_IsInstance(type.attr(key.c_str()).ptr(), reinterpret_cast<PyObject*>(&PyProperty_Type)) == 1;
      if (!is_field) throw py::type_error(std::string(cls) + "() got an unexpected keyword argument '" + key + "'");
      try {
        self.attr(key.c_str()) = item.second;
      } catch (py::error_already_set& e) {
        // An int beyond the field's C++ type: pybind11 says only "incompatible function arguments".
        if (!e.matches(PyExc_TypeError) || !PyLong_Check(item.second.ptr()) || PyBool_Check(item.second.ptr())) throw;
        throw py::value_error(std::string(cls) + "." + key + ": integer out of range, got " +
                              py::repr(item.second).cast<std::string>().substr(0, 40));
      }
    }
  }
  return value;
}

template <class T>
std::string fields_repr(const T& value, const char* cls, std::initializer_list<const char*> names) {
  py::object self = py::cast(value);
  std::string s = std::string(cls) + "(";
  bool first = true;
  for (const char* n : names) {
    s += (first ? "" : ", ") + std::string(n) + "=" + py::repr(self.attr(n)).cast<std::string>();
    first = false;
  }
  return s + ")";
}

#define HS_RW(cls, field, doc) def_readwrite(#field, &cls::field, doc)
#define HS_XY(cls, field, doc)                                                                            \
  def_property(                                                                                           \
      #field, [](const cls& o) { return o.field; },                                                       \
      [](cls& o, ArrayLike v) { o.field = to_xy(v, #field); }, doc)
#define HS_POSE(cls, field, doc)                                                                          \
  def_property(                                                                                           \
      #field, [](const cls& o) { return o.field; },                                                       \
      [](cls& o, ArrayLike v) { o.field = to_pose(v, #field); }, doc)
#define HS_RO(cls, field, doc) def_readonly(#field, &cls::field, doc)

/// Batches at least this large run with the GIL released.
constexpr Eigen::Index kReleaseGilRows = 512;

void bind_potential(py::module_& m);
void bind_geometry(py::module_& m);
void bind_adaptive(py::module_& m);  // before bind_optimizer: its settings and report types
void bind_optimizer(py::module_& m);
void bind_simulator(py::module_& m);
void bind_sensing_types(py::module_& m);  // bind_sensing.cpp, called by bind_simulator
void bind_planner(py::module_& m);
void bind_batch(py::module_& m);
void bind_scene_model(py::module_& m);  // after bind_simulator: adds methods to Scene
void bind_io(py::module_& m);
void bind_profile(py::module_& m);  // bind_profile.cpp, called by bind_io
void bind_se2(py::module_& m);
void bind_faults(py::module_& m);
void bind_movers(py::module_& m);
void bind_fields(py::module_& m);  // fields(cls), declared_classes() (bind_fields.cpp)
void bind_registry(py::module_& m);  // registered(kind) (bind_registry.cpp)

}  // namespace hyperspring::bindings

namespace pybind11::detail {
template <class Hint>
struct handle_type_name<hyperspring::bindings::Hinted<Hint>> {
  static constexpr auto name = Hint::name;
};

/// An obstacle model choice: a registered model's name from Python (a str, or an ObstacleModel
/// value for a built-in); to Python, its name.
template <>
struct type_caster<hyperspring::ModelChoice> {
  PYBIND11_TYPE_CASTER(hyperspring::ModelChoice, const_name("str"));
  bool load(handle src, bool convert) {
    if (isinstance<str>(src)) {
      value = src.cast<std::string>();
      return true;
    }
    make_caster<hyperspring::ObstacleModel> builtin;
    if (!builtin.load(src, convert)) return false;
    value = cast_op<hyperspring::ObstacleModel&>(builtin);
    return true;
  }
  static handle cast(const hyperspring::ModelChoice& m, return_value_policy, handle) { return str(m.name()).release(); }
};
}  // namespace pybind11::detail
