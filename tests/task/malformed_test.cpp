// Malformed hybrid tasks: each mistake gives its exact message at its LINE:COL (issue 3). The
// files are built from one valid base by replacing lines, so the position of every mistake can
// be read off the text below (lines and columns are 1-based; the column is the offending
// token's first character).
#include <catch2/catch.hpp>
#include <map>
#include <sstream>

#include "taskframe/task/hybrid_task.hpp"
#include "taskframe/task/hybrid_task_reader.hpp"
#include "taskframe/yaml/reader.hpp"

using namespace taskframe;

namespace {

// A valid task; line numbers on the right.
const std::vector<std::string> kBase = {
    "kind: hybrid",                                                                 // 1
    "name: t",                                                                      // 2
    "robot: robots/ur5e.yaml",                                                      // 3
    "task_frame: {origin: payload-base-center, z: plane-normal, x: path-tangent}",  // 4
    "contact: {type: face-on-plane, friction: 0}",                                  // 5
    "path: {type: line, points: [[0.4, -0.1], [0.4, 0.1]], speed: 0.05}",           // 6
    "constraints:",                                                                 // 7
    "  natural: {f_x: 0, f_y: 0, v_z: 0, w_x: 0, w_y: 0, m_z: 0}",                  // 8
    "  artificial: {v_x: path-speed, v_y: 0, f_z: -10, m_x: 0, m_y: 0, w_z: 0}",    // 9
    "sim: {dt: 0.001, duration: 10}",                                               // 10
};

/// The base with lines replaced (1-based; an empty replacement removes the line's text).
std::string edited(const std::map<int, std::string>& replace) {
  std::ostringstream os;
  for (size_t i = 0; i < kBase.size(); ++i) {
    auto it = replace.find(static_cast<int>(i) + 1);
    os << (it == replace.end() ? kBase[i] : it->second) << "\n";
  }
  for (const auto& [line, text] : replace) {
    if (line > static_cast<int>(kBase.size())) os << text << "\n";
  }
  return os.str();
}

const std::string kFile = std::string(TASKFRAME_SOURCE_DIR) + "/tasks/bad.yaml";

/// The error text (without the file name) that reading `text` gives, or "ok".
std::string errorOf(const std::string& text) {
  try {
    task::readHybridTask(yaml::Reader::fromString(text, kFile));
  } catch (const yaml::SpecError& e) {
    const std::string what = e.what();
    return what.substr(kFile.size() + 1);
  }
  return "ok";
}

/// A line appended to the base as line 11, the token its error must point at, and a part of
/// the message.
struct LineCase {
  std::string line;
  std::string token;
  std::string message;
};

/// Each case's line is refused at its token's column with its message.
void checkRefusals(const std::vector<LineCase>& cases) {
  for (const LineCase& c : cases) {
    INFO(c.line);
    const std::string error = errorOf(edited({{11, c.line}}));
    INFO(error);
    const std::string where = "11:" + std::to_string(c.line.find(c.token) + 1) + ": error: ";
    CHECK(error.rfind(where, 0) == 0);
    CHECK(error.find(c.message) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("The base task is valid") { CHECK(errorOf(edited({})) == "ok"); }

TEST_CASE("Malformed hybrid tasks give the exact message at LINE:COL") {
  // `token`: the text the error must point at; the expected column is where it first occurs
  // on the expected line (so no column is counted by hand). Empty: the column as written.
  struct Case {
    const char* what;
    std::map<int, std::string> edit;
    std::string expected;
    std::string token;
  };
  const std::vector<Case> cases = {
      {"YAML syntax error",
       {{8, "  natural: {f_x: 0, f_y: 0, v_z: 0, w_x: 0, w_y: 0, m_z: 0"}},
       "9:3: error: YAML syntax: end of map flow not found",
       ": {v_x"},  // yaml-cpp notices the unclosed map at the next key's colon
      {"unknown top-level key",
       {{11, "gains: {kp: 1}"}},
       "11:1: error: unknown key 'gains' in a hybrid task (allowed: kind, name, robot, "
       "task_frame, contact, path, constraints, phases, expect, coupling, faults, scene, "
       "controller, sensor, sim)",
       "gains"},
      {"missing axis (natural), no contact model",
       {{5, ""}, {8, "  natural: {f_x: 0, f_y: 0, v_z: 0, w_x: 0, w_y: 0}"}},
       "8:12: error: axis rz has no natural constraint: write w_z or m_z under "
       "constraints.natural or give a contact model (contact: {type: …})",
       "{f_x"},
      {"missing axis (artificial)",
       {{9, "  artificial: {v_x: path-speed, v_y: 0, f_z: -10, m_x: 0, m_y: 0}"}},
       "9:15: error: axis rz has no artificial constraint in constraints.artificial: write w_z "
       "(its natural constraint is m_z = 0)",
       "{v_x"},
      {"duplicate axis (natural: v_x and f_x)",
       {{8, "  natural: {f_x: 0, f_y: 0, v_z: 0, w_x: 0, w_y: 0, m_z: 0, v_x: 0}"}},
       "8:57: error: axis x has two natural constraints (f_x and v_x): each axis has exactly one",
       "v_x"},
      {"duplicate axis (artificial: v_y and f_y)",
       {{9, "  artificial: {v_x: path-speed, v_y: 0, f_y: 0, f_z: -10, m_x: 0, m_y: 0, w_z: 0}"}},
       "9:42: error: axis y has two artificial constraints (v_y and f_y): each axis has exactly "
       "one",
       "f_y"},
      {"duplicate key",
       {{9, "  artificial: {v_x: path-speed, v_y: 0, v_y: 0, f_z: -10, m_x: 0, m_y: 0, w_z: 0}"}},
       "9:42: error: duplicate key 'v_y' in constraints.artificial",
       "v_y: 0, f_z"},
      {"both constraints on one quantity",
       {{9, "  artificial: {v_x: path-speed, v_y: 0, v_z: 0, m_x: 0, m_y: 0, w_z: 0}"}},
       "9:42: error: both constraints of axis z are on v_z (natural v_z = 0, artificial v_z: 0): "
       "the artificial constraint must be on f_z",
       "v_z"},
      {"motion reference contradicting the plane (v_z = 0.01)",
       {{9, "  artificial: {v_x: path-speed, v_y: 0, v_z: 0.01, m_x: 0, m_y: 0, w_z: 0}"}},
       "9:42: error: motion reference 'v_z: 0.01' contradicts the natural constraint v_z = 0 of "
       "axis z: the artificial constraint of axis z must be on f_z",
       "v_z"},
      {"force reference on a motion axis",
       {{9, "  artificial: {f_x: 2, v_y: 0, f_z: -10, m_x: 0, m_y: 0, w_z: 0}"}},
       "9:17: error: force reference 'f_x: 2' contradicts the natural constraint f_x = 0 of axis "
       "x: the artificial constraint of axis x must be on v_x",
       "f_x"},
      {"natural constraint contradicting the contact model (quantity)",
       {{8, "  natural: {v_x: 0, f_y: 0, v_z: 0, w_x: 0, w_y: 0, m_z: 0}"}},
       "8:14: error: axis x: natural constraint 'v_x: 0' contradicts contact 'face-on-plane', "
       "which implies f_x = 0",
       "v_x"},
      {"natural constraint contradicting the contact model (value)",
       {{8, "  natural: {f_x: 0, f_y: 0, v_z: 0.01, w_x: 0, w_y: 0, m_z: 0}"}},
       "8:38: error: axis z: natural constraint 'v_z: 0.01' contradicts contact 'face-on-plane', "
       "which implies v_z = 0",
       "0.01"},
      {"pulling force on the plane",
       {{9, "  artificial: {v_x: path-speed, v_y: 0, f_z: 5, m_x: 0, m_y: 0, w_z: 0}"}},
       "9:47: error: f_z reference '5' reaches 5 N > 0, which would pull on the plane: a plane "
       "contact can only push (f_z ≤ 0; f_z < 0 presses along −z onto the plane)",
       "5,"},
      {"pulling force reached by a ramp",
       {{9,
         "  artificial: {v_x: path-speed, v_y: 0, f_z: {ramp: {from: -10, to: 2, duration: 1}}, "
         "m_x: 0, m_y: 0, w_z: 0}"}},
       "9:47: error: f_z reference '{ramp: …}' reaches 2 N > 0, which would pull on the plane: a "
       "plane contact can only push (f_z ≤ 0; f_z < 0 presses along −z onto the plane)",
       "{ramp"},
      {"non-orthonormal frame (not a unit vector)",
       {{4, "task_frame: {origin: tool, z: plane-normal, x: [1, 1, 0]}"}},
       "4:50: error: task_frame x [1, 1, 0] is not a unit vector (norm 1.41421356237): the task "
       "frame must be orthonormal",
       "[1, 1, 0]"},
      {"non-orthonormal frame (axes not orthogonal)",
       {{4, "task_frame: {origin: tool, x: [1, 0, 0], z: [0.6, 0, 0.8]}"}},
       "4:46: error: task_frame x and z are not orthogonal (x·z = 0.6): the task frame must be "
       "orthonormal",
       "[0.6"},
      {"left-handed frame",
       {{4, "task_frame: {origin: tool, x: world-x, y: world-y, z: -world-z}"}},
       "4:52: error: task_frame x, y, z are left-handed (x × y = −z): the task frame must be "
       "right-handed",
       "-world-z"},
      {"frame with one axis only",
       {{4, "task_frame: {origin: tool, z: plane-normal}"}},
       "4:13: error: task_frame needs two of its axes x, y, z (the third completes a right-handed "
       "frame) or rpy; it gives only one",
       "{origin"},
      {"plane contact with a tilted task frame",
       {{4, "task_frame: {origin: tool, rpy: [0.3, 0, 0]}"}},
       "4:13: error: contact 'face-on-plane' needs the task frame's z axis on the plane normal "
       "(z: plane-normal); this frame has z = [0, -0.295520206661, 0.955336489126]",
       "{origin"},
      {"unknown key in a nested map",
       {{5, "contact: {type: face-on-plane, friction: 0, stiffness: 1e6}"}},
       "5:45: error: unknown key 'stiffness' in contact (allowed: type, friction)",
       "stiffness"},
      {"unknown contact type",
       {{5, "contact: {type: face-on-face}"}},
       "5:17: error: contact type 'face-on-face' is not one of: face-on-plane, point-on-plane, "
       "peg-in-hole, revolute-crank, free",
       "face-on-face"},
      {"unknown quantity",
       {{9, "  artificial: {v_x: path-speed, v_y: 0, f_z: -10, m_x: 0, m_y: 0, w_q: 0}"}},
       "9:66: error: unknown quantity 'w_q' in constraints.artificial artificial constraints "
       "(expected v_x v_y v_z w_x w_y w_z or f_x f_y f_z m_x m_y m_z)",
       "w_q"},
      {"wrong type (a list where a number goes)",
       {{9, "  artificial: {v_x: path-speed, v_y: [0], f_z: -10, m_x: 0, m_y: 0, w_z: 0}"}},
       "9:40: error: reference of v_y must be a number, path-speed, or one of {ramp: …}, "
       "{trapezoid: …}, {sinusoid: …}, {piecewise: […]}",
       "[0]"},
      {"wrong type (text where a number goes)",
       {{10, "sim: {dt: fast, duration: 10}"}},
       "10:11: error: sim dt must be a number, not 'fast'",
       "fast"},
      {"non-finite number",
       {{9, "  artificial: {v_x: path-speed, v_y: 0, f_z: .nan, m_x: 0, m_y: 0, w_z: 0}"}},
       "9:47: error: reference of f_z must be finite",
       ".nan"},
      {"impossible value (negative mass)",
       {{11, "scene: {payload: {mass: -0.8}}"}},
       "11:25: error: payload mass must be positive",
       "-0.8"},
      {"zero-length path",
       {{6, "path: {type: line, points: [[0.4, 0.1], [0.4, 0.1]], speed: 0.05}"}},
       "6:41: error: path points 0 and 1 coincide: the path would have a zero-length segment",
       "[0.4, 0.1]]"},
      {"zero-sweep arc",
       {{6, "path: {type: arc, center: [0.4, 0], radius: 0.1, sweep: 0, speed: 0.05}"}},
       "6:58: error: path sweep must not be zero: the path would have zero length",
       "0, speed"},
      {"blend radius that does not fit",
       {{6,
         "path: {type: polyline, points: [[0.4, 0], [0.42, 0], [0.42, 0.2]], blend: 0.05, "
         "speed: 0.05}"}},
       "6:73: error: path: blend radius 0.050000 does not fit between points 0 and 1",
       "0.05,"},
      {"path-speed on a force axis",
       {{9, "  artificial: {v_x: path-speed, v_y: 0, f_z: path-speed, m_x: 0, m_y: 0, w_z: 0}"}},
       "9:47: error: path-speed is the speed along the path (m/s), the reference of v_x (the "
       "task frame's x is the path tangent), not of f_z",
       "path-speed, m_x"},
      {"path-speed across the path",
       {{9, "  artificial: {v_x: path-speed, v_y: path-speed, f_z: -10, m_x: 0, m_y: 0, w_z: 0}"}},
       "9:38: error: path-speed is the speed along the path (m/s), the reference of v_x (the "
       "task frame's x is the path tangent), not of v_y",
       "path-speed, f_z"},
      {"path-tangent without a path",
       {{6, ""}, {9, "  artificial: {v_x: 0.01, v_y: 0, f_z: -10, m_x: 0, m_y: 0, w_z: 0}"}},
       "4:63: error: task_frame x: path-tangent needs a path: section",
       "path-tangent"},
      {"phase with no completion condition",
       {{11, "phases:"}, {12, "  - {name: slide}"}},
       "12:12: error: phase 'slide' has no completion condition (until: {time: …}, {path: end}, "
       "{f_z: {below: …}}, any/all)",
       "slide"},
      {"two conditions in one until",
       {{11, "phases:"}, {12, "  - {name: slide, until: {time: 2, path: end}}"}},
       "12:26: error: a completion condition is a map with one key: time, path, any, all, or a "
       "quantity (v_x … m_z); combine several with any: or all:",
       "{time"},
      {"unknown completion condition",
       {{11, "phases:"}, {12, "  - {name: slide, until: {distance: 0.2}}"}},
       "12:27: error: unknown completion condition 'distance' (expected time, path, any, all, or "
       "a quantity v_x … m_z)",
       "distance"},
      {"force reference in a free-space phase",
       {{11, "phases:"},
        {12, "  - {name: up, in_contact: false, artificial: {f_z: -1}, until: {time: 1}}"}},
       "12:50: error: force reference 'f_z: -1' in phase 'up', which has no contact (in_contact: "
       "false): a phase in free space gives motion references only (v_z)",
       "f_z"},
      {"free-space phase keeping a force axis",
       {{11, "phases:"},
        {12, "  - {name: up, in_contact: false, artificial: {v_z: 0.01}, until: {time: 1}}"}},
       "12:45: error: phase 'up' has no contact (in_contact: false), but axis rx keeps the task's "
       "force reference m_x: write a motion reference w_x for it",
       "{v_z"},
      {"duplicate phase name",
       {{11, "phases:"},
        {12, "  - {name: a, until: {time: 1}}"},
        {13, "  - {name: a, until: {time: 1}}"}},
       "13:12: error: duplicate phase name 'a'",
       "a,"},
      {"expectation on an unknown quantity",
       {{11, "expect: {f_w: {rms: 0.5}}"}},
       "11:10: error: expectation on unknown quantity 'f_w' (expected v_x … w_z, f_x … m_z, "
       "path_error, tilt, contact_moment, cop_margin)",
       "f_w"},
      {"expectation on an unknown phase",
       {{11, "expect: {f_z: {rms: 0.5, phase: slid}}"}},
       "11:33: error: expectation on f_z names unknown phase 'slid' (phases: main)",
       "slid"},
      {"expectation without a bound",
       {{11, "expect: {f_z: {phase: main}}"}},
       "11:15: error: expectation on f_z needs rms or max",
       "{phase"},
      {"trapezoid too short",
       {{9,
         "  artificial: {v_x: {trapezoid: {to: 0.05, accel: 0.1, duration: 0.5}}, v_y: 0, "
         "f_z: -10, m_x: 0, m_y: 0, w_z: 0}"}},
       "9:63: error: trapezoid duration 0.5 s is too short to reach 0.05 and come back with accel "
       "0.1 (needs 1 s)",
       "0.5}"},
      {"piecewise times not increasing",
       {{9,
         "  artificial: {v_x: path-speed, v_y: 0, f_z: {piecewise: [{at: 0, value: -10}, "
         "{at: 0, value: -20}]}, m_x: 0, m_y: 0, w_z: 0}"}},
       "9:84: error: piecewise reference times must increase (0 after 0)",
       "0, value: -20"},
      {"sim too short for the phases",
       {{10, "sim: {dt: 0.001, duration: 2}"}},
       "10:6: error: sim duration 2 s is shorter than the phases' nominal duration 4 s",
       "{dt"},
      {"friction disagreeing with the scene",
       {{5, "contact: {type: face-on-plane, friction: 0.3}"},
        {11, "scene: {plane: {friction: 0}}"}},
       "5:42: error: contact friction 0.3 differs from scene.plane.friction 0",
       "0.3"},
      {"coupling: a step on a natural axis",
       {{11,
         "coupling: {steps: {v_x: 0.01, v_y: 0.002, f_z: -2, m_x: 0.02, m_y: 0.02, w_z: 0.02, m_z: "
         "0.1}}"}},
       "11:0: error: coupling steps: m_z is a natural constraint in phase 'main'; the "
       "artificial quantity on axis rz is w_z",
       "m_z"},
      {"coupling: an artificial axis without a step",
       {{11, "coupling: {steps: {v_x: 0.01, v_y: 0.002, f_z: -2, m_x: 0.02, m_y: 0.02}}"}},
       "11:0: error: coupling steps: missing a step for w_z (every artificial axis of "
       "phase 'main' needs one)",
       "{v_x"},
      {"coupling: a step that makes the normal force pull",
       {{11,
         "coupling: {steps: {v_x: 0.01, v_y: 0.002, f_z: 12, m_x: 0.02, m_y: 0.02, w_z: 0.02}}"}},
       "11:0: error: coupling step f_z = 12 N takes the normal force to 2 N >= 0, which "
       "would pull on the plane (f_z < 0 presses)",
       "12"},
      {"coupling: a moment step that tips the payload",
       {{11,
         "coupling: {steps: {v_x: 0.01, v_y: 0.002, f_z: -2, m_x: 0.5, m_y: 0.02, w_z: 0.02}}"}},
       "11:0: error: coupling step m_x = 0.5 N·m takes the moment to 0.5 N·m, more than the "
       "base holds (r |f_z| = 0.4 N·m): the payload would tip",
       "0.5,"},
      {"coupling: a phase in free space",
       {{11, "phases:"},
        {12, "  - {name: tare, in_contact: false, until: {time: 0.5},"},
        {13, "     artificial: {v_x: 0, v_y: 0, v_z: 0, w_x: 0, w_y: 0, w_z: 0}}"},
        {14, "  - {name: slide, until: {path: end}}"},
        {15,
         "coupling: {phase: tare, steps: {v_x: 0.01, v_y: 0.002, f_z: -2, m_x: 0.02, m_y: 0.02, "
         "w_z: 0.02}}"}},
       "15:0: error: coupling phase 'tare' is not in contact",
       "tare"},
      {"coupling: steps not a map",
       {{11, "coupling: {steps: [0.01, 0.002]}"}},
       "11:0: error: coupling steps must be a map like {v_x: 0.01, f_z: -2}",
       "[0.01"},
      {"coupling: a step on something that is not an axis quantity",
       {{11, "coupling: {steps: {v_x: 0.01, speed: 0.1}}"}},
       "11:0: error: coupling steps: 'speed' is not an axis quantity (v_x … m_z)",
       "speed"},
      {"coupling: a zero step",
       {{11, "coupling: {steps: {v_x: 0.01, v_y: 0.0, f_z: -2, m_x: 0.02, m_y: 0.02, w_z: 0.02}}"}},
       "11:0: error: coupling step v_y must not be zero",
       "0.0,"},
      {"coupling: an unknown phase",
       {{11,
         "coupling: {phase: slide, steps: {v_x: 0.01, v_y: 0.002, f_z: -2, m_x: 0.02, m_y: 0.02, "
         "w_z: 0.02}}"}},
       "11:0: error: coupling phase 'slide' is not one of the task's phases",
       "slide"},
      {"coupling: longer than its phase",
       {{11,
         "coupling: {after: 30, steps: {v_x: 0.01, v_y: 0.002, f_z: -2, m_x: 0.02, m_y: 0.02, w_z: "
         "0.02}}"}},
       "11:0: error: coupling after + observe = 30.4 s is longer than phase 'main' (4 s)",
       "30"},
      {"coupling: unknown key",
       {{11,
         "coupling: {at: 1, steps: {v_x: 0.01, v_y: 0.002, f_z: -2, m_x: 0.02, m_y: 0.02, w_z: "
         "0.02}}"}},
       "11:0: error: unknown key 'at' in coupling (allowed: phase, after, observe, "
       "steps, max)",
       "at"},
      {"scene: solver iterations out of range",
       {{11, "scene: {solver_iterations: 0}"}},
       "11:0: error: solver_iterations must be in 1..10000 (got 0)",
       "0}"},
      {"scene: a contact error reduction beyond 1",
       {{11, "scene: {contact_erp: 1.5}"}},
       "11:0: error: contact_erp must be in (0, 1] (got 1.5)",
       "1.5}"},
      {"scene: a base ring of two spheres",
       {{11, "scene: {base_ring: {spheres: 2}}"}},
       "11:0: error: base_ring spheres must be >= 3 (got 2)",
       "2}"},
      {"scene: ring spheres as large as the payload",
       {{11, "scene: {payload: {radius: 0.04}, base_ring: {sphere_radius: 0.05}}"}},
       "11:0: error: base_ring sphere_radius 0.05 m must be smaller than the payload "
       "radius 0.04 m",
       "0.05"},
      {"controller: a negative disturbance filter cutoff",
       {{11, "controller: {disturbance_compensation: true, disturbance_filter_hz: -1}"}},
       "11:0: error: disturbance_filter_hz must be positive",
       "-1"},
      {"controller: a negative joint observer cutoff",
       {{11, "controller: {joint_observer_hz: -2.5}"}},
       "11:0: error: joint_observer_hz must not be negative",
       "-2.5"},
      {"controller: the law's old name, refused with its new one",
       {{11, "controller: {law: raibert-craig}"}},
       "11:0: error: controller law 'raibert-craig' is now 'jacobian-transpose': the law is a "
       "Jacobian-transpose PD with the task inertia at the start and gravity compensation, not "
       "Raibert and Craig's (1981) hybrid law (docs/hybrid-control.md)",
       "raibert-craig"},
      {"controller: an unknown law lists the laws",
       {{11, "controller: {law: pid}"}},
       "11:0: error: controller law 'pid' is not one of: decoupled, jacobian-transpose, "
       "impedance, admittance",
       "pid"},
      {"controller: the friction feed-forward not a boolean",
       {{11, "controller: {friction_feedforward: sometimes}"}},
       "11:0: error: friction_feedforward must be true or false, not 'sometimes'",
       "sometimes"},
      {"controller: disturbance compensation not a boolean",
       {{11, "controller: {disturbance_compensation: maybe}"}},
       "11:0: error: disturbance_compensation must be true or false, not 'maybe'",
       "maybe"},
      {"moment reference beyond the base's support",
       {{9, "  artificial: {v_x: path-speed, v_y: 0, f_z: -10, m_x: 0.3, m_y: 0.3, w_z: 0}"}},
       "9:0: error: in constraints.artificial the moment references reach |m| = 0.4243 "
       "N·m at t = 0 s, more than the base can hold with f_z = -10 N (|m| ≤ r |f_z| = 0.4 "
       "N·m for the base radius r = 0.04 m): the payload would tip",
       "{v_x"},
      {"moment reference beyond the support of a phase's smaller force",
       {{11, "phases:"},
        {12, "  - {name: slide, until: {path: end}, artificial: {f_z: -5, m_x: 0.25}}"}},
       "12:0: error: in phase 'slide' the moment references reach |m| = 0.25 N·m at t = 0 "
       "s, more than the base can hold with f_z = -5 N (|m| ≤ r |f_z| = 0.2 N·m for the "
       "base radius r = 0.04 m): the payload would tip",
       "{f_z"},
      {"moment reference within the support with a larger base",
       {{9, "  artificial: {v_x: path-speed, v_y: 0, f_z: -10, m_x: 0.3, m_y: 0.3, w_z: 0}"},
        {11, "scene: {payload: {radius: 0.05}}"}},
       "ok",
       ""},
      {"missing robot", {{3, ""}}, "1:1: error: missing 'robot' in the task", ""},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    const std::string text = edited(c.edit);
    std::string expected = c.expected;
    if (!c.token.empty()) {
      const size_t colon = expected.find(':');
      const int line = std::stoi(expected.substr(0, colon));
      std::istringstream in(text);
      std::string l;
      for (int k = 0; k < line; ++k) std::getline(in, l);
      const size_t col = l.find(c.token);
      REQUIRE(col != std::string::npos);
      const size_t colon2 = expected.find(':', colon + 1);
      expected = std::to_string(line) + ":" + std::to_string(col + 1) + expected.substr(colon2);
    }
    CHECK(errorOf(text) == expected);
  }
  CHECK(cases.size() >= 30);
}

TEST_CASE("Friction on the plane: tangential natural constraints must be written by hand") {
  // With friction the contact no longer implies f_x = f_y = m_z = 0 (naturalConstraintsOf);
  // the file must then say what it treats as natural.
  const std::string text = edited({{5, "contact: {type: face-on-plane, friction: 0.3}"},
                                   {8, "  natural: {v_z: 0, w_x: 0, w_y: 0}"}});
  CHECK(
      errorOf(text) ==
      "8:12: error: axis x has no natural constraint: write v_x or f_x under "
      "constraints.natural (contact 'face-on-plane' with friction 0.3 implies none on this axis)");
}

TEST_CASE("The plant/model split keys (issue 13) are read or refused at their position") {
  const std::vector<LineCase> cases = {
      {"scene: {joint_friction: [0.1, 0.2]}", "[0.1",
       "joint_friction has 2 entries; the robot has 6 joints"},
      {"scene: {joint_friction: [0.1, 0.1, -0.2, 0.1, 0.1, 0.1]}", "-0.2",
       "joint_friction must be >= 0"},
      {"controller: {model: {payload: {mass: 0.4, colour: red}}}", "colour",
       "unknown key 'colour' in controller.model.payload"},
      {"controller: {model: {payload: {inertia: {ixx: 0.001}}}}", "{ixx",
       "missing 'iyy' in controller.model.payload.inertia"},
      {"controller: {model: {robot: r.yaml}}", "robot", "unknown key 'robot' in controller.model"},
      {"sensor: {delay_steps: 11}", "11}", "sensor delay_steps must be in 0..10 (got 11)"},
      {"sensor: {sampling: mean}", "mean}",
       "sensor sampling 'mean' is not one of: instant, period-mean"},
  };
  checkRefusals(cases);
  const task::HybridTask t = task::readHybridTask(yaml::Reader::fromString(
      edited({{11,
               "controller: {model: {payload: {mass: 0.4, com: [0, 0, 0.01], inertia: {ixx: "
               "0.001, iyy: 0.002, izz: 0.0005}}}}"},
              {12, "scene: {joint_friction: 0.3}"},
              {13, "sensor: {delay_steps: 1, sampling: period-mean}"}}),
      kFile));
  const task::ControllerSettings::ModelPayload& m = t.settings.controller.model_payload;
  CHECK(m.mass.value() == 0.4);
  CHECK(m.com.value() == Eigen::Vector3d(0, 0, 0.01));
  CHECK(m.inertia.value() == Eigen::Vector3d(0.001, 0.002, 0.0005));
  CHECK(t.settings.scene.joint_friction == Eigen::VectorXd::Constant(6, 0.3));
  CHECK(t.settings.sensor.delay_steps == 1);
  CHECK(t.settings.sensor.sampling == task::SensorSettings::Sampling::kPeriodMean);
}

TEST_CASE(
    "A model payload relative to the plant's, a top-face grasp and relative expectation "
    "bounds are read, or refused at their position") {
  const std::vector<LineCase> cases = {
      {"controller: {model: {payload: {mass: 0.4, mass_scale: 0.5}}}", "0.5}",
       "controller.model.payload gives both mass and mass_scale: one fixes it"},
      {"controller: {model: {payload: {com: [0, 0, 0], com_offset: [0, 0, 0.01]}}}", "[0, 0, 0.01]",
       "gives both com and com_offset"},
      {"controller: {model: {payload: {inertia_scale: -1}}}", "-1",
       "model payload inertia_scale must be positive"},
      {"scene: {payload: {grasp: bottom-face}}", "bottom-face", "top-face"},
      {"expect: {path_error: {max: {relative: 0.1}}}", "0.1}",
       "path_error has no reference, so a bound relative to it means nothing"},
      {"expect: {f_z: {rms: {relative: 0}}}", "0}", "expect f_z rms relative must be positive"},
      {"expect: {f_z: {rms: {at_least: 0.05}}}", "{at_least", "missing 'relative'"},
      {"expect: {f_z: {rms: {relative: 0.02, of: f_z}}}", "of:", "unknown key 'of'"},
  };
  checkRefusals(cases);
  const task::HybridTask t = task::readHybridTask(yaml::Reader::fromString(
      edited({{11,
               "controller: {model: {payload: {mass_scale: 1.5, inertia_scale: 0.7, com_offset: "
               "[0.01, 0, 0]}}}"},
              {12, "scene: {payload: {height: 0.2, grasp: top-face}}"},
              {13,
               "expect: {f_z: {rms: {relative: 0.02, at_least: 0.05}, max: 0.3}, v_y: {rms: "
               "{relative: 0.01}}}"}}),
      kFile));
  const task::ControllerSettings::ModelPayload& m = t.settings.controller.model_payload;
  CHECK(m.mass_scale.value() == 1.5);
  CHECK(m.inertia_scale.value() == 0.7);
  CHECK(m.com_offset.value() == Eigen::Vector3d(0.01, 0, 0));
  CHECK(!m.mass);
  // The top face of a 0.2 m cylinder at the flange: the shipped tasks' explicit grasp
  // {xyz: [0, 0, h/2], rpy: [π, 0, 0]}, read through the same reader.
  const task::HybridTask explicit_grasp = task::readHybridTask(yaml::Reader::fromString(
      edited({{12,
               "scene: {payload: {height: 0.2, grasp: {xyz: [0, 0, 0.1], rpy: "
               "[3.141592653589793, 0, 0]}}}"}}),
      kFile));
  CHECK(t.settings.scene.payload.T_tool_payload.isApprox(
      explicit_grasp.settings.scene.payload.T_tool_payload, 1e-15));
  REQUIRE(t.expect.size() == 2);
  CHECK(t.expect[0].rms.value() == task::ErrorBound{0.05, 0.02});
  CHECK(t.expect[0].max.value() == task::ErrorBound{0.3, 0});
  CHECK(t.expect[1].rms.value() == task::ErrorBound{0, 0.01});
  // max(at_least, relative · the largest |reference|).
  CHECK(t.expect[0].rms->resolve(10) == Approx(0.2).epsilon(1e-15));
  CHECK(t.expect[0].rms->resolve(1) == 0.05);
}
