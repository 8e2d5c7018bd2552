#pragma once
/// @file The contact wrench from the wrist sensor (docs/hybrid-control.md, "The law" step 0;
/// docs/control-reference.md): tare, payload compensation by Newton–Euler, low-pass filters.
///
/// The sensor reads the wrench the payload applies to the flange (tool axes, about the tool
/// origin). What the flange does not supply of what the payload's motion and weight demand, the
/// environment does; the estimate is that wrench, as the payload applies it to the environment at
/// o_T, in W. Allocation-free after construction; never throws.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "taskframe/control/gripped_payload.hpp"
#include "taskframe/spatial/types.hpp"

namespace taskframe::control {

using spatial::Vector6d;

/// The payload's pose and motion at one sample, from the arm's q and q̇ (W).
struct PayloadMotion {
  Eigen::Isometry3d T_world_tool = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_payload = Eigen::Isometry3d::Identity();
  Eigen::Vector3d p_world_o = Eigen::Vector3d::Zero();  ///< o_T, m
  Vector6d twist_world_o = Vector6d::Zero();            ///< [v; ω] of the payload at o_T
  Vector6d accel_world_o = Vector6d::Zero();            ///< [a; ω̇] of the payload at o_T
};

/// The time constant τ = 1/(2π f_c) (s) of a first-order low-pass with cut-off f_c (Hz).
double lowPassTimeConstant(double cutoff_hz);
/// First-order low-pass by backward Euler, y += α (x − y): α = dt / (dt + τ).
double lowPassAlpha(double dt, double cutoff_hz);

class WrenchEstimator {
 public:
  /// `gravity` in W (m/s²); the filters' cut-offs (Hz) at the sample period `dt` (s): the
  /// contact wrench's and the disturbance force's own (docs/hybrid-control.md, "Disturbance
  /// compensation").
  WrenchEstimator(const GrippedPayload& payload, const Eigen::Vector3d& gravity, double dt,
                  double wrench_filter_hz, double disturbance_filter_hz);

  /// Clears the filters (the next sample primes them) and takes `sensor` as the last finite
  /// reading. Keeps the bias.
  void reset(const Vector6d& sensor);

  /// Taring: while on, each sample adds (reading − the reading predicted for a free payload) to
  /// an average that endTare() makes the sensor bias.
  void beginTare();
  void endTare();
  bool taring() const { return taring_; }
  const Vector6d& sensorBias() const { return bias_sensor_; }

  /// One sample. A non-finite reading is replaced by the last finite one. `P_untransmitted_world`
  /// projects onto the force directions (W) the contact cannot transmit (its natural constraints
  /// f_i = 0; zero when there is none or out of contact): see contactWrenchWorld.
  void update(const Vector6d& sensor_tool, const PayloadMotion& motion,
              const Eigen::Matrix3d& P_untransmitted_world = Eigen::Matrix3d::Zero());

  /// The last sample's contact wrench at o_T in W ([f; m], payload on environment): unfiltered,
  /// filtered, and through the disturbance filter the force less the modelled one (below).
  const Vector6d& wrenchWorldRaw() const { return wrench_raw_; }
  const Vector6d& wrenchWorld() const { return wrench_filtered_; }
  const Eigen::Vector3d& disturbanceForceWorld() const { return disturbance_force_world_; }
  /// The force (N, W, payload on environment) that a model predicts for the next sample (the
  /// friction of the command just made): the disturbance filter then takes what the model
  /// misses, LPF(f̂ − f_model) (docs/hybrid-control.md, "Friction feed-forward"). Zero after
  /// reset().
  void setModelledForce(const Eigen::Vector3d& force_world) { modelled_force_world_ = force_world; }

  /// The contact wrench at o_T in W for a (tared) reading and the payload's motion: Newton–Euler
  /// on the payload (Siciliano et al., Robotics, 2009, eqs. 7.103–7.104). In the directions
  /// `P_untransmitted_world` projects onto, the contact's force is zero by its natural
  /// constraints, so what the estimate finds there is the model's error in the payload's
  /// inertial force (a mass error times the acceleration): a force at the COM, not at o_T. The
  /// moment about o_T is then taken with that component at its natural value, zero
  /// (docs/hybrid-control.md, "The natural constraints in the estimate"); the force keeps it.
  Vector6d contactWrenchWorld(
      const Vector6d& sensor_tool, const PayloadMotion& motion,
      const Eigen::Matrix3d& P_untransmitted_world = Eigen::Matrix3d::Zero()) const;
  /// The reading of a free payload (no contact) for its motion.
  Vector6d freeSensorReading(const PayloadMotion& motion) const;

  /// δm (kg): the payload's mass as identified (PayloadMassFit) minus the model's. It adds to
  /// the mass that the payload's acceleration demands; the weight's error stays in the tare's
  /// bias, which was taken with the model's mass.
  void setMassCorrection(double delta_mass) { mass_correction_ = delta_mass; }
  /// The payload's COM in W (m), and its acceleration (m/s², W) for the motion.
  Eigen::Vector3d comWorld(const PayloadMotion& motion) const;
  Eigen::Vector3d comAcceleration(const PayloadMotion& motion) const;

 private:
  /// Force and moment about the COM (W) that all but gravity must apply to the payload for its
  /// motion, and the COM's position.
  struct Demand {
    Eigen::Vector3d force, moment_com, p_com;
  };
  Demand demand(const PayloadMotion& motion) const;

  GrippedPayload payload_;
  Eigen::Vector3d gravity_;
  double filter_alpha_;
  double disturbance_alpha_;
  Vector6d sensor_last_finite_ = Vector6d::Zero();
  Vector6d wrench_raw_ = Vector6d::Zero();
  Vector6d wrench_filtered_ = Vector6d::Zero();
  Eigen::Vector3d disturbance_force_world_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d modelled_force_world_ = Eigen::Vector3d::Zero();
  bool filter_primed_ = false;
  Vector6d bias_sensor_ = Vector6d::Zero();
  Vector6d bias_sum_ = Vector6d::Zero();
  long bias_count_ = 0;
  bool taring_ = false;
  double mass_correction_ = 0;  // δm, kg
};

}  // namespace taskframe::control
