#pragma once
/// @file A validated `kind: hybrid` task (docs/design.md, "Task files"; issue 3): task frame,
/// natural and artificial constraints per axis, the derived selection matrices, the path, phases
/// with completion conditions, expectations, and the scene/controller/sensor/sim settings. Plain
/// structs: everything here has been checked by readHybridTask (task/hybrid_task_reader.hpp);
/// nothing downstream sees YAML.
///
/// Frames: W world (= robot base), T task frame. Axis order [x y z rx ry rz] of T; twists
/// [v; ω] are the payload's absolute twist at o_T, wrenches [f; m] what the payload applies to
/// the environment at o_T, both in T's coordinates (docs/control-reference.md).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "taskframe/model/robot_model.hpp"
#include "taskframe/task/axes.hpp"
#include "taskframe/task/contact_model.hpp"
#include "taskframe/task/coupling_request.hpp"
#include "taskframe/task/faults.hpp"
#include "taskframe/task/hybrid_settings.hpp"
#include "taskframe/task/path.hpp"
#include "taskframe/task/reference.hpp"
#include "taskframe/task/speed_profile.hpp"
#include "taskframe/yaml/spec_error.hpp"

namespace taskframe::task {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// `task_frame:` as written.
struct TaskFrameSpec {
  enum class Origin {
    kPayloadBaseCenter,  ///< centre of the payload's base face (fixed on the payload)
    kTool,               ///< the robot's tool frame origin
    kWorldPoint,         ///< a fixed point in W (`origin: [x, y, z]`)
  };
  /// How one axis of T is given.
  enum class AxisSource {
    kPlaneNormal,  ///< the plane's normal (z of the plane frame P; +z of W by default)
    kPathTangent,  ///< the path tangent at the point nearest to o_T (moves with the path)
    kVector,       ///< a fixed vector in W (`[x, y, z]`, or `world-x` … `-world-z`)
    kDerived,      ///< not written: completes a right-handed frame from the other two
  };
  Origin origin = Origin::kPayloadBaseCenter;
  Eigen::Vector3d origin_world = Eigen::Vector3d::Zero();  ///< m, for kWorldPoint
  std::array<AxisSource, 3> axis_source{AxisSource::kDerived, AxisSource::kDerived,
                                        AxisSource::kDerived};  ///< x, y, z
  std::array<Eigen::Vector3d, 3> axis_world{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                            Eigen::Vector3d::UnitZ()};  ///< for kVector, unit
  /// True when an axis is kPathTangent: R_world_task follows the path (ω_T = κ ṡ z_T).
  bool moves_with_path = false;
  /// The plane frame P (scene.plane's pose): `plane-normal` is its z, a path lies in its x–y.
  Eigen::Isometry3d T_world_plane = Eigen::Isometry3d::Identity();
  /// R_world_task for a fixed frame, or at s = 0 for a moving one.
  Eigen::Matrix3d R_world_task = Eigen::Matrix3d::Identity();

