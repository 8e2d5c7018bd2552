#include "taskframe/symbolic/dynamics.hpp"

#include "exact.hpp"

namespace taskframe::symbolic {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

matrix expanded(const matrix& m) {
  matrix out(m.rows(), m.cols());
  for (unsigned r = 0; r < m.rows(); ++r) {
    for (unsigned c = 0; c < m.cols(); ++c) out(r, c) = m(r, c).expand();
  }
  return out;
}

matrix cross(const matrix& a, const matrix& b) {
  matrix out(3, 1);
  out(0, 0) = a(1, 0) * b(2, 0) - a(2, 0) * b(1, 0);
  out(1, 0) = a(2, 0) * b(0, 0) - a(0, 0) * b(2, 0);
  out(2, 0) = a(0, 0) * b(1, 0) - a(1, 0) * b(0, 0);
  return expanded(out);
}

ex dot(const matrix& a, const matrix& b) {
  return (a(0, 0) * b(0, 0) + a(1, 0) * b(1, 0) + a(2, 0) * b(2, 0)).expand();
}

/// A joint frame in its parent: rotation R and origin t.
struct Frame {
  matrix R{3, 3};
  matrix t{3, 1};
};

/// Body i's joint frame in its parent's: T_parent_joint · (rotation about / translation along
/// the axis by θ_i), as in kinematics::forwardKinematics.
Frame parentFromBody(const model::RobotModel& model, const JointVariables& vars, int i) {
  const model::Body& body = model.bodies[i];
  const matrix R0 = exactMatrix(body.T_parent_joint.linear());
  const matrix t0 = exactVector(body.T_parent_joint.translation());
  const matrix a = exactVector(body.axis);
  Frame frame;
  if (body.type == model::JointType::kRevolute) {
    // Rodrigues: R = c 1 + s [a]× + (1 − c) a aᵀ (Murray–Li–Sastry, eq. 2.14).
    const ex c = cosTheta(vars, i), s = sinTheta(vars, i);
    matrix rotation(3, 3);
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < 3; ++k)
        rotation(r, k) = (1 - c) * a(r, 0) * a(k, 0) + (r == k ? c : ex(0));
    }
    rotation(0, 1) -= s * a(2, 0);
    rotation(1, 0) += s * a(2, 0);
    rotation(0, 2) += s * a(1, 0);
    rotation(2, 0) -= s * a(1, 0);
    rotation(1, 2) -= s * a(0, 0);
    rotation(2, 1) += s * a(0, 0);
    frame.R = expanded(R0.mul(rotation));
    frame.t = t0;
  } else {
    frame.R = R0;
    frame.t = expanded(t0.add(R0.mul(a).mul_scalar(prismaticTheta(vars, i))));
  }
  return frame;
}

matrix integerMatrix(const Eigen::MatrixXi& A) {
  matrix out(A.rows(), A.cols());
  for (int r = 0; r < A.rows(); ++r) {
    for (int c = 0; c < A.cols(); ++c) out(r, c) = A(r, c);
  }
  return out;
}

}  // namespace

matrix inertiaMatrixLaurent(const model::RobotModel& model, const JointVariables& vars,
                            const Parameters& params) {
  const int n = model.dof();
  std::vector<Frame> frames;
  for (int i = 0; i < n; ++i) frames.push_back(parentFromBody(model, vars, i));

  matrix M_theta(n, n);
  std::vector<matrix> JP(n, matrix(3, 1)), JO(n, matrix(3, 1));
  for (int k = 0; k < n; ++k) {
    // Columns of link k's Jacobians in its own frame (so that no angle before the first joint
    // that moves it appears): the velocity of its origin and its angular velocity per θ̇_j.
    matrix R_jk = GiNaC::ex_to<matrix>(GiNaC::unit_matrix(3));  // frame k in frame j
    matrix p_jk(3, 1);  // origin of k from origin of j, in frame j
    for (int j = k; j >= 0; --j) {
      if (j < k) {
        p_jk = expanded(frames[j + 1].R.mul(p_jk).add(frames[j + 1].t));
        R_jk = expanded(frames[j + 1].R.mul(R_jk));
      }
      const matrix a = exactVector(model.bodies[j].axis);
      const matrix R_kj = R_jk.transpose();
      if (model.bodies[j].type == model::JointType::kRevolute) {
        JO[j] = expanded(R_kj.mul(a));
        JP[j] = expanded(R_kj.mul(cross(a, p_jk)));
      } else {
        JO[j] = matrix(3, 1);
        JP[j] = expanded(R_kj.mul(a));
      }
    }
    // T_k = ½ m v·v + v·(ω × h) + ½ ωᵀ L ω for the origin velocity v, ω, the first moment h
    // and the inertia L about the origin (rigid-body inertia at a point: Featherstone, RBDA,
    // 2008, ch. 2).
    const LinkInertials& link = params.links[k];
    for (int i = 0; i <= k; ++i) {
      const matrix L_JOi = link.inertia.mul(JO[i]);
      for (int j = 0; j <= k; ++j) {
        M_theta(i, j) += link.mass * dot(JP[i], JP[j]) +
                         dot(JP[i], cross(JO[j], link.first_moment)) +
                         dot(JP[j], cross(JO[i], link.first_moment)) + dot(JO[j], L_JOi);
      }
    }
  }
  const matrix A = integerMatrix(vars.theta_from_q);
  return expanded(A.transpose().mul(M_theta).mul(A));  // M_q = Aᵀ M_θ A
}

