// The declared names of the path helpers' enumeration (common/fields.hpp): HeadingRule.
#pragma once

#include "common/fields.hpp"
#include "hyperspring/geometry/path_utils.hpp"

namespace hyperspring::fields {

template <>
struct EnumNames<HeadingRule> {
  static constexpr const char* name = "HeadingRule";
  static constexpr const char* doc = "How path_headings derives headings.";
  static constexpr std::array<EnumEntry<HeadingRule>, 2> entries{{
      {HeadingRule::tangent, "tangent", "direction of the path (central differences): the object travels lengthwise"},
      {HeadingRule::interpolate, "interpolate", "start heading to goal heading, linear in arc length"},
  }};
};

}  // namespace hyperspring::fields
