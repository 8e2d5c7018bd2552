#pragma once
/// @file The inertial parameters of a symbolic model: the file's numbers (exact), or symbols.

#include <ginac/ginac.h>

#include <vector>

#include "taskframe/model/robot_model.hpp"

namespace taskframe::symbolic {

/// What the dynamics of one link are linear in (the standard parameters of Khalil & Dombre,
/// *Modeling, Identification and Control of Robots*, 2002): mass, first moment m c about the
/// joint-frame origin, and the inertia tensor about that origin, all in the link's joint frame.
struct LinkInertials {
  GiNaC::ex mass;              ///< kg
  GiNaC::matrix first_moment;  ///< 3×1, kg·m
  GiNaC::matrix inertia;       ///< 3×3, kg·m², about the joint-frame origin
};

/// The inertials of every link, and the free symbols they are written in.
struct Parameters {
  std::vector<LinkInertials> links;
  std::vector<GiNaC::realsymbol> symbols;  ///< the free parameters, link by link; empty for numbers
  /// Each symbol → what it stands for: the file's exact number (physical parameters) or an
  /// expression in the physical symbols (standard parameters).
  GiNaC::exmap values;
};

/// The file's numbers, exact (symbolic::exactNumber of each).
Parameters fileParameters(const model::RobotModel& model);

/// Link k's mass m_k, centre of mass d_ck (one symbol when it lies on an axis of the file's link
/// frame, else d_ck,x, d_ck,y, d_ck,z) and inertia about it I_k,xx … I_k,zz (symmetric), in the
/// file's link frame (the DH frame of a `dh:` row). Parameters that the file gives as zero stay
/// zero: they are structure (a point mass, a centre of mass on the link axis), not unknowns.
Parameters physicalParameters(const model::RobotModel& model);

/// The standard parameters m_k, MX_k, MY_k, MZ_k, XX_k, XY_k, XZ_k, YY_k, YZ_k, ZZ_k (first
/// moment and inertia about the joint-frame origin, Khalil & Dombre 2002), one symbol for each
/// entry of `physical` that is not zero; `values` maps each to its expression in `physical`'s
/// symbols (the parallel-axis theorem for the inertia).
Parameters standardParameters(const Parameters& physical);

}  // namespace taskframe::symbolic
