// The `adaptive:` section of a scenario file's `method:` and of a profile's `coefficients:`
// (AdaptiveSettings): one table row per key, the key being the C++ field's name.
// The table gives the type check (number, integer, boolean) and the copy a profile applies;
// every value rule is AdaptiveModel::validate's, run with the file's key paths.
#include <filesystem>

#include "hyperspring/io/profile.hpp"
#include "io/scenario_parts.hpp"

namespace hyperspring::io::detail {

namespace {

using A = AdaptiveSettings;
namespace fs = std::filesystem;

// `profiles:` (scenario files only): hyperelliptic profiles whose potential and spring
// coefficients the escalation tries after the lattice attempts (AdaptiveSettings::candidates).
void read_profiles(const Reader& r, const YAML::Node& v, const std::string& path, AdaptiveSettings* out) {
  if (!v.IsSequence()) r.fail_expected(path, "a list of profile files");
  out->candidates.clear();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string p = path + "[" + std::to_string(i) + "]";
    const std::string given = r.string(v[i], p, "a profile file name");
    const fs::path file = fs::path(given).is_absolute() ? fs::path(given) : fs::path(r.base_dir()) / given;
    CoefficientProfile prof;
    try {
      prof = load_profile(file.string());
    } catch (const ScenarioError& e) {
      r.fail_message(p, e.what());
    }
    if (prof.method != Method::hyperelliptic)
      r.fail_message(p, given + " is a " + method_name(prof.method) +
                            " profile; adaptive.profiles takes hyperelliptic profiles (potential and spring coefficients)");
    AdaptiveCandidate c;
    c.name = prof.name.empty() ? given : prof.name;
    c.n = prof.potential.n;
    c.B = prof.potential.B;
    c.d_max = prof.potential.d_max;
    c.d_min = prof.potential.d_min;
    c.k = prof.optimizer.k;
    c.iterations = prof.optimizer.iterations;
    out->candidates.push_back(c);
  }
}

}  // namespace

const std::vector<AdaptiveKey>& adaptive_keys() {
  // Every field except robot_radius (the loader fills it from robots.radius). A new
  // AdaptiveSettings field a file may set is one row here (and one line in docs/scenarios.md).
  static const std::vector<AdaptiveKey> keys = {
      {"clearance_margin", &A::clearance_margin},
      {"check_tolerance", &A::check_tolerance},
      {"time_budget", &A::time_budget},
      {"max_attempts", &A::max_attempts},
      {"check_every", &A::check_every},
      {"adapt_coefficients", &A::adapt_coefficients},
      {"B_min", &A::B_min},
      {"B_max", &A::B_max},
      {"intrusion_scale", &A::intrusion_scale},
      {"clutter_d_min", &A::clutter_d_min},
      {"iterations_max", &A::iterations_max},
      {"proximity_weighting", &A::proximity_weighting},
      {"proximity_power", &A::proximity_power},
      {"lateral_push", &A::lateral_push},
      {"bending", &A::bending},
      {"bending_k", &A::bending_k},
      {"heading_exploration", &A::heading_exploration},
      {"shift_step", &A::shift_step},
      {"rotate_step", &A::rotate_step, true},
      {"lattice", &A::lattice},
      {"lattice_offset", &A::lattice_offset},
      {"lattice_step", &A::lattice_step},
      {"lattice_turn", &A::lattice_turn, true},
      {"lattice_turn_step", &A::lattice_turn_step, true},
      {"uncertified_speed_fraction", &A::uncertified_speed_fraction},
      {"uncertified_stop_distance", &A::uncertified_stop_distance},
  };
  return keys;
}

void read_adaptive(const Reader& r, const YAML::Node& v, const std::string& path, AdaptiveSettings* out,
                   std::vector<std::string>* given, bool allow_profiles) {
  std::vector<std::string> names;
  for (const AdaptiveKey& k : adaptive_keys()) names.emplace_back(k.name);
  if (allow_profiles) names.emplace_back("profiles");
  const YAML::Node d = r.mapping(v, path, names);
  const YAML::Node& cd = d;
  if (allow_profiles && cd["profiles"]) read_profiles(r, cd["profiles"], join(path, "profiles"), out);
  for (const AdaptiveKey& k : adaptive_keys()) {
    if (!cd[k.name]) continue;
    const std::string p = join(path, k.name);
    const YAML::Node& value = cd[k.name];
    if (auto m = std::get_if<double A::*>(&k.member)) out->**m = k.angle ? r.angle(value, p) : r.number(value, p);
    else if (auto mi = std::get_if<int A::*>(&k.member)) out->**mi = r.integer(value, p);
    else out->*std::get<bool A::*>(k.member) = r.boolean(value, p);
    if (given) given->emplace_back(k.name);
  }
}

bool copy_adaptive_key(const AdaptiveSettings& from, const std::string& key, AdaptiveSettings* to) {
  for (const AdaptiveKey& k : adaptive_keys()) {
    if (key != k.name) continue;
    std::visit([&](auto member) { to->*member = from.*member; }, k.member);
    return true;
  }
  return false;
}

}  // namespace hyperspring::io::detail
