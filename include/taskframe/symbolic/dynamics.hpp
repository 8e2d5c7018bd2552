#pragma once
/// @file Closed forms of M(q), C(q, q̇), c(q, q̇) and g(q) (Siciliano et al., *Robotics*, 2009,
/// §7.1–7.2: the Lagrange formulation), in the robot's generalized coordinates. The `…Laurent`
/// functions work in the exponential form of symbolic/variables.hpp (exact, canonical after
/// expansion); `symbolicDynamics` returns the readable trigonometric form.
///
/// Cost: the inertia matrix is O(n³) symbolic products whose size grows with the number of joints
/// (bench/symbolic_bench.cpp); the Christoffel symbols add n² derivatives and n³ sums.

#include <ginac/ginac.h>

#include "taskframe/model/robot_model.hpp"
#include "taskframe/symbolic/parameters.hpp"
#include "taskframe/symbolic/variables.hpp"

namespace taskframe::symbolic {

/// M(q) from the kinetic energy of every link, T = ½ q̇ᵀ M q̇ (Siciliano et al. eq. 7.32), with the
/// link's inertia taken about its joint-frame origin so that M is linear in the parameters.
GiNaC::matrix inertiaMatrixLaurent(const model::RobotModel& model, const JointVariables& vars,
                                   const Parameters& params);

/// C(q, q̇) with c = C q̇ from the Christoffel symbols of M:
/// C_ij = Σ_k ½ (∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i) q̇_k (Siciliano et al. eqs. 7.44–7.45).
GiNaC::matrix christoffelMatrixLaurent(const JointVariables& vars, const GiNaC::matrix& M);

/// g(q) = (∂U/∂q)ᵀ with U = −Σ_k g0ᵀ (m_k o_k + R_k h_k) (Siciliano et al. §7.1.3, §7.2).
GiNaC::matrix gravityLaurent(const model::RobotModel& model, const JointVariables& vars,
                             const Parameters& params);

/// τ = M(q) q̈ + C(q, q̇) q̇ + g(q) in the exponential form, from M, C and g above.
GiNaC::matrix inverseDynamicsLaurent(const JointVariables& vars, const GiNaC::matrix& M,
                                     const GiNaC::matrix& C, const GiNaC::matrix& g);

/// The closed forms, in the trigonometric form (symbolic::toTrig).
struct SymbolicDynamics {
  GiNaC::matrix M;  ///< n×n
  GiNaC::matrix c;  ///< n×1, c(q, q̇) = C(q, q̇) q̇
  GiNaC::matrix g;  ///< n×1
};

/// M, c and g of `model` with the inertials `params`.
SymbolicDynamics symbolicDynamics(const model::RobotModel& model, const JointVariables& vars,
                                  const Parameters& params);

/// The trigonometric form of every entry of a Laurent-form matrix.
GiNaC::matrix toTrig(const JointVariables& vars, const GiNaC::matrix& m);

}  // namespace taskframe::symbolic
