#pragma once
/// @file The linear parametrization τ = Y(q, q̇, q̈) a of the dynamics in a minimal set of
/// parameter combinations a (the exam's dynamic coefficients a_1 … a_k; the base parameters of
/// Gautier & Khalil, "Direct calculation of minimum set of inertial parameters of serial robots",
/// IEEE Trans. Robotics and Automation 6(3), 1990).

#include <ginac/ginac.h>

#include <vector>

#include "taskframe/model/robot_model.hpp"
#include "taskframe/symbolic/parameters.hpp"
#include "taskframe/symbolic/variables.hpp"

namespace taskframe::symbolic {

struct LinearParametrization {
  std::vector<GiNaC::realsymbol> names;  ///< a_1 … a_k
  std::vector<GiNaC::ex> coefficients;   ///< a_r in the physical parameters' symbols
  GiNaC::matrix Y;                       ///< n×k regressor, trigonometric form
};

/// τ = Y a for `physical` (symbolic::physicalParameters). The dynamics are linear in the
/// standard parameters π (symbolic::standardParameters): τ = Y_π π. The columns of Y_π are
/// linearly dependent; exact Gaussian elimination over the rationals (on their coefficients in
/// the canonical exponential form) keeps the first independent column of each dependency, link
/// by link from the base: a_r = π_r + Σ_d K_rd π_d for the dependent columns Y_d = Σ_r K_rd Y_r,
/// and parameters with no effect drop out. The grouping is Gautier & Khalil's (later links'
/// masses into earlier links' first moments and inertias), found numerically-exactly rather
/// than by their closed-form rules.
LinearParametrization linearParametrization(const model::RobotModel& model,
                                            const JointVariables& vars, const Parameters& physical);

}  // namespace taskframe::symbolic
