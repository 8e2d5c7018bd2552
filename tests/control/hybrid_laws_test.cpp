// The hybrid law's per-axis pieces alone (control/hybrid_laws.hpp): the force law and its
// clamped integral, the task acceleration, and the moving frame's Ȧ V_T against a finite
// difference of the turning frame.
#include "taskframe/control/hybrid_laws.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>

#include "taskframe/spatial/types.hpp"

using namespace taskframe;
using control::AxisCommand;
using control::Vector6d;

namespace {

const Vector6d kStill = Vector6d::Zero();  ///< V_T: the payload at rest

/// z force-controlled and x, y moments force-controlled; the rest motion (the cylinder task).
AxisCommand cylinderCommand() {
  AxisCommand c;
  c.force = {false, false, true, true, true, false};
  c.wrench_ref << 0, 0, -10, 0.0, 0.0, 0;
  c.twist_ref << 0.05, 0, 0, 0, 0, 0.1;
  c.accel_ref << 0.2, 0, 0, 0, 0, -0.3;
  return c;
}

}  // namespace

TEST_CASE("force law: F* = F_d + K_P e + K_I ∫e per force axis, zero and cleared on motion axes") {
  task::ControllerSettings gains;
  gains.force_kp << 0, 0, 0.5, 0.25, 0.75, 0;
  gains.force_ki << 0, 0, 20, 10, 5, 0;
  const AxisCommand c = cylinderCommand();
  Vector6d wrench;
  wrench << 1, 2, -9, 0.02, -0.01, 3;  // F̂
  Vector6d integral;
  integral << 5, 5, 0.1, -0.001, 0.002, 5;  // motion axes hold leftovers
  const double dt = 0.001;
  const Vector6d F = control::forceCommand(c, wrench, kStill, gains, dt, integral);
  for (int i : {0, 1, 5}) {
    CHECK(F[i] == 0);
    CHECK(integral[i] == 0);
  }
  // z: e = −10 − (−9) = −1, ∫ = 0.1 − 0.001 = 0.099, F* = −10 − 0.5 + 20 · 0.099.
  CHECK(integral[2] == Approx(0.099).margin(1e-15));
  CHECK(F[2] == Approx(-10 - 0.5 + 20 * 0.099).margin(1e-12));
  // m_x: e = −0.02, ∫ = −0.001 − 0.00002; m_y: e = 0.01, ∫ = 0.002 + 0.00001.
  CHECK(F[3] == Approx(0.25 * -0.02 + 10 * (-0.001 - 0.00002)).margin(1e-15));
  CHECK(F[4] == Approx(0.75 * 0.01 + 5 * (0.002 + 0.00001)).margin(1e-15));
}

TEST_CASE("force law: a face's moments get the proportional term only on the rim") {
  // The face's support: radius 2 cm pressed at 2 N holds |f_z| r = 0.04 N·m; the estimate's
  // centre of pressure is |(m_x, m_y)| / |f_z| from the centre.
  task::ControllerSettings gains;  // K_P 0.5, rim_fraction 0.7
  AxisCommand c = cylinderCommand();
  c.wrench_ref[2] = -2.5;  // F̂_z −2 N below: an error on f_z, whose term stays
  c.support_radius = 0.02;
  Vector6d wrench;
  wrench << 0, 0, -2, 0.02, 0.0195, 0;  // the centre of pressure at 0.698 r: flat
  CHECK_FALSE(control::onRim(c, wrench, gains.rim_fraction));
  Vector6d integral = Vector6d::Zero();
  Vector6d F = control::forceCommand(c, wrench, kStill, gains, 0.001, integral);
  CHECK(F[3] == Approx(gains.force_ki[3] * integral[3]));  // the integral alone
  CHECK(F[4] == Approx(gains.force_ki[4] * integral[4]));
  CHECK(F[2] == Approx(-2.5 + 0.5 * -0.5 + gains.force_ki[2] * integral[2]));  // f_z keeps K_P
  wrench[4] = 0.0205;  // 0.712 r: on the rim
  CHECK(control::onRim(c, wrench, gains.rim_fraction));
  integral.setZero();
  F = control::forceCommand(c, wrench, kStill, gains, 0.001, integral);
  CHECK(F[3] == Approx(-0.5 * 0.02 + gains.force_ki[3] * integral[3]));
  CHECK(F[4] == Approx(-0.5 * 0.0205 + gains.force_ki[4] * integral[4]));
  // Without a support (another contact) the term acts everywhere.
  c.support_radius = 0;
  wrench[4] = 0.0195;
  integral.setZero();
  F = control::forceCommand(c, wrench, kStill, gains, 0.001, integral);
  CHECK(F[3] == Approx(-0.5 * 0.02 + gains.force_ki[3] * integral[3]));
}

