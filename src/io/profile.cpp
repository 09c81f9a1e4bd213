// Coefficient profiles (`format: hyperspring-profile/1`): structure and types read
// with the scenario reader's helpers and its own section readers (so a coefficient is
// checked exactly as in a scenario file's `method:` section), then the C++ validation
// of the values (the potential's constructor, the optimiser's settings rules) with the
// profile's key paths. See include/hyperspring/io/profile.hpp and docs/tuning.md.
#include "hyperspring/io/profile.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/scenario_parts.hpp"
#include "io/yaml_limits.hpp"
#include "method/settings_validation.hpp"

namespace hyperspring::io {

namespace fs = std::filesystem;
using namespace detail;  // NOLINT: the reader's own helpers

namespace {

const std::vector<std::string> kTopKeys = {"format", "name", "description", "method", "coefficients", "tuned_on",
                                           "success"};
const std::vector<std::string> kTunedKeys = {"family", "family_file", "mode", "seed", "train", "test",
                                             "study", "storage", "trial", "trials"};

// Every coefficient section some method's profile may give (method_table()'s, in its order).
std::vector<std::string> all_sections() {
  std::vector<std::string> out;
  for (const MethodInfo& m : method_table())
    for (const std::string& sec : m.sections)
      if (std::find(out.begin(), out.end(), sec) == out.end()) out.push_back(sec);
  return out;
}

void read_coefficients(const Reader& r, const YAML::Node& v, CoefficientProfile* p) {
  const YAML::Node d = r.mapping(v, "coefficients", all_sections());
  const std::vector<std::string> allowed = method_info(p->method).sections;
  for (const auto& kv : d) {
    const std::string sec = kv.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), sec) == allowed.end())
      r.fail_message("coefficients." + sec, "is not a coefficient of method " + p->method);
    if (sec == "potential") read_potential(r, kv.second, "coefficients.potential", &p->potential);
    if (sec == "optimizer") read_optimizer(r, kv.second, "coefficients.optimizer", &p->optimizer);
    if (sec == "baseline") read_baseline(r, kv.second, "coefficients.baseline", &p->optimizer);
    if (sec == "adaptive") read_adaptive(r, kv.second, "coefficients.adaptive", &p->optimizer.adaptive);
    if (kind_of(kv.second) == ScalarKind::null) continue;
    for (const auto& key : kv.second) p->keys.push_back(sec + "." + key.first.Scalar());
  }
  if (p->keys.empty()) r.fail_expected("coefficients", "at least one coefficient");
}

// The values' rules, written once in C++: the potential's constructor and the optimiser's.
void validate_coefficients(const Reader& r, const CoefficientProfile& p) {
  PotentialParams check = p.potential;
  check.length = 2.0;  // a nominal object: the coefficients' own rules do not depend on it
  check.width = 0.5;
  try {
    HyperellipticPotential potential(check);
    (void)potential;
  } catch (const std::invalid_argument& e) {  // its messages start with the field's name
    throw ScenarioError(r.source() + ": coefficients.potential." + e.what());
  }
  const KeyPaths keys{"coefficients.optimizer.",
                      {{"baseline_radius", "coefficients.baseline.radius"}, {"baseline_k", "coefficients.baseline.k"}},
                      {{"adaptive.", "coefficients.adaptive."}}};
  try {
    hyperspring::detail::validate_optimizer(p.optimizer, keys);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(r.source() + ": " + e.what());
  }
}

long long count_of(const Reader& r, const YAML::Node& v, const std::string& path) {
  return r.integer(v, path, 0);
}

void read_split(const Reader& r, const YAML::Node& v, const std::string& path, long long* first, long long* count) {
  const YAML::Node d = r.mapping(v, path, {"first", "count"}, {"first", "count"});
  const YAML::Node& cd = d;
  *first = count_of(r, cd["first"], join(path, "first"));
  *count = r.integer(cd["count"], join(path, "count"), 1);
}

