// Private helpers of the scenario and map readers: YAML scalars classified as
// PyYAML does for the shipped files (null, bool, int, float, string; quoted
// scalars are strings), values shown as Python's repr shows them (so messages
// match the Python package's), and a Reader that knows the file name for the
// messages "<file>: <key path>: expected <what>, got <value>".
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "hyperspring/io/scenario.hpp"
#include "hyperspring/types.hpp"

namespace hyperspring::io::detail {

enum class ScalarKind { null, boolean, integer, real, string };

/// Kind of a node: scalars resolved from their text; sequences and maps are `string` here
/// (callers test IsSequence/IsMap first). An absent (undefined) node is null.
ScalarKind kind_of(const YAML::Node& node);
bool is_number(const YAML::Node& node);
double as_double(const YAML::Node& node);      ///< is_number() must hold
bool as_bool(const YAML::Node& node);          ///< kind_of() == boolean must hold
/// Python's repr of the value, ≤ 80 characters ("[1, -2]", "'ten'", "a mapping").
std::string show(const YAML::Node& node);
/// Python's repr of a float ("2.0", "0.36", "1e-05").
std::string py_float(double x);
/// "%g" of a number, as Python's f"{x:g}".
std::string fmt_g(double x);
std::string join(const std::string& path, const std::string& key);
std::string join(const std::string& path, std::size_t index);
/// The closest of `choices` to `word` by difflib's ratio ≥ 0.6, or "".
std::string closest(const std::string& word, const std::vector<std::string>& choices);

/// Range of a number for messages and checks.
struct Range {
  std::optional<double> lo, hi;
  bool lo_open = false, hi_open = false;
  std::string desc = "a number";
  static Range positive() { return Range{0.0, std::nullopt, true, false, "a number"}; }
  static Range non_negative() { return Range{0.0, std::nullopt, false, false, "a number"}; }
  static Range any() { return Range{}; }
  std::string text() const;
};

class Reader {
 public:
  Reader(std::string source, std::string base_dir) : source_(std::move(source)), base_dir_(std::move(base_dir)) {}
  const std::string& source() const { return source_; }
  const std::string& base_dir() const { return base_dir_; }

  [[noreturn]] void fail(const std::string& path, const std::string& expected, const YAML::Node& got) const;
  [[noreturn]] void fail_expected(const std::string& path, const std::string& expected) const;
  [[noreturn]] void fail_message(const std::string& path, const std::string& message) const;

  /// Checks a mapping (null counts as empty): unknown keys (with a did-you-mean) and missing
  /// required keys are errors. Returns the node (an empty map for null).
  YAML::Node mapping(const YAML::Node& v, const std::string& path, const std::vector<std::string>& allowed,
                     const std::vector<std::string>& required = {}) const;
  double number(const YAML::Node& v, const std::string& path, const Range& range = Range::any()) const;
  int integer(const YAML::Node& v, const std::string& path, std::optional<long long> lo = std::nullopt) const;
  bool boolean(const YAML::Node& v, const std::string& path) const;
  std::string choice(const YAML::Node& v, const std::string& path, const std::vector<std::string>& choices) const;
  std::string string(const YAML::Node& v, const std::string& path, const std::string& expected) const;
  double angle(const YAML::Node& v, const std::string& path) const;
  Vector2d vec2(const YAML::Node& v, const std::string& path, bool positive = false) const;
  Pose2 pose(const YAML::Node& v, const std::string& path) const;
  RowMatrixX2d points(const YAML::Node& v, const std::string& path, std::size_t min_rows) const;
  /// A sequence (null counts as empty) or an error "expected <what>".
  YAML::Node list(const YAML::Node& v, const std::string& path, const std::string& what) const;

 private:
  std::string source_;
  std::string base_dir_;
};

}  // namespace hyperspring::io::detail
