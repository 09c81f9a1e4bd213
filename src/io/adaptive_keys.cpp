// The `adaptive:` section of a scenario file's `method:` and of a profile's `coefficients:`:
// the keys are AdaptiveSettings' declared fields (method/method_fields.hpp), which give the
// type check and the copy a profile applies; every value rule is AdaptiveModel::validate's,
// run with the file's key paths.
#include <filesystem>

#include "hyperspring/io/profile.hpp"
#include "io/field_reader.hpp"
#include "io/scenario_parts.hpp"
#include "method/method_fields.hpp"

namespace hyperspring::io::detail {

namespace {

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
    if (prof.method != "hyperelliptic")
      r.fail_message(p, given + " is a " + prof.method +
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

void read_adaptive(const Reader& r, const YAML::Node& v, const std::string& path, AdaptiveSettings* out,
                   std::vector<std::string>* given, bool allow_profiles) {
  if (!allow_profiles) return read_section(r, v, path, out, given);
  // Scenario files also take `profiles:`, read into candidates.
  const YAML::Node d = r.mapping(v, path, [] {
    std::vector<std::string> keys;
    fields::for_each_field<AdaptiveSettings>([&](const auto& f) {
      if (f.in_section()) keys.emplace_back(f.name);
    });
    keys.emplace_back("profiles");
    return keys;
  }());
  YAML::Node rest = YAML::Clone(d);
  if (rest["profiles"]) {
    read_profiles(r, rest["profiles"], join(path, "profiles"), out);
    rest.remove("profiles");
  }
  read_section(r, rest, path, out, given);
}

bool copy_adaptive_key(const AdaptiveSettings& from, const std::string& key, AdaptiveSettings* to) {
  bool found = false;
  fields::for_each_field<AdaptiveSettings>([&](const auto& f) {
    if (!f.in_section() || key != f.name) return;
    to->*f.member = from.*f.member;
    found = true;
  });
  return found;
}

}  // namespace hyperspring::io::detail
