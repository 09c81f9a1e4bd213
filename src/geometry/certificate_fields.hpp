// The declared fields of the collision certificate's settings (common/fields.hpp).
#pragma once

#include "common/fields.hpp"
#include "hyperspring/geometry/collision_certificate.hpp"

namespace hyperspring::fields {

template <>
struct Declared<CertificateSettings> {
  static constexpr const char* name = "CertificateSettings";
  static auto fields() {
    using C = CertificateSettings;
    return std::make_tuple(
        field("corner_tolerance", &C::corner_tolerance, "m", positive,
              "largest motion of any point of the rectangle between two checked poses"),
        field("max_checks", &C::max_checks, "", at_least(1), "upper bound on the poses to check"));
  }
};

}  // namespace hyperspring::fields