  /// R_world_task at a path point: for a moving frame x_T = R_WP (t, 0), z_T = the plane
  /// normal, y_T = z × x;
  /// for a fixed frame the constant rotation. Allocation-free.
  Eigen::Matrix3d rotationAt(const PathPoint& point) const;
};

/// The selection matrices, derived from the constraints (Raibert–Craig 1981; Mason 1981).
struct Selection {
  /// Diagonal over [x y z rx ry rz] of T: 1 = force-controlled (artificial constraint on the
  /// wrench), 0 = motion-controlled.
  Matrix6d S_f = Matrix6d::Zero();
  Matrix6d S_v = Matrix6d::Identity();  ///< I − S_f
  /// World-frame forms for a task rotation R: A S A^T with A = blockdiag(R, R) (non-diagonal
  /// when T is rotated with respect to W).
  Matrix6d forceWorld(const Eigen::Matrix3d& R_world_task) const;
  Matrix6d motionWorld(const Eigen::Matrix3d& R_world_task) const;
  bool isForce(Axis a) const { return S_f(index(a), index(a)) > 0.5; }
};

/// The artificial constraint of one axis: which quantity the controller imposes and its
/// reference.
struct ArtificialConstraint {
  Quantity quantity = Quantity::kTwist;
  Reference reference;
  yaml::Mark mark;  ///< where the reference is written (for refusals made after reading)
};

/// The natural constraint of one axis: the quantity that the contact holds at `value` (0 for
/// every contact model; a hand-written one may give another constant).
struct NaturalConstraint {
  Quantity quantity = Quantity::kWrench;
  double value = 0;
  bool from_contact = false;  ///< implied by `contact:` (true) or written by hand only
};

/// A phase's completion condition (`until:`). A tree: leaves test one quantity, kAny/kAll
/// combine their children.
struct Condition {
  enum class Type {
    kBelow,    ///< `quantity` < threshold (e.g. {f_z: {below: -8}})
    kAbove,    ///< `quantity` > threshold
    kPathEnd,  ///< {path: end}: s has reached the path's length
    kTime,     ///< {time: T}: T s since the phase started
    kAny,
    kAll,
  };
  Type type = Type::kTime;
  AxisQuantity quantity;            ///< for kBelow/kAbove
  double threshold = 0;             ///< for kBelow/kAbove (the quantity's unit), kTime (s)
  std::vector<Condition> children;  ///< for kAny/kAll, non-empty
};

/// One phase: its own artificial constraints (the task's, overridden per axis), its selection,
/// whether the contact holds in it, and when it ends.
struct Phase {
  std::string name;
  /// False for phases in free space (tare, approach, lift-off): the contact's natural
  /// constraints do not apply and every axis must be motion-controlled.
  bool in_contact = true;
  /// True when the phase follows the path (uses path-speed or ends with {path: end}).
  bool follows_path = false;
  std::array<ArtificialConstraint, kAxisCount> artificial;
  std::array<bool, kAxisCount> overridden{};  ///< which axes the phase wrote itself
  Selection selection;
  Condition until;
  /// Nominal duration (s) when it can be known from the spec ({time:}, {path: end}); else 0.
  double nominal_duration = 0;
};

/// A bound on an error, absolute or relative to the reference: max(`at_least`, `relative` · the
/// largest |reference| among the judged samples). `rms: 0.1` is {at_least 0.1, relative 0};
/// `rms: {relative: 0.02, at_least: 0.05}` is 2 % of |f_z,ref| but never under 0.05 N.
struct ErrorBound {
  double at_least = 0;  ///< the quantity's unit, ≥ 0
  double relative = 0;  ///< fraction of the largest |reference|, ≥ 0 (0: an absolute bound)
  /// The bound for a run whose judged samples have references of largest magnitude `scale`.
  double resolve(double scale) const { return std::max(at_least, relative * scale); }
  bool operator==(const ErrorBound&) const = default;
};

/// `expect:` — a bound on one logged quantity.
struct Expectation {
  std::string quantity;  ///< an axis quantity (v_x … m_z) or one of kExpectableQuantities
  std::optional<ErrorBound> rms;  ///< bound on the rms error (quantity − reference; or the value
                                  ///< itself when it has no reference), the quantity's unit
  std::optional<ErrorBound> max;  ///< bound on the max |error|
  std::string phase;              ///< evaluated in this phase only; empty = the whole run
  double settle = 0;              ///< s, ignored at the start of the phase (or run)
};

/// Quantities other than the twelve axis quantities that `expect:` may name (the hybrid
/// runner logs them): path error (m), contact tilt (rad), contact moments about the base
/// centre (N·m), centre-of-pressure margin (m).
inline constexpr const char* kExpectableQuantities[] = {"path_error", "tilt", "contact_moment",
                                                        "cop_margin"};

struct HybridTask {
  std::string name;
  std::filesystem::path robot_path;  ///< as resolved relative to the task file
  model::RobotModel robot;
  HybridSettings settings;
  TaskFrameSpec task_frame;
  ContactModel contact;
  std::array<NaturalConstraint, kAxisCount> natural;
  /// The task-level artificial constraints (phases start from these).
  std::array<ArtificialConstraint, kAxisCount> artificial;
  /// Selection of the task-level constraints (for Exercise 3: diag(0, 0, 1, 1, 1, 0)).
  Selection selection;
  std::optional<Path> path;  ///< present when the file has `path:`
  /// Where `path:` is written, or the task's top when it has none (for refusals after reading).
  yaml::Mark path_mark;
  SpeedProfile path_speed;  ///< the nominal speed along the path (path-speed references)
  /// At least one. A file without `phases:` gets one phase "main" with the task's constraints,
  /// ending at {path: end} when there is a path, else at sim.duration.
  std::vector<Phase> phases;
  std::vector<Expectation> expect;
  /// `coupling:` — measure the coupling matrix (decoupling test 4) after the run; absent: not.
  std::optional<CouplingRequest> coupling;
  /// `faults:` — faults injected into the run (issue 16), in file order; empty: none.
  std::vector<FaultSpec> faults;
  /// Sum of the phases' nominal durations (s); 0 when any is unknown.
  double nominal_duration = 0;
};

/// Selection from a set of artificial constraints: S_f(i, i) = 1 where the artificial constraint
/// is on the wrench.
Selection selectionOf(const std::array<ArtificialConstraint, kAxisCount>& artificial);

/// Whether a completion condition holds, given the time since the phase started (s), the path
/// progress s (m; `path_end` true when it has reached the end) and the measured twist and
/// wrench in the task frame. Recursive over kAny/kAll; allocation-free, never throws.
bool conditionHolds(const Condition& condition, double phase_time, bool path_end,
                    const Vector6d& twist_task, const Vector6d& wrench_task);

}  // namespace taskframe::task
