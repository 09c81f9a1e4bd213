// A toy localiser as a plug-in writes one: one file and one registration line.
// "toy_oracle" believes the true pose (a perfect localiser).
#include "sim/localizer.hpp"
#include "sim/localizer_registry.hpp"
#include "toys.hpp"

namespace toy {

using namespace hyperspring;
using namespace hyperspring::detail;

class ToyOracle final : public Localizer {
 public:
  ToyOracle() { ++localizer_builds; }
  const char* name() const override { return "toy_oracle"; }
  Pose2 believed(int, const Pose2& true_pose) const override { return true_pose; }
  void advance(const std::array<double, 2>&) override {}
  bool correct(long, const Box2dWorld&, const std::array<Pose2, 2>&, int* rejected) override {
    *rejected = 0;
    return false;
  }
  const LocalizationStats& stats() const override { return stats_; }
  double variance(int) const override { return 0.0; }

 private:
  LocalizationStats stats_;
};

std::unique_ptr<Localizer> make_toy_oracle(const Scene&) { return std::make_unique<ToyOracle>(); }

// The registration line.
const bool kRegistered =
    (register_localizer({"toy_oracle", std::nullopt, {}, "the true pose (a test plug-in)", &make_toy_oracle}), true);

}  // namespace toy
