// Bounds on what a YAML document may expand to before any loader walks it.
// yaml-cpp (like PyYAML) builds an alias as a shared node, so a 1.8 KB
// "billion laughs" file parses quickly but every walk over it (the readers,
// the value shown in an error message) visits the expanded tree: 9^9 nodes.
// check_yaml_limits() streams the parser's events once, keeps the expanded
// size of every anchored node, and refuses the document as soon as it would
// expand past kMaxExpandedNodes nodes, uses more than kMaxAliases aliases, or
// an alias refers to a node that contains it (a recursive document). Only the
// nodes aliases add count against kMaxExpandedNodes: a large document without
// aliases (a million waypoints) is bounded by its size alone. A key given twice
// in one mapping is refused too (neither value silently wins). load_bounded()
// is the one entry for every YAML the library reads (scenarios, profiles, map
// metadata): line breaks normalised (LF, CRLF or CR alone), checked, loaded.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

#include <yaml-cpp/node/node.h>

namespace hyperspring::io::detail {

inline constexpr std::size_t kMaxAliases = 10000;
inline constexpr std::size_t kMaxExpandedNodes = 1000000;

/// Thrown by check_yaml_limits; the message says which limit and where (line).
struct YamlLimitExceeded : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Throws YamlLimitExceeded for a document over the limits or with a duplicate key,
/// YAML::Exception for invalid YAML.
void check_yaml_limits(const std::string& text);

/// `text` with CRLF and lone CR line breaks turned into LF.
std::string normalise_line_breaks(const std::string& text);

/// The document of `text` after normalise_line_breaks and check_yaml_limits (same exceptions).
YAML::Node load_bounded(const std::string& text);

}  // namespace hyperspring::io::detail