TEST_CASE("force law: a base turning back from its rim is told apart by the rim's geometry") {
  // Independent of the law's sign test: a face tilted by θ about an axis, resting on its lowest
  // ring point p = ρ u; the payload pushes down there with f_z < 0, so the contact moment about
  // the base centre is p × (0, 0, f_z). A rotation ω turns the face normal n by ω × n; it is the
  // rotation back when it makes the angle between n and z smaller (finite difference).
  AxisCommand c = cylinderCommand();
  c.support_radius = 0.03;
  task::ControllerSettings gains;
  const double f_z = -2, rho = 0.028, theta = 1e-3;
  for (double a : {0.3, 1.9, -2.4}) {  // the axis the face tilts about, any direction
    const Eigen::Vector3d axis(std::cos(a), std::sin(a), 0);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(theta, axis).toRotationMatrix();
    const Eigen::Vector3d n = R.col(2);
    // The lowest point of the face's rim: the in-plane direction that n leans towards.
    const Eigen::Vector3d u = Eigen::Vector3d(n.x(), n.y(), 0).normalized();
    const Eigen::Vector3d m = (rho * u).cross(Eigen::Vector3d(0, 0, f_z));
    Vector6d wrench;
    wrench << 0, 0, f_z, m.x(), m.y(), 0;
    REQUIRE(control::onRim(c, wrench, gains.rim_fraction));
    for (double b : {0.0, 0.7, 1.6, 2.5, 3.3, 4.4, 5.5}) {  // rotations about every horizontal axis
      const Eigen::Vector3d w(std::cos(b), std::sin(b), 0);
      const double h = 1e-6;
      const double tilt_after = std::acos((Eigen::AngleAxisd(h, w) * n).z());
      const double tilt_rate = (tilt_after - theta) / h;
      if (std::abs(tilt_rate) < 1e-3) continue;  // about the tilt's own axis: neither way
      Vector6d twist;
      twist << 0.1, 0, 0, 0.002 * w.x(), 0.002 * w.y(), 0.5;  // sliding and turning about z too
      INFO("tilt axis " << a << ", rotation " << b << ", tilt rate " << tilt_rate);
      CHECK(control::turningBackFromRim(c, wrench, twist, gains.rim_fraction) == (tilt_rate < 0));
    }
    // Flat (the centre of pressure inside 0.7 r): never.
    wrench.segment<2>(3) *= 0.5;
    Vector6d twist;
    twist << 0, 0, 0, -m.x(), -m.y(), 0;
    CHECK_FALSE(control::turningBackFromRim(c, wrench, twist, gains.rim_fraction));
  }
}

TEST_CASE("force law: the moment integrals hold while the base turns back from its rim") {
  task::ControllerSettings gains;  // K_I 20/s on the moments, K_P 0.5
  AxisCommand c = cylinderCommand();
  c.wrench_ref[2] = -2;
  c.support_radius = 0.02;
  Vector6d wrench;
  wrench << 0, 0, -2, 0.024, -0.032, 0;  // |m| = 0.04 N·m: on the rim
  Vector6d integral;
  integral << 0, 0, 0.01, 0.003, -0.002, 0;
  Vector6d back;  // ω · m < 0
  back << 0.05, 0, 0, -0.002, 0.001, 0;
  Vector6d F = control::forceCommand(c, wrench, back, gains, 0.001, integral);
  CHECK(integral[3] == 0.003);  // held
  CHECK(integral[4] == -0.002);
  CHECK(integral[2] == Approx(0.01).margin(1e-15));  // f_z's error is zero: unchanged either way
  CHECK(F[3] == Approx(-0.5 * 0.024 + gains.force_ki[3] * 0.003).epsilon(1e-12));  // K_P acts
  CHECK(F[4] == Approx(-0.5 * -0.032 + gains.force_ki[4] * -0.002).epsilon(1e-12));
  // Tipping further onto the rim (ω · m > 0): the integral runs, as it does flat.
  const Vector6d further = -back;
  F = control::forceCommand(c, wrench, further, gains, 0.001, integral);
  CHECK(integral[3] == Approx(0.003 - 0.024 * 0.001).epsilon(1e-12));
  CHECK(integral[4] == Approx(-0.002 + 0.032 * 0.001).epsilon(1e-12));
  // Without the law's constant the integral runs turning back too.
  gains.hold_moments_turning_back = false;
  integral << 0, 0, 0.01, 0.003, -0.002, 0;
  control::forceCommand(c, wrench, back, gains, 0.001, integral);
  CHECK(integral[3] == Approx(0.003 - 0.024 * 0.001).epsilon(1e-12));
  // Without a support (another contact) there is no rim: the integral runs.
  gains.hold_moments_turning_back = true;
  c.support_radius = 0;
  integral << 0, 0, 0.01, 0.003, -0.002, 0;
  control::forceCommand(c, wrench, back, gains, 0.001, integral);
  CHECK(integral[3] == Approx(0.003 - 0.024 * 0.001).epsilon(1e-12));
}

