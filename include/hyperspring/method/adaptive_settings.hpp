// Settings and report of the `adaptive` path correction (docs/method.md,
// "The adaptive correction"): the paper's springs and hyperelliptic push with
// coefficients chosen from the sensed scan, a self-check by the exact certificate
// (object rectangle and both robot discs, motion between poses included) and an
// escalation over coefficients, iteration budgets and start candidates.
// A plain struct: every field can be filled from a coefficient profile.
#pragma once

#include <string>
#include <vector>

namespace hyperspring {

/// Coefficients of a tuned profile (docs/tuning.md) for the `adaptive` correction to try:
/// the paper's potential and springs with these values, as one attempt ("profile") after the
/// lattice attempts (docs/method.md, "Profiles as candidates"). Filled from `method.adaptive.profiles`.
struct AdaptiveCandidate {
  std::string name;     ///< the profile's name (reported as the attempt's `profile`)
  double n = 10.0;      ///< hyperellipse exponent ≥ 1
  double B = 0.020;     ///< push coefficient [m] ≥ 0
  double d_max = 1.0;   ///< saturation bound > 0
  double d_min = 1.25;  ///< cut-off ≥ d_max
  double k = 3.0;       ///< spring constant > 0
  int iterations = 30;  ///< sweeps allowed, in [1, 100000]
};

struct AdaptiveSettings {
  // ---- what counts as certified (against the sensed points) ----
  double robot_radius = 0.2;       ///< robot disc radius [m] ≥ 0 (Scene fills it from robots.radius)
  double clearance_margin = 0.02;  ///< certified: lower bound of the clearance > this [m] ≥ 0
  double check_tolerance = 0.01;   ///< the self-check's corner tolerance [m] > 0
  // ---- escalation ----
  double time_budget = 5.0;  ///< wall-clock safety net of one correction [s] > 0 (checked between attempts; docs/method.md)
  int max_attempts = 24;      ///< attempts at most (optimiser runs, or certificate checks of a path as it is), ≥ 1 (the deterministic bound)
  int check_every = 30;       ///< self-check an optimiser attempt's path every this many sweeps and end it when it certifies; 0: after its last sweep only
  // ---- the closed loop when nothing certifies (read by the simulator only; docs/method.md,
  //      "When nothing certifies") ----
  double uncertified_speed_fraction = 0.3;  ///< the carrot's cruise speed × this on an uncertified path, ∈ (0, 1]
  double uncertified_stop_distance = 0.1;   ///< the carrot stops this far before the first unclear pose [m] ≥ 0
  // ---- the coefficient rule (docs/method.md) ----
  bool adapt_coefficients = true;  ///< false: the potential's and settings' coefficients as given
  double B_min = 0.02;             ///< push coefficient where the path clears [m] > 0
  double B_max = 0.08;             ///< push coefficient at full intrusion [m] ≥ B_min
  double intrusion_scale = 0.15;   ///< intrusion depth at which B reaches B_max [m] > 0
  double clutter_d_min = 0.8;      ///< cut-off d_min in clutter (more than one side near) > 0
  int iterations_max = 120;        ///< iteration budget at full intrusion, ≥ 1
  // ---- the measured failure mechanisms, each an option ----
  bool proximity_weighting = true;  ///< weight pushes by (d_ref/max(d, d_floor))^p instead of count-averaging
  double proximity_power = 2.0;     ///< p ∈ [0, 8]
  bool lateral_push = true;         ///< keep only the push across the object's axis
  bool bending = true;              ///< three-point (bending) springs on P and θ
  double bending_k = 0.3;           ///< bending stiffness relative to k, ∈ [0, 10]
  bool heading_exploration = true;  ///< shifted / rotated start candidates and witness repairs
  double shift_step = 0.25;         ///< lateral shift of the shifted candidates [m] > 0
  double rotate_step = 0.35;        ///< heading change of a repair [rad] > 0
  // ---- lattice candidates (docs/method.md, "Lattice candidates") ----
  bool lattice = true;             ///< a start candidate from a lateral-offset × heading lattice (dynamic programming)
  double lattice_offset = 0.6;     ///< largest lateral offset of a station [m] > 0
  double lattice_step = 0.05;      ///< offset resolution [m] > 0 (at most 201 offsets)
  double lattice_turn = 0.6;       ///< largest heading change of a station [rad] ∈ (0, π/2]
  double lattice_turn_step = 0.1;  ///< heading resolution [rad] > 0 (at most 61 headings, 4000 states)
  // ---- tuned profiles as candidates (docs/method.md, "Profiles as candidates") ----
  std::vector<AdaptiveCandidate> candidates;  ///< tried in order after the lattice attempts; the first that certifies is taken
};

/// One attempt of an adaptive correction.
struct AdaptiveAttempt {
  std::string kind;          ///< "unchanged", "rule", "profile", "escalated", "lattice", "lattice_springs", "repair", "shifted"
  double B = 0.0;            ///< push coefficient used [m]
  double d_min = 0.0;        ///< cut-off used
  double k = 0.0;            ///< spring constant used
  int iterations = 0;        ///< sweeps allowed
  int sweeps = 0;            ///< sweeps made (fewer than allowed when an in-attempt self-check certified; 0: no optimiser run)
  double shift = 0.0;        ///< lateral shift of its start candidate [m] (repair: local shift)
  double clearance = 0.0;    ///< certificate lower bound against the sensed points (object and discs) [m]
  bool certified = false;    ///< clearance > clearance_margin
  double seconds = 0.0;      ///< wall time of the attempt [s]
  std::string profile;       ///< kind "profile": the candidate's name
};

}  // namespace hyperspring
