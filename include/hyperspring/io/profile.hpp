// Coefficient profiles (`format: hyperspring-profile/1`, docs/tuning.md): a method's
// coefficients as `hyperspring tune` chose them, the family and split they were tuned
// on, and the success they reached on the training and the held-out test split (with
// Wilson 95 % intervals). Scenario files name one with `method: {profile: FILE}`; the
// CLI's --profile applies one to any scenario. Every error is a ScenarioError naming
// the file, the key path and what was expected, e.g.
//   tuned.yaml: coefficients.potential.n: expected a number, got 'ten'
//   tuned.yaml: coefficients.potential.d_min must be >= d_max (1.5), got 1.2
#pragma once

#include <map>
#include <string>
#include <vector>

#include "hyperspring/io/scenario.hpp"

namespace hyperspring::io {

inline constexpr const char* kProfileFormat = "hyperspring-profile/1";

/// k successes of n scenes, the rate k/n and its Wilson 95 % interval [lo, hi].
struct SuccessRecord {
  int n = 0;
  int successes = 0;
  double rate = 0.0;
  double ci_low = 0.0, ci_high = 0.0;
};

/// Where a profile was tuned: the family, the mode, the family seed and the scene index
/// ranges of the two splits ([first, first + count)).
struct TunedOn {
  std::string family, family_file, mode, study, storage;
  long long seed = 0;
  long long train_first = 0, train_count = 0, test_first = 0, test_count = 0;
  int trial = -1;   ///< the chosen trial's number in the study (-1: not from a study)
  int trials = 0;   ///< trials finished in the study when the profile was chosen
};

struct CoefficientProfile {
  std::string source;   ///< file name used in messages
  std::string file;     ///< absolute path ("" when parsed from text)
  std::string name, description;
  std::string method = "hyperelliptic";  ///< a method_names() entry
  /// The coefficients, filled into the C++ defaults; `keys` lists those the file gives, as
  /// "potential.n", "optimizer.k", "baseline.radius", "adaptive.B_max" (only these are applied;
  /// the adaptive ones are optimizer.adaptive's fields).
  PotentialParams potential;
  OptimizerSettings optimizer;
  std::vector<std::string> keys;
  TunedOn tuned_on;
  /// Success records by name: `train` and `test` always; others as the tuner writes them
  /// (`paper_train`, `paper_test`, `<family>`, `<family>_paper`).
  std::map<std::string, SuccessRecord> success;

  /// Writes the given keys into a scene's potential and optimizer settings.
  void apply(Scene* scene) const;
  /// Writes the given optimizer, baseline and adaptive keys into one OptimizerSettings.
  void apply(OptimizerSettings* optimizer) const;
};

/// Reads and validates a profile file. Throws ScenarioError.
CoefficientProfile load_profile(const std::string& path);
/// The same from YAML text; `source` names it in messages.
CoefficientProfile parse_profile(const std::string& yaml_text, const std::string& source = "<string>");

/// A copy of the scenario with the profile's coefficients applied (scene and quick
/// optimizer; a quick key the file gives still wins for quick runs) and the profile's
/// method as the default; `method.profile` of the copy names the profile's file. The
/// scenario's own coefficients are replaced: this is the CLI's --profile.
Scenario with_profile(const Scenario& scenario, const CoefficientProfile& profile);

}  // namespace hyperspring::io
