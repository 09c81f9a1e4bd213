// Private: the robot model, the simulator's plug-in seam for how a robot drives.
// The tracker decides where each support point should go (SupportCommand); the
// robot model turns that into the body command the Box2D adapter applies, once
// per physics step, and knows the robot's footprint (the adapter builds the body
// from it, the clearance monitor checks it against the truth).
//
// A new model (such as differential_offset: a differential drive with the support ahead
// of the axle) is one new file with a class derived from RobotModel and one registration line:
// in the list in robot_model.cpp for a built-in, register_robot_model(...) in its own file for
// a plug-in (a scene selects either by robots.drive). The omnidirectional disc
// (omni_disc_robot.cpp, "omni") is the default; differential_offset_robot.cpp is
// the paper's off-axle differential drive.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "hyperspring/sim/scene.hpp"
#include "common/registry.hpp"
#include "hyperspring/types.hpp"
#include "sim/robot_world.hpp"

namespace hyperspring::detail {

/// A robot's body as the adapter and the clearance monitor see it: a disc.
struct RobotFootprint {
  double radius = 0.2;  ///< [m]
  double mass = 30.0;   ///< [kg]
  bool fixed_rotation = true;  ///< false: the model turns the body (sets its angular velocity)
};

/// What the tracker asks of both robots for one control period (world frame).
struct SupportCommand {
  std::array<Vector2d, 2> setpoint{{Vector2d::Zero(), Vector2d::Zero()}};  ///< support setpoints [m]
  /// Commanded support velocities: feed-forward + kp·(setpoint − believed support) [m/s].
  std::array<Vector2d, 2> velocity{{Vector2d::Zero(), Vector2d::Zero()}};
};

class RobotModel {
 public:
  virtual ~RobotModel() = default;
  /// The name a scene selects the model by (e.g. "omni").
  virtual const char* name() const = 0;
  virtual RobotFootprint footprint() const = 0;
  /// True pose of robot i (0 or 1): its support point and its sensor heading.
  virtual Pose2 true_pose(const RobotWorld& world, int robot) const = 0;
  /// Once per control period, before the physics steps: the tracker's command and
  /// both robots' believed poses (what the robots know).
  virtual void command(const SupportCommand& command, const std::array<Pose2, 2>& believed) = 0;
  /// Once per physics step of dt [s]: applies the body command to the world
  /// (limits applied here; nothing is driven once the object is detached).
  virtual void apply(RobotWorld& world, double dt) = 0;
  /// The actuators' current commands, for tests and inspection: empty for the omni disc,
  /// [ω_R1, ω_L1, ω_R2, ω_L2] wheel speeds [rad/s] for differential_offset.
  virtual std::vector<double> actuators() const { return {}; }
};

/// One registered robot model: its name (robots.drive), a one-line doc, its factory and the
/// check of its own parameters (std::invalid_argument naming them; run for every scene).
struct RobotModelEntry {
  std::string name;
  std::string doc;
  std::unique_ptr<RobotModel> (*make)(const Scene&);
  void (*validate)(const RobotSpec&);
};
/// Every registered robot model, in registration order (the built-ins first).
const Registry<RobotModelEntry>& robot_model_registry();
/// Adds a plug-in model; std::invalid_argument for a taken or empty name or a missing function.
const RobotModelEntry& register_robot_model(RobotModelEntry entry);

/// The model named `drive` for the scene's robots (RobotSpec::drive); std::invalid_argument
/// naming the known models for an unknown name.
std::unique_ptr<RobotModel> make_robot_model(const Scene& scene, const std::string& drive);
inline constexpr const char* kDefaultRobotModel = "omni";
/// Names of the registered models, in registry order (robots.drive's allowed values).
const std::vector<std::string>& robot_model_names();

/// Scene::validate's check of robot.drive (a registered name) and of every registered
/// model's own parameters (std::invalid_argument naming the field).
void validate_robot_drive(const RobotSpec& robot);

/// The omnidirectional disc (omni_disc_robot.cpp).
std::unique_ptr<RobotModel> make_omni_disc_robot(const Scene& scene);
void validate_omni_disc_robot(const RobotSpec& robot);  // none of its own (RobotSpec's common fields)
/// The differential drive with the support ahead of the axle (differential_offset_robot.cpp).
std::unique_ptr<RobotModel> make_differential_offset_robot(const Scene& scene);
void validate_differential_offset_robot(const RobotSpec& robot);  // robots.differential.*

}  // namespace hyperspring::detail
