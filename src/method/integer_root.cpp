// Tables of detail::IntegerRoot, built once per k (see the header).
#include "method/integer_root.hpp"

#include <cmath>
#include <map>
#include <mutex>
#include <string>

#include "common/validation.hpp"

namespace hyperspring::detail {

IntegerRoot::IntegerRoot(int k) : k_(k) {
  if (k < 1) throw_invalid("IntegerRoot: k must be >= 1, got " + std::to_string(k));
  table_ = table_for(k);
}

std::shared_ptr<const IntegerRoot::Table> IntegerRoot::table_for(int k) {
  static std::mutex mutex;
  static std::map<int, std::shared_ptr<const Table>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(k);
  if (it != cache.end()) return it->second;
  auto t = std::make_shared<Table>();
  // 2^((E − 1023)/k) = 2^q · 2^(r/k) with E − 1023 = qk + r, 0 ≤ r < k.
  for (int E = 0; E < 2048; ++E) {
    const int e = E - 1023;
    int q = e / k, r = e % k;
    if (r < 0) {
      r += k;
      --q;
    }
    t->exponent_root[E] = std::ldexp(std::pow(2.0, double(r) / k), q);
  }
  for (int j = 0; j < 256; ++j) {
    Interval& in = t->interval[j];
    in.centre = 1.0 + (j + 0.5) / 256.0;  // exact
    in.inv_centre = 1.0 / in.centre;
    in.centre_root = std::pow(in.centre, 1.0 / k);
  }
  const double a = 1.0 / k;
  double c = 1.0;
  double* coef[5] = {&t->c1, &t->c2, &t->c3, &t->c4, &t->c5};
  for (int i = 1; i <= 5; ++i) {
    c *= (a - (i - 1)) / i;  // C(a, i) = C(a, i − 1)·(a − i + 1)/i
    *coef[i - 1] = c;
  }
  cache.emplace(k, t);
  return t;
}

}  // namespace hyperspring::detail
