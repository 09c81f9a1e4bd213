// Field declarations (common/fields.hpp): a struct declared in the test tree is read from a
// scenario string by its field names with no reader code of its own (one line per key), with
// the loader's key-path messages; the scene sections read through the same mechanism; enum
// names come from one table.
#include <gtest/gtest.h>

#include <string>

#include "common/fields.hpp"
#include "hyperspring/io/scenario.hpp"
#include "io/field_reader.hpp"
#include "sim/scene_fields.hpp"
#include "test_utils.hpp"

namespace hs = hyperspring;
namespace io = hyperspring::io;

namespace {

enum class ToyMode { calm, brisk };

struct ToySettings {
  double gain = 1.0;
  int count = 3;
  bool enabled = false;
  ToyMode mode = ToyMode::calm;
  double heading = 0.0;
};

}  // namespace

namespace hyperspring::fields {
template <>
struct EnumNames<ToyMode> {
  static constexpr const char* name = "ToyMode";
  static constexpr std::array<EnumEntry<ToyMode>, 2> entries{{{ToyMode::calm, "calm", ""}, {ToyMode::brisk, "brisk", ""}}};
};
template <>
struct Declared<ToySettings> {
  static constexpr const char* name = "ToySettings";
  static auto fields() {
    return std::make_tuple(field("gain", &ToySettings::gain, "1/s", positive, "a toy gain"),  // one line per key
                           field("count", &ToySettings::count, "", at_least(1), "a toy count"),
                           field("enabled", &ToySettings::enabled, "", any, "a toy switch"),
                           field("mode", &ToySettings::mode, "", any, "a toy choice"),
                           field("heading", &ToySettings::heading, "rad", any, "a toy angle").as_angle());
  }
};
}  // namespace hyperspring::fields

namespace {

ToySettings read_toy(const std::string& text, std::vector<std::string>* given = nullptr) {
  const YAML::Node doc = YAML::Load(text);
  const YAML::Node& cdoc = doc;
  ToySettings out;
  io::detail::read_section(io::detail::Reader("toy.yaml", "."), cdoc["toy"], "toy", &out, given);
  return out;
}

}  // namespace

TEST(FieldDeclarations, ToyStructIsReadByItsFieldNames) {
  std::vector<std::string> given;
  const ToySettings t = read_toy("toy: {gain: 2.5, mode: brisk, heading: 90deg, enabled: true}\n", &given);
  EXPECT_EQ(t.gain, 2.5);
  EXPECT_EQ(t.mode, ToyMode::brisk);
  EXPECT_NEAR(t.heading, hs::kPi / 2.0, 1e-12);
  EXPECT_TRUE(t.enabled);
  EXPECT_EQ(t.count, 3) << "a key not given keeps the struct's default";
  EXPECT_EQ(given, (std::vector<std::string>{"gain", "enabled", "mode", "heading"}));
}

TEST(FieldDeclarations, ToyStructErrorsNameTheKeyPath) {
  EXPECT_THROW_MESSAGE(read_toy("toy: {gian: 2.5}\n"), io::ScenarioError,
                       "toy.yaml: toy.gian: unknown key (did you mean 'gain'?); allowed keys: gain, count, enabled, mode, heading");
  EXPECT_THROW_MESSAGE(read_toy("toy: {count: 2.5}\n"), io::ScenarioError, "toy.yaml: toy.count: expected an integer, got 2.5");
  EXPECT_THROW_MESSAGE(read_toy("toy: {mode: wild}\n"), io::ScenarioError,
                       "toy.yaml: toy.mode: expected one of calm, brisk, got 'wild'");
}

TEST(FieldDeclarations, EnumTablesNameEveryValue) {
  EXPECT_STREQ(hs::fields::enum_name(hs::FormationControl::relative), "relative");
  hs::FormationControl f = hs::FormationControl::automatic;
  EXPECT_TRUE(hs::fields::enum_from_name("relative", &f));
  EXPECT_EQ(f, hs::FormationControl::relative);
  EXPECT_FALSE(hs::fields::enum_from_name("sideways", &f));
  EXPECT_EQ(hs::fields::bounds_text(hs::fields::half_open(0.0, 1.0)), "in [0, 1)");
  EXPECT_EQ(hs::fields::bounds_text(hs::fields::positive), "> 0");
}

TEST(FieldDeclarations, SceneSectionsReadEveryDeclaredKey) {
  // Every declared ControllerSettings key is accepted by the scenario loader (a typo is not).
  std::string keys;
  hs::fields::for_each_field<hs::ControllerSettings>([&](const auto& f) {
    if (std::string(f.name) == "formation") keys += "formation: relative, ";
    else if (std::string(f.name) == "warm_start") keys += "warm_start: false, ";
    else keys += std::string(f.name) + ": 2.0, ";
  });
  const std::string base = "format: hyperspring-scenario/1\nname: s\nobstacles: {}\nstart: [0, 0]\ngoal: [5, 0]\nrobots: {max_speed: 3.0}\nlocalization: {correction_rate: 1.0}\n";
  const io::Scenario sc = io::parse_scenario(base + "controller: {" + keys + "}\n", "s.yaml");
  EXPECT_EQ(sc.scene.controller.kp, 2.0);
  EXPECT_EQ(sc.scene.controller.compliance, 2.0);
  EXPECT_EQ(sc.scene.controller.formation, hs::FormationControl::relative);
  EXPECT_FALSE(sc.scene.controller.warm_start);
  EXPECT_THROW_MESSAGE(io::parse_scenario(base + "controller: {kpp: 1}\n", "s.yaml"), io::ScenarioError,
                       "s.yaml: controller.kpp: unknown key (did you mean 'kp'?)");
}
