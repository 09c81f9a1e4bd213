// Range checks from field declarations (common/fields.hpp): every declared double and int
// of a struct against its declared Bounds, with the messages of common/validation.hpp
// ("<prefix><name> must be finite and > 0, got ...", "... must be >= 3, got 2",
// "... must be in [1, 1000], got 0"). Rules that involve other fields stay in the
// validate functions, which call this first.
#pragma once

#include <string>
#include <type_traits>

#include "common/fields.hpp"
#include "common/validation.hpp"

namespace hyperspring::fields {

inline void check_number(const std::string& name, double v, const Bounds& b) {
  const bool lo = b.lo > -kInf, hi = b.hi < kInf;
  if (!lo && !hi) return;
  if (!hi && b.lo == 0.0) return b.lo_open ? require_positive(name.c_str(), v) : require_non_negative(name.c_str(), v);
  require_finite(name.c_str(), v);
  if ((lo && (v < b.lo || (b.lo_open && v == b.lo))) || (hi && (v > b.hi || (b.hi_open && v == b.hi))))
    throw_invalid(name + " must be " + bounds_text(b) + ", got " + format_value(v));
}

inline void check_integer(const std::string& name, long long v, const Bounds& b) {
  const bool lo = b.lo > -kInf, hi = b.hi < kInf;
  if ((lo && (v < b.lo || (b.lo_open && v == b.lo))) || (hi && (v > b.hi || (b.hi_open && v == b.hi))))
    throw_invalid(name + " must be " + bounds_text(b) + ", got " + std::to_string(v));
}

/// Checks every declared number of `value` against its Bounds; `prefix` is the key path ("controller.").
template <class T>
void check_bounds(const T& value, const std::string& prefix) {
  for_each_field<T>([&](const auto& f) {
    using M = typename std::decay_t<decltype(f)>::Type;
    if constexpr (std::is_same_v<M, double>)
      check_number(prefix + f.name, value.*f.member, f.bounds);
    else if constexpr (std::is_integral_v<M> && !std::is_same_v<M, bool>)
      check_integer(prefix + f.name, value.*f.member, f.bounds);
  });
}

}  // namespace hyperspring::fields
