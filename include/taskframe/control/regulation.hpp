#pragma once
/// @file Model-based regulation laws of the exam's Exercise 5 (Siciliano et al., Robotics,
/// §8.5 and §8.6): joint-space feedback linearization, PD with gravity cancellation, PD with
/// gravity compensation g(q_d), and Cartesian feedback linearization. The controller reads q and
/// q̇ only; after construction torque() allocates nothing and throws nothing.

#include <Eigen/Core>
#include <Eigen/LU>
#include <string>
#include <vector>

#include "taskframe/control/gain_design.hpp"
#include "taskframe/model/robot_model.hpp"
#include "taskframe/model/workspace.hpp"

namespace taskframe::control {

enum class RegulationLaw {
  kFeedbackLinearization,  ///< u = M(q)(K_P e − K_D q̇) + c(q, q̇) + g(q)
  kPdGravityCancellation,  ///< u = K_P e − K_D q̇ + g(q)
  kPdGravityCompensation,  ///< u = K_P e − K_D q̇ + g(q_d)
  kCartesianFeedbackLinearization,  ///< u = M J⁻¹(a − J̇ q̇) + c + g, a = K_P(p_d − p) − K_D J q̇
};

/// The file's name of a law ("feedback-linearization") and the summary's key
/// ("feedback_linearization").
std::string lawName(RegulationLaw law);
std::string lawKey(RegulationLaw law);

/// How the 1 kHz sample-and-hold of the torque is accounted for.
enum class HoldCompensation {
  kNone,      ///< u_k = law(q_k, q̇_k): the textbook emulation, O(T) away from the design
  kMidpoint,  ///< u_k = law(x̂) with x̂ the state predicted at the middle of the hold interval
};

struct RegulationLawSpec {
  RegulationLaw law = RegulationLaw::kFeedbackLinearization;
  Eigen::VectorXd kp, kd;                  ///< diagonal gains, per joint or per Cartesian axis
  std::vector<SecondOrderDesign> designs;  ///< per axis (feedback-linearizing laws)
  Eigen::VectorXd q_goal;                  ///< rad or m (joint laws)
  Eigen::VectorXd p_goal;                  ///< m, first p_goal.size() tool position coordinates
  double det_min = 1e-3;                   ///< stop when |det J| < det_min (Cartesian law), m^k
  bool cartesian() const { return law == RegulationLaw::kCartesianFeedbackLinearization; }
};

enum class ControlStatus { kOk, kNearSingularity };

/// The Cartesian position used by the Cartesian law: the first m coordinates of the tool origin in
/// the base frame, with its m×n Jacobian rows.
Eigen::VectorXd cartesianPosition(const model::RobotModel& model, model::Workspace& ws,
                                  const Eigen::VectorXd& q, int m);

class RegulationController {
 public:
  /// `control_dt` is the hold period T (s) used by HoldCompensation::kMidpoint.
  RegulationController(const model::RobotModel& model, const RegulationLawSpec& spec,
                       double control_dt, HoldCompensation hold);

  /// The torque to hold over the next control period, from the measured q, q̇. Allocates nothing.
  ControlStatus torque(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, Eigen::VectorXd& tau);

  /// The continuous-time law evaluated at (q, q̇), no hold compensation.
  ControlStatus law(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, Eigen::VectorXd& tau);

  /// |det J| at the last Cartesian evaluation (NaN for the joint laws).
  double lastJacobianDeterminant() const { return last_det_; }

 private:
  const model::RobotModel& model_;
  RegulationLawSpec spec_;
  double dt_;
  HoldCompensation hold_;
  model::Workspace ws_;
  int n_, m_;
  bool has_previous_ = false;
  double last_det_;
  Eigen::VectorXd g_goal_;  // g(q_d) for gravity compensation
  Eigen::VectorXd tau_previous_, q_hat_, qd_hat_, qdd_hat_, a_, e_, p_, pd_, rhs_, qdd_star_,
      n_terms_;
  Eigen::MatrixXd J_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

}  // namespace taskframe::control