matrix christoffelMatrixLaurent(const JointVariables& vars, const matrix& M) {
  const int n = static_cast<int>(M.rows());
  std::vector<matrix> dM;  // ∂M/∂q_k
  for (int k = 0; k < n; ++k) {
    matrix d(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) d(i, j) = diffQ(vars, M(i, j), k);
    }
    dM.push_back(d);
  }
  matrix C(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      ex sum = 0;
      for (int k = 0; k < n; ++k) {
        sum += (dM[k](i, j) + dM[j](i, k) - dM[i](j, k)) * vars.qd[k];
      }
      C(i, j) = (sum / 2).expand();
    }
  }
  return C;
}

matrix gravityLaurent(const model::RobotModel& model, const JointVariables& vars,
                      const Parameters& params) {
  const int n = model.dof();
  const matrix g0 = exactVector(model.gravity);
  matrix R_world = GiNaC::ex_to<matrix>(GiNaC::unit_matrix(3));
  matrix o_world(3, 1);
  ex U = 0;
  for (int k = 0; k < n; ++k) {
    const Frame frame = parentFromBody(model, vars, k);
    o_world = expanded(R_world.mul(frame.t).add(o_world));
    R_world = expanded(R_world.mul(frame.R));
    const LinkInertials& link = params.links[k];
    const matrix h_world = expanded(R_world.mul(link.first_moment));
    U -= dot(g0, o_world.mul_scalar(link.mass).add(h_world));
  }
  U = U.expand();
  matrix g(n, 1);
  for (int j = 0; j < n; ++j) g(j, 0) = diffQ(vars, U, j);
  return g;
}

matrix inverseDynamicsLaurent(const JointVariables& vars, const matrix& M, const matrix& C,
                              const matrix& g) {
  const int n = static_cast<int>(M.rows());
  matrix tau(n, 1);
  for (int i = 0; i < n; ++i) {
    ex sum = g(i, 0);
    for (int j = 0; j < n; ++j) sum += M(i, j) * vars.qdd[j] + C(i, j) * vars.qd[j];
    tau(i, 0) = sum.expand();
  }
  return tau;
}

matrix toTrig(const JointVariables& vars, const matrix& m) {
  matrix out(m.rows(), m.cols());
  for (unsigned r = 0; r < m.rows(); ++r) {
    for (unsigned c = 0; c < m.cols(); ++c) out(r, c) = toTrig(vars, m(r, c));
  }
  return out;
}

SymbolicDynamics symbolicDynamics(const model::RobotModel& model, const JointVariables& vars,
                                  const Parameters& params) {
  const matrix M = inertiaMatrixLaurent(model, vars, params);
  const matrix C = christoffelMatrixLaurent(vars, M);
  const int n = model.dof();
  matrix qd(n, 1);
  for (int j = 0; j < n; ++j) qd(j, 0) = vars.qd[j];
  return {toTrig(vars, M), toTrig(vars, expanded(C.mul(qd))),
          toTrig(vars, gravityLaurent(model, vars, params))};
}

}  // namespace taskframe::symbolic
