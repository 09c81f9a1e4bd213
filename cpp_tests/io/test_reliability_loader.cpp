// The loader's edges (docs/reliability.md): a key given twice is an error naming its key
// path and both lines in scenario, profile and map files; `method: NAME` loads; CR-only
// and CRLF line breaks load as LF; a large document without aliases is no "billion laughs";
// map images that are devices or FIFOs are named as such; a huge map resolution or origin
// is blamed on its own key; a control character in `name` names the file; path.points and
// laser beams are bounded.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "hyperspring/io/map_io.hpp"
#include "hyperspring/io/profile.hpp"
#include "hyperspring/io/scenario.hpp"
#include "io/yaml_limits.hpp"
#include "test_utils.hpp"

namespace io = hyperspring::io;
namespace fs = std::filesystem;

namespace {

std::string doorway() {
  std::ifstream in(std::string(HYPERSPRING_SCENARIO_DIR) + "/doorway.yaml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `text` with `line` inserted after the first line starting with `after`.
std::string with_line(const std::string& text, const std::string& after, const std::string& line) {
  std::istringstream in(text);
  std::string out, ln;
  bool done = false;
  while (std::getline(in, ln)) {
    out += ln + "\n";
    if (!done && ln.rfind(after, 0) == 0) {
      out += line + "\n";
      done = true;
    }
  }
  EXPECT_TRUE(done) << after;
  return out;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

// A copy of the depot map (YAML + PGM) in a fresh folder; returns the YAML's path.
std::string depot_map_copy(const std::string& folder) {
  const fs::path dir = fs::temp_directory_path() / folder;
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path src = fs::path(HYPERSPRING_SCENARIO_DIR) / "maps" / "depot";
  for (const char* f : {"map.yaml", "map.pgm"}) fs::copy_file(src / f, dir / f);
  return (dir / "map.yaml").string();
}

void rewrite_key(const std::string& path, const std::string& key, const std::string& line) {
  std::ifstream in(path);
  std::string out, ln;
  while (std::getline(in, ln)) out += (ln.rfind(key + ":", 0) == 0 ? line : ln) + "\n";
  in.close();
  std::ofstream(path) << out;
}

const std::string kScenarios = HYPERSPRING_SCENARIO_DIR;

}  // namespace

TEST(ReliabilityLoader, RepeatedKeysAreErrorsNamingTheKeyPath) {
  EXPECT_THROW_MESSAGE(io::parse_scenario(with_line(doorway(), "start:", "start: [0.0, 0.0, 0.0]"), "d.yaml", kScenarios),
                       io::ScenarioError, "d.yaml: duplicate key 'start' at line");
  EXPECT_THROW_MESSAGE(io::parse_scenario(with_line(doorway(), "seed:", "seed: 99"), "d.yaml", kScenarios),
                       io::ScenarioError, "duplicate key 'seed'");
  EXPECT_THROW_MESSAGE(io::parse_scenario(replaced(doorway(), "{length: 2.0,", "{length: 2.0, length: 9.0,"), "d.yaml",
                                          kScenarios),
                       io::ScenarioError, "duplicate key 'object.length'");
  EXPECT_THROW_MESSAGE(io::parse_profile("format: hyperspring-profile/1\nmethod: baseline\nmethod: none\n", "p.yaml"),
                       io::ScenarioError, "p.yaml: duplicate key 'method' at line 3 (first given at line 2)");
  const std::string map = depot_map_copy("hs_rel_dup_map");
  std::ifstream in(map);
  std::string first;
  for (std::string ln; std::getline(in, ln);)
    if (ln.rfind("resolution:", 0) == 0) first = ln;
  in.close();
  std::ofstream(map, std::ios::app) << first << "\n";
  EXPECT_THROW_MESSAGE(io::read_map_metadata(map), std::invalid_argument, "duplicate key 'resolution'");
}

TEST(ReliabilityLoader, SameKeyInOtherMappingsIsNoDuplicate) {
  // The same key in two mappings, and repeated list items, are ordinary YAML: the loader's own
  // check (an unknown key) speaks, not the duplicate check.
  try {
    io::parse_scenario("a: {x: 1}\nb: {x: 1}\nc: [1, 1]\n", "ok.yaml", ".");
    FAIL() << "unknown keys";
  } catch (const io::ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()).find("duplicate"), std::string::npos) << e.what();
  }
}

TEST(ReliabilityLoader, MethodAsAPlainNameLoads) {
  const std::string text = doorway();
  const std::size_t at = text.find("\nmethod:\n"), end = text.find("\nsensor:");
  ASSERT_NE(at, std::string::npos);
  ASSERT_NE(end, std::string::npos);
  for (const std::string name : {"hyperelliptic", "baseline", "none"}) {
    const std::string given = text.substr(0, at) + "\nmethod: " + name + text.substr(end);
    const io::Scenario sc = io::parse_scenario(given, "m.yaml", kScenarios);
    EXPECT_EQ(sc.method, name);
  }
  // And a file without a method section at all still loads (the default method).
  EXPECT_EQ(io::parse_scenario(text.substr(0, at) + text.substr(end), "no.yaml", kScenarios).method, "hyperelliptic");
}

TEST(ReliabilityLoader, CrOnlyAndCrlfLineBreaksLoad) {
  const io::Scenario lf = io::parse_scenario(doorway(), "lf.yaml", kScenarios);
  const io::Scenario cr = io::parse_scenario(replaced(doorway(), "\n", "\r"), "cr.yaml", kScenarios);
  const io::Scenario crlf = io::parse_scenario(replaced(doorway(), "\n", "\r\n"), "crlf.yaml", kScenarios);
  EXPECT_EQ(cr.name, lf.name);
  EXPECT_EQ(crlf.name, lf.name);
  EXPECT_EQ(cr.scene.start, lf.scene.start);
  EXPECT_EQ(cr.scene.object.length, lf.scene.object.length);
}

TEST(ReliabilityLoader, LargeDocumentWithoutAliasesIsNoBomb) {
  // 1.1 million nodes, no alias: over the limit on nodes aliases add, but none is added.
  std::string text = "start: [";
  for (int i = 0; i < 1100000; ++i) text += i ? ", 1" : "1";
  text += "]\n";
  EXPECT_NO_THROW(io::detail::check_yaml_limits(text));
  // Aliases adding more than the limit are still refused.
  std::string bomb = "a: &a [x";
  for (int i = 0; i < 999; ++i) bomb += ", x";
  bomb += "]\nb: [*a";
  for (int i = 0; i < 1100; ++i) bomb += ", *a";
  bomb += "]\n";
  EXPECT_THROW_MESSAGE(io::detail::check_yaml_limits(bomb), io::detail::YamlLimitExceeded,
                       "the document expands to more than 1000000 nodes beyond its own");
}

TEST(ReliabilityLoader, MapImagesThatAreNotRegularFilesAreNamedSo) {
  const std::string map = depot_map_copy("hs_rel_dev_map");
  rewrite_key(map, "image", "image: /dev/zero");
  EXPECT_THROW_MESSAGE(io::load_ros_map(map), std::invalid_argument, "is not a regular file (a device)");
  const fs::path fifo = fs::path(map).parent_path() / "fifo.pgm";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  rewrite_key(map, "image", "image: fifo.pgm");
  EXPECT_THROW_MESSAGE(io::load_ros_map(map), std::invalid_argument, "is not a regular file (a FIFO)");
  EXPECT_THROW_MESSAGE(io::read_pgm("/dev/zero"), std::invalid_argument, "PGM file is not a regular file (a device)");
}

TEST(ReliabilityLoader, HugeMapNumbersBlameTheirKey) {
  const std::string map = depot_map_copy("hs_rel_huge_map");
  rewrite_key(map, "resolution", "resolution: 1e300");
  EXPECT_THROW_MESSAGE(io::read_map_metadata(map), std::invalid_argument, "key 'resolution' must be <= 1000 m per cell");
  const std::string map2 = depot_map_copy("hs_rel_huge_origin");
  rewrite_key(map2, "origin", "origin: [1e300, 0.0, 0.0]");
  EXPECT_THROW_MESSAGE(io::read_map_metadata(map2), std::invalid_argument, "key 'origin' must have |x|, |y| <= 1e7 m");
}

TEST(ReliabilityLoader, ControlCharacterInNameNamesTheFile) {
  const std::string text = replaced(doorway(), "name: doorway", "name: \"door\\0way\"");
  ASSERT_NE(text, doorway());
  EXPECT_THROW_MESSAGE(io::parse_scenario(text, "nul.yaml", kScenarios), io::ScenarioError,
                       "nul.yaml: name: must not contain control characters");
}

TEST(ReliabilityLoader, PathPointsAndBeamsAreBounded) {
  EXPECT_THROW_MESSAGE(io::parse_scenario(replaced(doorway(), "{points: 30,", "{points: 100000000,"), "p.yaml",
                                          kScenarios),
                       io::ScenarioError, "p.yaml: path.points must be <= 100000 (poses of the path), got 100000000");
  EXPECT_THROW_MESSAGE(io::parse_scenario(replaced(doorway(), "{beams: 1000,", "{beams: 100000000,"), "b.yaml",
                                          kScenarios),
                       io::ScenarioError, "b.yaml: sensor.laser.beams must be <= 100000");
}
