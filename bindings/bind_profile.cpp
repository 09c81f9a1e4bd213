// Bindings for coefficient profiles (hyperspring::io::CoefficientProfile, docs/tuning.md):
// load_profile_file / parse_profile_text (ScenarioError on a bad file, a ValueError) and
// with_profile, the CLI's --profile. hyperspring.profile wraps these.
#include "common.hpp"
#include "hyperspring/io/profile.hpp"

namespace hyperspring::bindings {

namespace {

py::dict record_dict(const io::SuccessRecord& s) {
  py::dict d;
  d["n"] = s.n;
  d["successes"] = s.successes;
  d["rate"] = s.rate;
  d["ci95"] = py::make_tuple(s.ci_low, s.ci_high);
  return d;
}

py::dict tuned_dict(const io::TunedOn& t) {
  py::dict d;
  d["family"] = t.family;
  d["family_file"] = t.family_file;
  d["mode"] = t.mode;
  d["seed"] = t.seed;
  d["train"] = py::make_tuple(t.train_first, t.train_count);
  d["test"] = py::make_tuple(t.test_first, t.test_count);
  d["study"] = t.study;
  d["storage"] = t.storage;
  d["trial"] = t.trial;
  d["trials"] = t.trials;
  return d;
}

// {section: {key: value}} of the coefficients the file gives, values read from the structs.
py::dict coefficients_dict(const io::CoefficientProfile& p) {
  py::dict out;
  const py::object potential = py::cast(p.potential), optimizer = py::cast(p.optimizer);
  for (const std::string& key : p.keys) {
    const std::string sec = key.substr(0, key.find('.')), field = key.substr(key.find('.') + 1);
    py::object value = sec == "potential"  ? potential.attr(field.c_str())
                       : sec == "baseline" ? optimizer.attr(("baseline_" + field).c_str())
                       : sec == "adaptive" ? optimizer.attr("adaptive").attr(field.c_str())
                                           : optimizer.attr(field.c_str());
    if (py::hasattr(value, "name") && !py::isinstance<py::float_>(value) && !py::isinstance<py::int_>(value))
      value = value.attr("name");  // enums as the file writes them
    if (!out.contains(sec.c_str())) out[py::str(sec)] = py::dict();
    out[py::str(sec)].cast<py::dict>()[py::str(field)] = value;
  }
  return out;
}

}  // namespace

void bind_profile(py::module_& m) {
  py::class_<io::CoefficientProfile>(m, "ProfileFile", R"doc(A coefficient profile as the C++ loader reads it (docs/tuning.md).

`coefficients` holds the keys the file gives ({section: {key: value}}); `success` the
records by name ({"train": {"n", "successes", "rate", "ci95"}, "test": ..., ...}).)doc")
      .def_readonly("source", &io::CoefficientProfile::source, "file name used in messages")
      .def_readonly("file", &io::CoefficientProfile::file, "absolute path ('' when parsed from text)")
      .def_readonly("name", &io::CoefficientProfile::name)
      .def_readonly("description", &io::CoefficientProfile::description)
      .def_readonly("method", &io::CoefficientProfile::method)
      .def_readonly("keys", &io::CoefficientProfile::keys, "the coefficients given, as 'potential.n', ...")
      .def_property_readonly("coefficients", &coefficients_dict)
      .def_property_readonly("tuned_on", [](const io::CoefficientProfile& p) { return tuned_dict(p.tuned_on); })
      .def_property_readonly("success", [](const io::CoefficientProfile& p) {
        py::dict d;
        for (const auto& [k, s] : p.success) d[py::str(k)] = record_dict(s);
        return d;
      });
  m.def("load_profile_file", &io::load_profile, py::arg("path"), "Reads and validates a coefficient profile file.");
  m.def("parse_profile_text", &io::parse_profile, py::arg("text"), py::arg("source") = "<string>",
        "parse_profile: the same from YAML text.");
  m.def("scenario_with_profile", &io::with_profile, py::arg("scenario"), py::arg("profile"),
        "A copy of a ScenarioFile with the profile's coefficients and method (the CLI's --profile).");
}

}  // namespace hyperspring::bindings