TEST_CASE("force law: the integral stops at ±force_windup") {
  task::ControllerSettings gains;
  gains.force_windup = Vector6d::Constant(0.05);
  const AxisCommand c = cylinderCommand();
  Vector6d wrench = Vector6d::Zero();  // a lasting error of −10 N on z
  Vector6d integral = Vector6d::Zero();
  for (int k = 0; k < 1000; ++k) control::forceCommand(c, wrench, kStill, gains, 0.001, integral);
  CHECK(integral[2] == -0.05);  // unclamped: −10 N · 1 s
  const Vector6d F = control::forceCommand(c, wrench, kStill, gains, 0.001, integral);
  CHECK(F[2] == Approx(-10 + gains.force_kp[2] * -10 + gains.force_ki[2] * -0.05));
}

TEST_CASE(
    "task acceleration: PID on motion axes, −K_vf V and the held motion integral on force "
    "axes") {
  task::ControllerSettings gains;
  gains.motion_kp = Vector6d::Constant(100);
  gains.motion_kd = Vector6d::Constant(20);
  gains.motion_ki = Vector6d::Constant(300);
  gains.force_kd = Vector6d::Constant(40);
  const AxisCommand c = cylinderCommand();
  Vector6d V, e, ie;
  V << 0.04, 0.001, -0.002, 0.01, -0.02, 0.12;
  e << 0.003, -0.002, 0, 0, 0, 0.01;
  ie << 1e-4, 2e-4, -5e-5, 2e-5, -1e-5, -3e-4;  // on z, w_x, w_y: what free space left there
  const Vector6d a = control::taskAcceleration(c, V, e, ie, gains);
  for (int i : {0, 1, 5}) {
    CHECK(a[i] == Approx(c.accel_ref[i] + 20 * (c.twist_ref[i] - V[i]) + 100 * e[i] + 300 * ie[i])
                      .margin(1e-12));
  }
  for (int i : {2, 3, 4}) CHECK(a[i] == Approx(-40 * V[i] + 300 * ie[i]).margin(1e-15));
}

TEST_CASE("moving frame: Ȧ V_T is the derivative of A V_T as the frame turns with the path") {
  // T turns about its z at ω_f = κ ṡ, ṡ = V_x / (1 − κ d): A(t) = blockdiag(R(t), R(t)),
  // R(t) = R_wt Rz(ω_f t). Central difference of A(t) V at t = 0, V held.
  const Eigen::Matrix3d R_wt =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 0.1, 1).normalized()).toRotationMatrix();
  Vector6d V;
  V << 0.05, 0.003, -0.001, 0.02, -0.01, 0.3;
  const double kappa = 1 / 0.03, lateral = 0.002;
  const double w_frame = kappa * V[0] / (1 - kappa * lateral);
  const double h = 1e-6;
  const auto AV = [&](double t) -> Vector6d {
    const Eigen::Matrix3d R = R_wt * Eigen::AngleAxisd(w_frame * t, Eigen::Vector3d::UnitZ());
    return spatial::rotate6(R) * V;
  };
  const Vector6d expected = (AV(h) - AV(-h)) / (2 * h);
  const Vector6d term = control::movingFrameTerm(R_wt, V, kappa, lateral);
  CHECK((term - expected).norm() <= 1e-8 * expected.norm());
  CHECK(expected.norm() > 1e-3);  // the case is not trivial
  // On a straight path it vanishes.
  CHECK(control::movingFrameTerm(R_wt, V, 0.0, lateral).norm() == 0);
}
