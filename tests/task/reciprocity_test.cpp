// Natural constraints of the contact models against an independent derivation from contact
// points (each frictionless point contact with normal n at p blocks n·(v + ω × p) and can push
// with λ[n; p × n]), and reciprocity of the allowed twists and wrenches in the task frame and
// after a change of frame (twists by the adjoint, wrenches by the coadjoint).
#include <Eigen/SVD>
#include <catch2/catch.hpp>
#include <random>

#include "taskframe/spatial/types.hpp"
#include "taskframe/task/contact_model.hpp"

using namespace taskframe;
using spatial::Matrix6d;
using spatial::Vector6d;

namespace {

struct PointContact {
  Eigen::Vector3d p, n;  // in the task frame
};

/// Contact points that realize each model (Mason 1981; Bruyninckx–De Schutter 1996): a face =
/// three non-collinear points with normal z; a point = one; a peg = radial normals on a circle
/// at two heights; a crank's revolute pair = the peg plus axial stops.
std::vector<PointContact> contactPoints(task::ContactType type) {
  using task::ContactType;
  std::vector<PointContact> pts;
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  auto ring = [&](double h) {
    for (int k = 0; k < 6; ++k) {
      const double a = k * 2 * M_PI / 6;
      const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0);
      pts.push_back({0.01 * radial + h * z, -radial});
    }
  };
  switch (type) {
    case ContactType::kFaceOnPlane:
      for (double a : {0.0, 2.1, 4.2})
        pts.push_back({{0.04 * std::cos(a), 0.04 * std::sin(a), 0}, z});
      break;
    case ContactType::kPointOnPlane:
      pts.push_back({Eigen::Vector3d::Zero(), z});
      break;
    case ContactType::kPegInHole:
      ring(-0.02);
      ring(-0.06);
      break;
    case ContactType::kRevoluteCrank:
      ring(-0.02);
      ring(0.02);
      for (double a : {0.0, 2.1, 4.2}) {
        const Eigen::Vector3d r(0.02 * std::cos(a), 0.02 * std::sin(a), 0);
        pts.push_back({r + 0.03 * z, -z});
        pts.push_back({r - 0.03 * z, z});
      }
      break;
    default:
      break;
  }
  return pts;
}

/// Rows [nᵀ, (p × n)ᵀ]: blocked twist directions = transmittable wrench directions.
Eigen::MatrixXd constraintRows(const std::vector<PointContact>& pts) {
  Eigen::MatrixXd A(pts.size(), 6);
  for (size_t i = 0; i < pts.size(); ++i) {
    A.row(i).head<3>() = pts[i].n.transpose();
    A.row(i).tail<3>() = pts[i].p.cross(pts[i].n).transpose();
  }
  return A;
}

/// Orthonormal bases of the twists the model allows (axes whose natural constraint is on the
/// wrench) and of the wrenches it can transmit (axes whose natural constraint is on the twist).
void modelBases(task::ContactType type, Eigen::MatrixXd& twists, Eigen::MatrixXd& wrenches) {
  const auto nat = task::naturalConstraintsOf({type, 0.0});
  std::vector<int> t, w;
  for (int i = 0; i < 6; ++i) {
    REQUIRE(nat[i].has_value());
    (*nat[i] == task::Quantity::kWrench ? t : w).push_back(i);
  }
  twists = Eigen::MatrixXd::Zero(6, t.size());
  wrenches = Eigen::MatrixXd::Zero(6, w.size());
  for (size_t k = 0; k < t.size(); ++k) twists(t[k], k) = 1;
  for (size_t k = 0; k < w.size(); ++k) wrenches(w[k], k) = 1;
}

/// Projector onto the column space of M.
Eigen::MatrixXd projector(const Eigen::MatrixXd& M) {
  if (M.cols() == 0) return Eigen::MatrixXd::Zero(6, 6);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeThinU);
  const int r = (svd.singularValues().array() > 1e-9).count();
  const Eigen::MatrixXd U = svd.matrixU().leftCols(r);
  return U * U.transpose();
}

Eigen::Isometry3d randomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  T.translation() << u(rng), u(rng), u(rng);
  return T;
}

const task::ContactType kModels[] = {
    task::ContactType::kFaceOnPlane, task::ContactType::kPointOnPlane,
    task::ContactType::kPegInHole, task::ContactType::kRevoluteCrank};
}  // namespace

TEST_CASE("Contact models match the constraints derived from their contact points") {
  for (task::ContactType type : kModels) {
    INFO(task::contactName(type));
    Eigen::MatrixXd twists, wrenches;
    modelBases(type, twists, wrenches);
    const Eigen::MatrixXd A = constraintRows(contactPoints(type));
    // Wrenches the points can transmit span the rows of A; allowed twists are A's null space.
    const Eigen::MatrixXd P_w = projector(A.transpose());
    CHECK((P_w - projector(wrenches)).norm() < 1e-9);
    CHECK((Eigen::MatrixXd::Identity(6, 6) - P_w - projector(twists)).norm() < 1e-9);
  }
  // The exam's Exercise 3: face-on-plane gives f_x = f_y = 0, v_z = w_x = w_y = 0, m_z = 0.
  const auto nat = task::naturalConstraintsOf({task::ContactType::kFaceOnPlane, 0});
  using Q = task::Quantity;
  const std::array<Q, 6> exam = {Q::kWrench, Q::kWrench, Q::kTwist,
                                 Q::kTwist,  Q::kTwist,  Q::kWrench};
  for (int i = 0; i < 6; ++i) CHECK(*nat[i] == exam[i]);
  // free: nothing blocked.
  for (const auto& q : task::naturalConstraintsOf({task::ContactType::kFree, 0})) {
    CHECK(*q == Q::kWrench);
  }
}

TEST_CASE("Natural twists and wrenches are reciprocal, also after a change of frame") {
  std::mt19937 rng(11);
  for (task::ContactType type : kModels) {
    INFO(task::contactName(type));
    Eigen::MatrixXd twists, wrenches;
    modelBases(type, twists, wrenches);
    // In the task frame: zero power for every pair.
    CHECK((twists.transpose() * wrenches).norm() == 0);
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::Isometry3d T_a_task = randomPose(rng);
      const Matrix6d Ad = spatial::adjoint(T_a_task), CoAd = spatial::coadjoint(T_a_task);
      const Eigen::MatrixXd twists_a = Ad * twists, wrenches_a = CoAd * wrenches;
      CHECK((twists_a.transpose() * wrenches_a).norm() < 1e-12);
      // The same subspaces come out of the contact points moved into frame a.
      std::vector<PointContact> pts = contactPoints(type);
      for (auto& c : pts) c = {T_a_task * c.p, T_a_task.linear() * c.n};
      const Eigen::MatrixXd A = constraintRows(pts);
      CHECK((projector(A.transpose()) - projector(wrenches_a)).norm() < 1e-9);
      // Transforming the wrenches by the adjoint (the classic bug) breaks reciprocity as soon
      // as the frames' origins differ: the test can fail.
      if (type == task::ContactType::kFaceOnPlane) {
        CHECK((twists_a.transpose() * (Ad * wrenches)).norm() > 1e-3);
      }
    }
  }
}
