#pragma once
/// @file The joint variables of a symbolic model and the exact trigonometric form the symbolic
/// dynamics compute in. Library target taskframe_symbolic (GiNaC); the core knows nothing of it.
///
/// Every revolute coordinate q_j enters only through z_j = e^{i q_j}: cos θ = (w + 1/w)/2 and
/// sin θ = (w − 1/w)/(2i) with w = e^{iθ} a product of powers of the z_j (θ = A q, A integer).
/// A trigonometric polynomial is then a Laurent polynomial in the z_j, and `expand` brings it to a
/// canonical form: every identity such as cos²q + sin²q = 1 or the sum formulas holds by
/// expansion alone. `toTrig` turns the result back into Σ A_α cos(α·q) + B_α sin(α·q).

#include <ginac/ginac.h>

#include <vector>

#include "taskframe/model/robot_model.hpp"

namespace taskframe::symbolic {

/// The symbols of an n-dof model: q_j, q̇_j (named dq_j), q̈_j (ddq_j), and z_j = e^{i q_j} for
/// the revolute coordinates (internal; never in an output).
struct JointVariables {
  std::vector<GiNaC::realsymbol> q, qd, qdd;
  std::vector<GiNaC::symbol> z;  ///< z_j for revolute j; unused for prismatic j
  std::vector<bool> revolute;    ///< per generalized coordinate q_j
  Eigen::MatrixXi theta_from_q;  ///< θ = A q, A integer
};

/// The variables of `model`; throws std::invalid_argument when θ = A q has a non-integer A
/// (the exponential form needs integer multiples of the q_j).
JointVariables jointVariables(const model::RobotModel& model);

/// cos θ_i and sin θ_i of the model's joint variable θ_i = Σ_j A_ij q_j, as Laurent
/// polynomials in the z_j (i a revolute joint).
GiNaC::ex cosTheta(const JointVariables& vars, int i);
GiNaC::ex sinTheta(const JointVariables& vars, int i);
/// θ_i for a prismatic joint i (a linear form in the prismatic q_j).
GiNaC::ex prismaticTheta(const JointVariables& vars, int i);

/// ∂e/∂q_j of a Laurent form: i z_j ∂e/∂z_j for revolute q_j, ∂e/∂q_j for prismatic q_j.
GiNaC::ex diffQ(const JointVariables& vars, const GiNaC::ex& e, int j);

/// The real trigonometric form Σ_α A_α cos(α·q) + B_α sin(α·q) of a Laurent form `e`
/// (α integer, its last non-zero entry positive; A_α, B_α factored). Throws std::logic_error
/// when `e` is not real (an imaginary part left means a bug upstream).
GiNaC::ex toTrig(const JointVariables& vars, const GiNaC::ex& e);

/// The exact number a file's double stands for: the simplest fraction within
/// 1e-14 · max(1, |x|) of x (0.1625 → 13/80, 0.16666666666666666 → 1/6, and the 6.1e-17 that
/// cos(π/2) leaves in a DH rotation → 0). Throws std::invalid_argument for non-finite x.
GiNaC::numeric exactNumber(double x);

/// Substitutes `values` into `e`, evaluates numerically and returns the real result; throws
/// std::invalid_argument when something is left unevaluated.
double evaluate(const GiNaC::ex& e, const GiNaC::exmap& values);

/// {q_j → q[j], q̇_j → qd[j], q̈_j → qdd[j]} (shorter vectors leave those symbols out).
GiNaC::exmap stateValues(const JointVariables& vars, const Eigen::VectorXd& q,
                         const Eigen::VectorXd& qd = {}, const Eigen::VectorXd& qdd = {});

}  // namespace taskframe::symbolic
