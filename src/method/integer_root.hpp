// F^(1/k) for a whole number k ≥ 1 and a positive normal double F, without std::pow:
// the optimiser's innermost loop takes one such root per obstacle point in the
// band d_max ≤ d ≤ d_min (d = F^(1/2n) − 1), and std::pow was a quarter of its time.
//
// F = 2^e · f with f ∈ [1, 2). Then F^(1/k) = 2^(e/k) · f^(1/k), where
//  * 2^(e/k) comes from a table over the 2046 biased exponents, and
//  * f lies in one of 256 intervals of width 1/256 around f_j = 1 + (j + ½)/256:
//    f^(1/k) = f_j^(1/k) · (1 + s)^(1/k) with s = (f − f_j)/f_j, |s| ≤ 2^-9, and
//    (1 + s)^(1/k) is its binomial series up to s⁵ (the next term is below 1e-18).
// f − f_j is exact (Sterbenz); 1/f_j and f_j^(1/k) are tabulated. The result is
// within a few ulp of the correctly rounded root (the tests bound it by 4 ulp
// against a long-double reference, where std::pow is within 1).
// Tables are built once per k and shared (20 KB each).
#pragma once

#include <cstdint>
#include <cstring>
#include <memory>

namespace hyperspring::detail {

class IntegerRoot {
 public:
  /// k ≥ 1; throws std::invalid_argument otherwise.
  explicit IntegerRoot(int k);
  int k() const { return k_; }
  /// F^(1/k) for a positive normal F (the caller guarantees it; anything else is garbage).
  double operator()(double F) const {
    std::uint64_t bits;
    std::memcpy(&bits, &F, sizeof bits);
    const std::uint64_t mantissa = bits & 0x000FFFFFFFFFFFFFull;
    const int j = static_cast<int>(mantissa >> 44);  // top 8 mantissa bits
    const std::uint64_t f_bits = mantissa | 0x3FF0000000000000ull;
    double f;
    std::memcpy(&f, &f_bits, sizeof f);
    const Table& t = *table_;
    const Interval& in = t.interval[j];
    const double s = (f - in.centre) * in.inv_centre;
    const double p = s * (t.c1 + s * (t.c2 + s * (t.c3 + s * (t.c4 + s * t.c5))));
    return t.exponent_root[bits >> 52] * (in.centre_root + in.centre_root * p);
  }

 private:
  struct Interval {
    double centre, inv_centre, centre_root;  // f_j, 1/f_j, f_j^(1/k)
  };
  struct Table {
    double exponent_root[2048];  // 2^((E − 1023)/k) for biased exponent E
    Interval interval[256];
    double c1, c2, c3, c4, c5;  // binomial coefficients C(1/k, i)
  };
  static std::shared_ptr<const Table> table_for(int k);
  int k_ = 1;
  std::shared_ptr<const Table> table_;
};

}  // namespace hyperspring::detail
