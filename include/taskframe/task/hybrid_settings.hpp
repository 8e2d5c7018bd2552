#pragma once
/// @file The `scene:`, `controller:`, `sensor:` and `sim:` sections of a `kind: hybrid` task
/// (docs/design.md, "Task files"; issue 4). Plain validated structs, read by readHybridSettings.
///
/// Ownership: the spec engineer wrote this file and src/task/hybrid_settings_reader.{hpp,cpp}; the
/// hybrid engineer (issue 4) may add fields and keys here and in that reader. When you add a
/// key: add the field with its default and unit here, read and validate it in the reader (add it
/// to the section's expectKeys list), add it to schema/hybrid.schema.json and to
/// docs/task-language.md. A new top-level section (e.g. fault injection or the coupling test)
/// goes into kHybridSettingsSections below and is read in readHybridSettings: readHybridTask
/// accepts exactly those sections next to its own keys.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <numbers>
#include <optional>

namespace taskframe::task {

using Vector6d = Eigen::Matrix<double, 6, 1>;

/// `scene:` — the world the payload is in.
struct SceneSettings {
  struct Plane {
    double height = 0.0;    ///< m, world z of the plane's point (a horizontal plane's top face)
    double friction = 0.0;  ///< Coulomb coefficient, ≥ 0
    /// N/m, > 0: the contact's normal stiffness (the payload's whole base on the plane; Bullet's
    /// contact stiffness, shared by the base ring's points). Unset: rigid.
    std::optional<double> stiffness;
    double damping = 0.0;  ///< N·s/m, ≥ 0: the contact's normal damping (with `stiffness`)
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< unit, world: out of the top face
    Eigen::Vector3d point = Eigen::Vector3d::Zero();    ///< m, world: on the top face
    /// The plane frame P: origin `point`, z the normal, x the world's x made perpendicular to it
    /// (its y when the normal is along x). A path's coordinates are P's x and y.
    Eigen::Isometry3d pose() const {
      const Eigen::Vector3d z = normal.normalized();
      Eigen::Vector3d x = Eigen::Vector3d::UnitX() - z.x() * z;
      if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitY() - z.y() * z;
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear().col(0) = x.normalized();
      T.linear().col(2) = z;
      T.linear().col(1) = z.cross(T.linear().col(0));
      T.translation() = point;
      return T;
    }
  };
  struct Payload {
    enum class Shape {
      kCylinder,  ///< a solid cylinder, axis along the payload frame's z (a face, a peg, a handle)
      kSphere,    ///< a solid sphere (a stylus tip: point-on-plane)
    };
    Shape shape = Shape::kCylinder;
    double radius = 0.04;  ///< m, cylinder or sphere radius
    double height = 0.12;  ///< m, cylinder height (axis along the payload frame's z)
    double mass = 0.8;     ///< kg, > 0
    /// Payload frame in the tool frame. The payload frame's origin is the cylinder's centre,
    /// its z axis the cylinder axis; the base face is at z = −height/2, so the task origin
    /// `payload-base-center` is T_tool_payload · (0, 0, −height/2).
    Eigen::Isometry3d T_tool_payload = Eigen::Isometry3d::Identity();
    /// The payload's lowest point along −z of its frame (m, payload frame): the base face's
    /// centre (0, 0, −height/2) of a cylinder, the pole (0, 0, −radius) of a sphere.
    Eigen::Vector3d basePoint() const {
      return Eigen::Vector3d(0, 0, shape == Shape::kSphere ? -radius : -0.5 * height);
    }
    /// `grasp: top-face`: the flange at the centre of the payload's top (a cylinder's top face,
    /// a sphere's top point), the tool's z pointing into the payload, so the payload's z (and
    /// its base) point away from the flange: T_tool_payload = (R_x(π), (0, 0, top)).
    Eigen::Isometry3d topFaceGrasp() const {
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
      T.translation() = -basePoint();
      return T;
    }
  };
  /// The payload's base as the plant sees it: a ring of small spheres at the rim, which gives a
  /// persistent full-face contact (docs/bullet-notes.md, "Contact wrench").
  struct BaseRing {
    int spheres = 8;               ///< ≥ 3
    double sphere_radius = 0.002;  ///< m, > 0 and < the payload radius
  };
  /// `scene.hole` (contact peg-in-hole): a static block with a round hole. The payload is the
  /// peg; it starts `misalignment` off the axis, just above the mouth.
  struct Hole {
    Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< m, world: centre of the mouth
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   ///< unit, world: out of the hole
    double radius = 0;   ///< m, ≥ the payload radius: the clearance, or (equal) a fitted pair
    double depth = 0;    ///< m, > 0, mouth to floor
    double chamfer = 0;  ///< m, ≥ 0: a 45° chamfer widening the mouth to radius + chamfer
    Eigen::Vector2d misalignment = Eigen::Vector2d::Zero();  ///< m, the peg's start offset
                                                             ///< from the axis (task x, y)
    /// A hole of the peg's radius: a fitted pair, no clearance (docs/task-language.md).
    bool fits(double peg_radius) const { return !(radius > peg_radius); }
  };
  /// `scene.crank` (contact revolute-crank): a crank on a revolute joint. The payload is its
  /// handle, welded to the crank arm; the arm turns about `axis` through `center`.
  struct Crank {
    Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< m, world: a point of the axle
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   ///< unit, world
    double radius = 0;           ///< m, > 0: axle to the handle's axis (start: along task x)
    double friction_torque = 0;  ///< N·m, ≥ 0: Coulomb friction of the axle
  };
  Plane plane;
  Payload payload;
  BaseRing base_ring;
  std::optional<Hole> hole;
  std::optional<Crank> crank;
  /// Bullet's constraint solver (projected Gauss–Seidel) iterations per step: the plant's
  /// contact fidelity. 10 keeps the main task 20× faster than real time; the decoupling
  /// measurements need about 100 for a rigid contact (docs/hybrid-control.md, "Plant fidelity").
  int solver_iterations = 10;
  /// Bullet's contact error reduction (its m_erp2): the fraction of a contact's penetration the
  /// solver corrects per step, in (0, 1]. Bullet's 0.2 leaves a light payload pressed hard on a
  /// face with a steady penetration pattern, a tilt that falls with the iterations; 0.8 removes
  /// it at no cost (docs/hybrid-control.md, "Plant fidelity"). The envelope campaigns use 0.8.
  double contact_erp = 0.2;
  /// Viscous friction in the plant's joints (N·m·s/rad per joint, τ_friction = −b q̇): a plant
  /// effect the controller's model does not have (issue 13's model errors). Empty = none.
  Eigen::VectorXd joint_friction;
};

/// `controller:` — gains of the hybrid law (docs/control-reference.md). Axis order [x y z rx ry
/// rz], task frame.
/// The joints a hybrid task's arm may have: 6 (J_o square) up to this (redundant arms; the
/// controller's joint-space types have it as their compile-time maximum, control::kMaxJoints).
inline constexpr int kMinHybridJoints = 6;
inline constexpr int kMaxHybridJoints = 7;

struct ControllerSettings {
  enum class Law {
    kDecoupled,  ///< dynamically decoupled (inverse dynamics in the task frame),
                 ///< docs/control-reference.md 1–4
    /// Jacobian-transpose PD with gravity compensation (Takegaki & Arimoto 1981), no decoupling:
    /// τ = J_oᵀ A (S_v Λ₀ a_T + S_f F*) + g(q), Λ₀ the diagonal task inertia at the start.
    kJacobianTranspose,
    /// Cartesian impedance on all axes with the force reference fed forward on the force axes,
    /// τ = J_oᵀ A (Λ₀ a_T + S_f F_d) + n (docs/hybrid-control.md, "The impedance law").
    kImpedance,
    /// Velocity-resolved hybrid control (interface `velocity` only): motion axes V_d + K_p e,
    /// force axes the admittance K_f (F_d − F̂) (docs/hybrid-control.md, "The velocity interface").
    kAdmittance,
  };
  Law law = Law::kDecoupled;
  /// What the controller commands: joint torques (the arm under torque control) or joint
  /// velocities (a position/velocity-controlled arm such as the UR5e, at `rate`).
  enum class Interface { kTorque, kVelocity };
  Interface interface = Interface::kTorque;
  /// The decoupled law on the torque interface: the law the derived force gains and a touch's
  /// clamped blend are for (readHybridTask, HybridPhases).
  bool decoupledTorque() const { return law == Law::kDecoupled && interface == Interface::kTorque; }
  /// Hz, the controller's rate: it runs every (1 / (rate·dt))-th physics step and its command is
  /// held in between. Unset: every step (1/dt).
  std::optional<double> rate;
  /// Whole control periods between a velocity command and the servo acting on it (0..10).
  int servo_delay = 1;
  static constexpr int kMaxServoDelay = 10;
  /// The velocity interface's gains (docs/hybrid-control.md, "The velocity interface").
  struct Admittance {
    /// Motion axes: V = V_d + K_p e + K_i ∫ e dt (1/s, 1/s²).
    Vector6d motion_kp = Vector6d::Constant(20.0);
    Vector6d motion_ki = Vector6d::Zero();
    /// Force axes: V = K_f (F_d − F̂) + K_fi ∫ (F_d − F̂) dt, m/(N·s) and rad/(N·m·s) (and per s
    /// for K_fi). Unset: derived from the contact stiffness for `loop_gain`.
    std::optional<Vector6d> kf;
    /// Unset: K_f ω_i with ω_i = min(ω_m, ω_f / 4), ω_f = K_f k the loop's crossover (rad/s)
    /// and ω_m = kMotionBandwidth: the PI's zero a factor 4 below the crossover.
    std::optional<Vector6d> kfi;
    /// The dimensionless loop gain g = K_f k T that K_f is derived for when not given
    /// (stability needs g below g_c(servo delay); docs/hybrid-control.md). Unset:
    /// g_c(servo_delay) / kGainMargin, 0.4 with one period of delay.
    std::optional<double> loop_gain;
    static constexpr double kGainMargin = 2.5;
    /// N/m: the contact stiffness K_f is derived from on a rigid plane (no
    /// `scene.plane.stiffness`): the plant's measured effective stiffness (docs/hybrid-control.md).
    double rigid_stiffness = 5e6;
    /// The inertial bound K_f,i ≤ inertial_margin · dt / m_i (m_i the payload's mass or moment
    /// of inertia about o_T): a velocity step Δv that the servo makes within a physics step dt
    /// shows in the wrist sensor as m Δv / dt, a feed-through loop of gain K_f m / dt.
    double inertial_margin = 0.5;
    /// Acceleration bound per task axis on the commanded twist V* (m/s², rad/s²): per control
    /// period T, |V*_i(k) − V*_i(k−1)| ≤ a_i T, each axis clamped on its own (the axes stay
    /// decoupled). 0 on an axis: none. Unset: none (docs/hybrid-control.md, "Limits").
    std::optional<Vector6d> max_acceleration;
  };
  Admittance admittance;
  /// Motion axes' PID, a_T = V̇_d + K_d ė + K_p e + K_i ∫ e dt. Defaults: the closed loop
  /// ë + K_d ė + K_p e + K_i ∫ e = 0 with a triple pole at −ω_m, (s + ω_m)³, ω_m = kMotionBandwidth
  /// (docs/hybrid-control.md, "Default gains").
  static constexpr double kMotionBandwidth = 25.0;                                   ///< rad/s
  Vector6d motion_kp = Vector6d::Constant(3 * kMotionBandwidth * kMotionBandwidth);  ///< 1/s²
  Vector6d motion_kd = Vector6d::Constant(3 * kMotionBandwidth);                     ///< 1/s
  /// 1/s³. The integral is kept across phase switches, so what it holds — a model error: a
  /// heavier payload's weight — does not drop when the desired pose restarts
  /// (docs/hybrid-control.md, "Integral action on the motion axes"). When a file gives K_p or
  /// K_d but not K_i, K_i = 0.
  Vector6d motion_ki = Vector6d::Constant(kMotionBandwidth * kMotionBandwidth * kMotionBandwidth);
  /// Dimensionless, on force axes. On the moments of a face on a plane it acts only while the
  /// base is on its rim (rim_fraction), and where the file gives none the decoupled law has none
  /// there (readHybridTask; docs/hybrid-control.md, "Default gains").
  Vector6d force_kp = Vector6d::Constant(0.5);
  /// 1/s, on force axes. Where the file gives none, the normal force of a rigid plane contact
  /// (the decoupled torque law) gets rigidContactForceIntegral instead (readHybridTask).
  Vector6d force_ki = Vector6d::Constant(20.0);
  /// 1/s, on force axes: a_T = −K_vf V_T there (Khatib 1987, §5: the force-controlled
  /// directions get velocity damping), zero on a rigid contact, it damps a payload that rocks on
  /// its rim or a compliant contact. Defaults (docs/hybrid-control.md, "Default gains"): on the
  /// rotations the motion axes' K_d = 3 ω_m, but on a plane contact with the decoupled torque
  /// law forceRotationDamping of the loop's period where the file gives none (readHybridTask);
  /// on the translations 40/s (more slows the arm through a lost grip, which is how a slip is
  /// detected).
  static constexpr double kForceTranslationDamping = 40.0;  ///< 1/s
  Vector6d force_kd =
      (Vector6d() << kForceTranslationDamping, kForceTranslationDamping, kForceTranslationDamping,
       3 * kMotionBandwidth, 3 * kMotionBandwidth, 3 * kMotionBandwidth)
          .finished();
  /// |∫ (F_d − F̂) dt| is clamped to this (N·s, N·m·s), per axis: the anti-windup limit.
  Vector6d force_windup = Vector6d::Constant(2.0);
  /// On a face on a plane the moments' proportional term acts only while the estimate puts the
  /// centre of pressure beyond this fraction of the face's radius: a moment command must stay
  /// inside what the support holds (|m| ≤ |f_z| r), and while the base is flat the term only
  /// turns the estimate's fast content (impacts, noise, its filter's lag) into commanded moment;
  /// on the rim its answer to the rim's moment tips the base back flat (docs/hybrid-control.md,
  /// "Default gains"). The law's constant, not a file key; 0 gives the term everywhere.
  double rim_fraction = 0.7;
  /// On a face on a plane the moment integrals hold while the base turns back from its rim
  /// (control::turningBackFromRim): there the estimate's moment is the rim's reaction, not a
  /// model error, and what the integral gathers against it while the base turns back is a moment
  /// that tips the base onto the opposite rim when it lands (conditional integration;
  /// docs/hybrid-control.md, "Default gains"). The law's constant, not a file key.
  bool hold_moments_turning_back = true;
  double force_filter_hz = 50.0;  ///< cutoff of the first-order low-pass on the estimated wrench
  double dls_damping = 0.01;      ///< λ of damped least squares near singularities
  /// `controller.posture`: the posture task of a 7-joint arm in the null space of the task,
  /// q̈₀ = K_p (q_rest − q) − K_d q̇ (per joint; q_rest the mid-range of each joint's limits),
  /// projected by I − J̄ J_o (docs/hybrid-control.md, "Redundant arms (7 dof)"). Defaults: a
  /// critically damped double pole at −10 rad/s, K_p = 100 1/s², K_d = 20 1/s.
  struct Posture {
    double kp = 100.0;  ///< 1/s²
    double kd = 20.0;   ///< 1/s
  };
  Posture posture;
  /// In a phase in contact, the force measured on the translational motion axes (zero by the
  /// natural constraints) is a disturbance: the decoupled law cancels it, τ += J_oᵀ A S_v F̂
  /// (docs/hybrid-control.md, "Disturbance compensation"). Off by default: it feeds the
  /// sensor's noise into the motion axes.
  bool disturbance_compensation = false;
  /// Cutoff (Hz) of the first-order low-pass on the force that disturbance_compensation cancels.
  double disturbance_filter_hz = 20.0;
  /// `controller.joint_observer_hz`: cut-off (Hz) of the joint disturbance observer, whose
  /// estimate of what the arm's model misses (unmodelled joint friction, link mass errors) the
  /// decoupled law cancels on the joints heavy enough for it (control::observerCancelsJoint;
  /// docs/hybrid-control.md, "The joint disturbance observer"). 0 turns it off.
  double joint_observer_hz = 2.5;
  /// The joint disturbance observer runs: the decoupled law (torque interface) with a cut-off.
  bool jointObserverOn() const { return law == Law::kDecoupled && joint_observer_hz > 0; }
  /// On a plane contact with friction (`contact.friction` μ > 0): the decoupled law feeds the
  /// Coulomb friction of the sliding base forward, from the commanded normal force and centre of
  /// pressure (docs/hybrid-control.md, "Friction feed-forward"); with disturbance_compensation
  /// the measurement's filter then acts on what the model misses only.
  bool friction_feedforward = true;
  /// `controller.model.payload`: the payload as the controller's model has it, when it differs
  /// from the plant's `scene.payload` (robustness tests). Unset fields follow scene.payload.
  /// Each property is given either as a value or relative to the plant's (a campaign draws the
  /// relative form: the model error then stays a model error whatever the plant's payload).
  struct ModelPayload {
    std::optional<double> mass;                 ///< kg, > 0
    std::optional<double> mass_scale;           ///< the plant's mass times this (> 0)
    std::optional<Eigen::Vector3d> com;         ///< m, payload frame (default: the centre)
    std::optional<Eigen::Vector3d> com_offset;  ///< m, payload frame, added to the plant's COM
    std::optional<Eigen::Vector3d> inertia;  ///< kg·m², principal moments about the COM, payload
                                             ///< axes (default: the solid cylinder of `mass`)
    std::optional<double> inertia_scale;     ///< the plant's principal moments times this (> 0)
  };
  ModelPayload model_payload;
  /// `controller.model.link_mass_scale`: the controller's link masses as factors of the robot
  /// file's, one per joint's body (inertias scale with them, centres of mass stay; > 0). Empty:
  /// the file's masses. The plant keeps the file's (issue 13's model errors).
  Eigen::VectorXd model_link_mass_scale;
};

/// `sensor:` — the wrist force/torque sensor model.
struct SensorSettings {
  Vector6d bias = Vector6d::Zero();  ///< [N; N·m] added to every reading, sensor frame
  double noise_force_sd = 0.0;       ///< N, white Gaussian per force component
  double noise_torque_sd = 0.0;      ///< N·m, per torque component
  double filter_hz = 0.0;            ///< first-order low-pass cutoff inside the sensor; 0 = none
  static constexpr int kMaxDelaySteps = 10;
  /// Whole sampling periods between the wrench and its reading (a transport delay), 0..10.
  int delay_steps = 0;
  /// `sampling`: what a reading at the controller's tick is. kInstant (`instant`): the wrench at
  /// that instant. kPeriodMean (`period-mean`): the mean of the wrench over the controller's
  /// period (a sensor that samples faster than it reports and averages, a boxcar anti-aliasing
  /// filter); the same as kInstant when the controller runs every physics step.
  enum class Sampling { kInstant, kPeriodMean };
  Sampling sampling = Sampling::kInstant;
};

/// `sim:` — the simulation run.
struct SimSettings {
  double dt = 0.001;      ///< s, > 0
  double duration = 8.0;  ///< s, > 0; the run stops at the end of the last phase or here
};

struct HybridSettings {
  SceneSettings scene;
  ControllerSettings controller;
  SensorSettings sensor;
  SimSettings sim;
};

/// The force loop's K_I (1/s) along a direction in which the contact is rigid, the normal of a
/// rigid plane: with the decoupled law the contact wrench follows the command in the same step
/// (F = F* + δ), so the loop F* = F_d + K_P e + K_I ∫ e sees F only through the estimate's
/// first-order filter (cut-off `filter_hz`) and a delay of two control periods `dt` (the
/// sensor's sample and the command's hold). K_I = √(1 − K_P²) ω_c puts the PI's crossover at
/// ω_c, where the PI's own phase is −acos(K_P); ω_c is where the filter and the delay cost 30°,
/// atan(ω_c / (2π f_c)) + 2 dt ω_c = π/6, which leaves a phase margin of 60° + asin(K_P) (90° at
/// K_P = 0.5). docs/hybrid-control.md, "Default gains". Requires 0 ≤ kp < 1.
double rigidContactForceIntegral(double kp, double filter_hz, double dt);

/// The damping K_vf (1/s) of a rotation under force control with the decoupled torque law, a
/// base rocking on its rim: there the law makes the rotation a free double integrator,
/// ω̇ = −K_vf ω, a loop that reads q̇ and acts through a command held for the period `dt`. With
/// one more period of delay (a servo's or a velocity filter's), ω(k+1) = ω(k) − K_vf dt ω(k−1),
/// z² − z + K_vf dt = 0 has real roots up to K_vf dt = 1/4: the fastest decay that does not
/// oscillate, K_vf = 1 / (4 dt). A model with twice the plant's inertia about the axis (the
/// plant's rotation then twice as fast as commanded) rings but decays (|z| = 0.71).
/// docs/hybrid-control.md, "Default gains". Requires dt > 0.
double forceRotationDamping(double dt);

/// The top-level keys of a hybrid task that readHybridSettings reads.
inline constexpr const char* kHybridSettingsSections[] = {"scene", "controller", "sensor", "sim"};

}  // namespace taskframe::task