void read_tuned_on(const Reader& r, const YAML::Node& v, TunedOn* t) {
  const YAML::Node d = r.mapping(v, "tuned_on", kTunedKeys, {"family", "mode", "seed", "train", "test"});
  const YAML::Node& cd = d;
  t->family = r.string(cd["family"], "tuned_on.family", "a family name");
  if (cd["family_file"]) t->family_file = r.string(cd["family_file"], "tuned_on.family_file", "a file name");
  t->mode = r.choice(cd["mode"], "tuned_on.mode", {"optimize", "closed_loop"});
  t->seed = r.integer(cd["seed"], "tuned_on.seed", 0);
  read_split(r, cd["train"], "tuned_on.train", &t->train_first, &t->train_count);
  read_split(r, cd["test"], "tuned_on.test", &t->test_first, &t->test_count);
  const bool disjoint = t->train_first + t->train_count <= t->test_first || t->test_first + t->test_count <= t->train_first;
  if (!disjoint) r.fail_message("tuned_on.test", "the test scenes overlap the training scenes");
  if (cd["study"]) t->study = r.string(cd["study"], "tuned_on.study", "a study name");
  if (cd["storage"]) t->storage = r.string(cd["storage"], "tuned_on.storage", "a storage URL");
  if (cd["trial"]) t->trial = r.integer(cd["trial"], "tuned_on.trial", 0);
  if (cd["trials"]) t->trials = r.integer(cd["trials"], "tuned_on.trials", 0);
}

SuccessRecord read_record(const Reader& r, const YAML::Node& v, const std::string& path) {
  const YAML::Node d = r.mapping(v, path, {"n", "successes", "rate", "ci95"}, {"n", "successes", "rate", "ci95"});
  const YAML::Node& cd = d;
  SuccessRecord s;
  s.n = r.integer(cd["n"], join(path, "n"), 1);
  s.successes = r.integer(cd["successes"], join(path, "successes"), 0);
  if (s.successes > s.n) r.fail(join(path, "successes"), "an integer <= n (" + std::to_string(s.n) + ")", cd["successes"]);
  s.rate = r.number(cd["rate"], join(path, "rate"), Range{0.0, 1.0});
  if (std::abs(s.rate - static_cast<double>(s.successes) / s.n) > 1e-6)
    r.fail(join(path, "rate"), "successes / n (" + py_float(static_cast<double>(s.successes) / s.n) + ")", cd["rate"]);
  const Vector2d ci = r.vec2(cd["ci95"], join(path, "ci95"));
  if (!(0.0 <= ci.x() && ci.x() <= s.rate + 1e-9 && s.rate - 1e-9 <= ci.y() && ci.y() <= 1.0))
    r.fail(join(path, "ci95"), "an interval [lo, hi] with 0 <= lo <= rate <= hi <= 1", cd["ci95"]);
  s.ci_low = ci.x();
  s.ci_high = ci.y();
  return s;
}

// `success`: records by name (train and test required; the tuner adds paper_* and other families).
void read_success(const Reader& r, const YAML::Node& v, std::map<std::string, SuccessRecord>* out) {
  if (!v.IsDefined() || !v.IsMap()) r.fail("success", "a mapping of success records (train, test, ...)", v);
  for (const auto& kv : v) {
    const std::string name = kv.first.IsScalar() ? kv.first.Scalar() : show(kv.first);
    (*out)[name] = read_record(r, kv.second, join("success", name));
  }
  for (const char* need : {"train", "test"})
    if (!out->count(need)) r.fail_message(std::string("success.") + need, "missing required key");
}

