// Shared by the plug-in tests: a small scenario file with `extra` keys appended.
#pragma once

#include <string>

#include "hyperspring/io/scenario.hpp"
#include "test_utils.hpp"

namespace plugin_test {

/// `extra` may give its own robots: section (else robots: {radius: 0.15}).
inline std::string scenario(const std::string& extra) {
  const std::string robots = extra.find("robots:") == std::string::npos ? "robots: {radius: 0.15}\n" : "";
  return "format: hyperspring-scenario/1\nname: toy\nobstacles: {boxes: [{center: [3, 1.2], size: [0.5, 0.5]}]}\n" +
         robots + "start: [0, 0]\ngoal: [5, 0]\n" + extra;
}

}  // namespace plugin_test

#define EXPECT_SCENARIO_ERROR(stmt, message) EXPECT_THROW_MESSAGE(stmt, hyperspring::io::ScenarioError, message)
