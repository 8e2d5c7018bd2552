#pragma once
/// @file The phase sequencer of a hybrid task: turns the task's phases (tare, guarded approach,
/// slide, lift-off, …) into the controller's per-step AxisCommand, checks the completion
/// conditions on what the controller measured, switches without jumps, and detects contact loss
/// (docs/hybrid-control.md, "Phases").
///
/// Jump-free switching: at a phase start the controller's desired pose is reset to the measured
/// pose and, over the first kBlendTime seconds, every reference is blended from the measured value
/// (twist on motion axes, wrench on force axes) into the phase's own reference with a half-cosine.

#include <string>
#include <vector>

#include "taskframe/control/hybrid_controller.hpp"
#include "taskframe/task/hybrid_task.hpp"

namespace taskframe::control {

/// One phase as it ran: name and times (s).
struct PhaseRecord {
  std::string name;
  double start = 0;
  double end = 0;
};

/// Contact loss: in a phase in contact with f_z force-controlled, the estimated normal force has
/// fallen below kLossFraction of its reference for kLossSteps consecutive steps.
struct ContactLossRule {
  double fraction = 0.3;  ///< of |f_z,ref|
  int steps = 5;          ///< consecutive control steps
};

class HybridPhases {
 public:
  static constexpr double kBlendTime = 0.1;  ///< s

  /// `task` must outlive the sequencer. `dt` is the control period (s).
  HybridPhases(const task::HybridTask& task, double dt, ContactLossRule loss = {});

  /// Before the controller's step at time t: advances phases whose condition holds on the
  /// controller's last state and returns this step's command. Allocation-free except when a phase
  /// switches (one record).
  const AxisCommand& update(double t, HybridController& controller);

  bool finished() const { return finished_; }
  /// True after a contact loss: the arm holds its pose (all axes motion, zero twist).
  bool holding() const { return holding_; }
  double contactLostAt() const { return lost_at_; }
  int phaseIndex() const { return index_; }
  /// Name of the current phase ("hold" after a contact loss, "done" after the last).
  const std::string& phaseName() const;
  const std::vector<PhaseRecord>& timeline() const { return timeline_; }
  /// Seconds since the current phase started.
  double phaseTime(double t) const { return t - phase_start_; }
  /// Adds `delta` to the reference of `axis` (0..5, x y z rx ry rz of T) in every phase in
  /// contact from now on (the decoupling tests' reference steps).
  void setReferenceOffset(int axis, double delta) { offset_[axis] = delta; }
  /// Asks for the safe hold of a contact loss at the next update (a fault detected outside the
  /// sequencer: FaultMonitor). contactLostAt() stays < 0. Ignored once finished or holding.
  void requestHold() { hold_requested_ = true; }
  /// Ends the timeline at time t (call once when the run stops).
  void close(double t);

 private:
  void enter(int index, double t, HybridController& controller);
  bool holds(const task::Condition& c, double tp, const ControllerState& state) const;
  /// The safe hold: every axis motion-controlled at rest at the measured pose.
  const AxisCommand& enterHold(double t, HybridController& controller);

  const task::HybridTask& task_;
  double dt_;
  ContactLossRule loss_;
  int index_ = -1;
  double phase_start_ = 0;
  bool finished_ = false;
  bool holding_ = false;
  bool hold_requested_ = false;
  double lost_at_ = -1;
  int low_force_steps_ = 0;
  double s_start_ = 0;
  double s_ref_ = 0;
  Vector6d twist_start_ = Vector6d::Zero();
  Vector6d wrench_start_ = Vector6d::Zero();
  Vector6d ref0_ = Vector6d::Zero();
  Vector6d offset_ = Vector6d::Zero();
  AxisCommand command_;
  /// The translational axes whose natural constraint (of the contact model) is f_i = 0.
  std::array<bool, 3> untransmitted_force_{};
  bool plane_contact_ = false;  ///< a face or a point on a plane (AxisCommand::on_plane)
  /// The decoupled torque law: a touch's force reference ramps up from the measured wrench
  /// clamped between 0 and the reference (enter()).
  bool clamp_touch_ = false;
  /// The contact's Coulomb coefficient on a plane contact, else 0 (AxisCommand::friction).
  double plane_friction_ = 0;
  /// The face's radius (m) on a face-on-plane contact, else 0 (AxisCommand::support_radius).
  double support_radius_ = 0;
  std::vector<PhaseRecord> timeline_;
  std::string hold_name_ = "hold", done_name_ = "done";
};

}  // namespace taskframe::control