CoefficientProfile parse_document(const Reader& r, const YAML::Node& raw) {
  const YAML::Node d = r.mapping(raw, "", kTopKeys, {"format", "method", "coefficients", "tuned_on", "success"});
  const YAML::Node& cd = d;
  if (!(kind_of(cd["format"]) == ScalarKind::string && cd["format"].IsScalar() && cd["format"].Scalar() == kProfileFormat))
    r.fail("format", std::string("'") + kProfileFormat + "'", cd["format"]);
  CoefficientProfile p;
  p.source = r.source();
  if (cd["name"]) p.name = r.string(cd["name"], "name", "a string");
  if (cd["description"] && kind_of(cd["description"]) != ScalarKind::null)
    p.description = r.string(cd["description"], "description", "a string");
  p.method = r.choice(cd["method"], "method", method_names());
  read_coefficients(r, cd["coefficients"], &p);
  validate_coefficients(r, p);
  read_tuned_on(r, cd["tuned_on"], &p.tuned_on);
  read_success(r, cd["success"], &p.success);
  return p;
}

}  // namespace

void CoefficientProfile::apply(OptimizerSettings* o) const {
  for (const std::string& k : keys) {
    if (k == "optimizer.k") o->k = optimizer.k;
    else if (k == "optimizer.iterations") o->iterations = optimizer.iterations;
    else if (k == "optimizer.order") o->order = optimizer.order;
    else if (k == "optimizer.levenberg") o->levenberg = optimizer.levenberg;
    else if (k == "optimizer.max_step") o->max_step = optimizer.max_step;
    else if (k == "optimizer.max_dtheta") o->max_dtheta = optimizer.max_dtheta;
    else if (k == "optimizer.tolerance") o->tolerance = optimizer.tolerance;
    else if (k == "baseline.radius") o->baseline_radius = optimizer.baseline_radius;
    else if (k == "baseline.k") o->baseline_k = optimizer.baseline_k;
    else if (k.compare(0, 9, "adaptive.") == 0) copy_adaptive_key(optimizer.adaptive, k.substr(9), &o->adaptive);
  }
}

void CoefficientProfile::apply(Scene* scene) const {
  PotentialParams& q = scene->potential;
  for (const std::string& k : keys) {
    if (k == "potential.n") q.n = potential.n;
    else if (k == "potential.B") q.B = potential.B;
    else if (k == "potential.d_max") q.d_max = potential.d_max;
    else if (k == "potential.d_min") q.d_min = potential.d_min;
    else if (k == "potential.normalization") q.normalization = potential.normalization;
  }
  apply(&scene->optimizer);
}

CoefficientProfile parse_profile(const std::string& yaml_text, const std::string& source) {
  YAML::Node raw;
  try {
    raw = detail::load_bounded(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source + ": not valid YAML: " + e.what());
  } catch (const detail::YamlLimitExceeded& e) {
    throw ScenarioError(source + ": " + e.what());
  }
  return parse_document(Reader(source, "."), raw);
}

CoefficientProfile load_profile(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) throw ScenarioError(path + ": profile file does not exist");
  if (!fs::is_regular_file(st)) throw ScenarioError(path + ": profile file is not a regular file (a FIFO, a device or a folder)");
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw ScenarioError(path + ": cannot read the profile file");
  CoefficientProfile p = parse_profile(text.str(), fs::path(path).filename().string());
  p.file = fs::weakly_canonical(fs::absolute(path)).string();
  return p;
}

Scenario with_profile(const Scenario& scenario, const CoefficientProfile& profile) {
  Scenario out = scenario;
  profile.apply(&out.scene);
  const OptimizerSettings file_quick = out.quick.optimizer;
  profile.apply(&out.quick.optimizer);
  const auto given = out.quick.keys.find("optimizer");  // the file's quick keys still win for quick runs
  if (given != out.quick.keys.end()) {
    CoefficientProfile restore;
    restore.optimizer = file_quick;
    for (const std::string& k : given->second) restore.keys.push_back("optimizer." + k);
    restore.apply(&out.quick.optimizer);
  }
  out.method = profile.method;
  out.scene.optimizer.model = method_info(profile.method).model;
  out.profile_file = profile.file.empty() ? profile.source : profile.file;
  return out;
}

}  // namespace hyperspring::io
