// The contact wrench estimator alone (control/wrench_estimator.hpp), no robot: Newton–Euler
// against finite differences of the payload's momentum, the tare's average, the filters' step
// response, the non-finite guard.
#include "taskframe/control/wrench_estimator.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

using namespace taskframe;
using control::PayloadMotion;
using control::Vector6d;

namespace {

const Eigen::Vector3d kGravity(0, 0, -9.81);

/// A 0.8 kg cylinder gripped 6 cm above its centre, its COM 1 cm off the axis (so the moment
/// terms do not vanish by symmetry).
control::GrippedPayload testPayload() {
  control::GrippedPayload p;
  p.inertial = model::solidCylinder(0.8, 0.04, 0.12);
  p.inertial.com = Eigen::Vector3d(0.01, -0.005, 0);
  p.T_tool_payload.translation() = Eigen::Vector3d(0, 0, 0.06);
  p.p_payload_origin = Eigen::Vector3d(0, 0, -0.06);
  return p;
}

/// A general pose and motion: turned, moving, accelerating, spinning.
PayloadMotion testMotion(const control::GrippedPayload& p) {
  PayloadMotion m;
  m.T_world_tool.linear() =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  m.T_world_tool.translation() = Eigen::Vector3d(0.4, -0.1, 0.3);
  m.T_world_payload = m.T_world_tool * p.T_tool_payload;
  m.p_world_o = m.T_world_payload * p.p_payload_origin;
  m.twist_world_o << 0.05, -0.02, 0.01, 0.8, -0.6, 1.1;
  m.accel_world_o << 0.3, -0.1, 0.2, 1.0, -0.5, 0.7;
  return m;
}

/// What all but gravity applies to the payload, by central differences of its momenta along the
/// motion: o_T moves with v + a t, the body turns with ω(t) = ω + ω̇ t.
/// Returns [force; moment about the COM] in W.
Vector6d demandByFiniteDifferences(const control::GrippedPayload& p, const PayloadMotion& m) {
  const double h = 1e-4;
  const Eigen::Vector3d r_oc_payload = p.inertial.com - p.p_payload_origin;
  const Eigen::Matrix3d R0 = m.T_world_payload.linear();
  const Eigen::Vector3d w0 = m.twist_world_o.tail<3>(), w_dot = m.accel_world_o.tail<3>();
  // R(t) = exp([ω t + ½ ω̇ t²]×) R0 is exact to second order in t for the motion (the rotation's
  // third-order terms cancel in a central difference of first derivatives).
  const auto R = [&](double t) -> Eigen::Matrix3d {
    const Eigen::Vector3d phi = w0 * t + 0.5 * w_dot * t * t;
    const double a = phi.norm();
    return (a < 1e-300 ? Eigen::Matrix3d::Identity()
                       : Eigen::AngleAxisd(a, phi / a).toRotationMatrix()) *
           R0;
  };
  const auto velocity_com = [&](double t) -> Eigen::Vector3d {
    const Eigen::Vector3d v_o = m.twist_world_o.head<3>() + m.accel_world_o.head<3>() * t;
    const Eigen::Vector3d w = w0 + w_dot * t;
    return v_o + w.cross(R(t) * r_oc_payload);
  };
  const auto momentum_angular = [&](double t) -> Eigen::Vector3d {
    const Eigen::Matrix3d Rt = R(t);
    return Rt * p.inertial.inertia * Rt.transpose() * (w0 + w_dot * t);
  };
  const double mass = p.inertial.mass;
  Vector6d out;
  out.head<3>() = mass * (velocity_com(h) - velocity_com(-h)) / (2 * h) - mass * kGravity;
  out.tail<3>() = (momentum_angular(h) - momentum_angular(-h)) / (2 * h);
  return out;
}

}  // namespace

TEST_CASE(
    "wrench estimator: a free payload's reading is its momentum rate and weight, by finite "
    "differences, and maps to zero contact wrench") {
  const control::GrippedPayload p = testPayload();
  const control::WrenchEstimator estimator(p, kGravity, 0.001, 50, 20);
  const PayloadMotion m = testMotion(p);
  const Vector6d demand = demandByFiniteDifferences(p, m);
  // The flange supplies the whole demand; the sensor reads the opposite, its moment about the
  // tool origin t: m_t = m_c + (c − t) × f.
  const Eigen::Matrix3d& R_wt = m.T_world_tool.linear();
  const Eigen::Vector3d p_com = m.T_world_payload * p.inertial.com;
  const Eigen::Vector3d moment_tool =
      demand.tail<3>() + (p_com - m.T_world_tool.translation()).cross(demand.head<3>());
  const Vector6d reading = estimator.freeSensorReading(m);
  CHECK((reading.head<3>() + R_wt.transpose() * demand.head<3>()).norm() <= 1e-7);
  CHECK((reading.tail<3>() + R_wt.transpose() * moment_tool).norm() <= 1e-7);
  CHECK(estimator.contactWrenchWorld(reading, m).norm() <= 1e-12);
}

TEST_CASE("wrench estimator: a known contact wrench at o_T is recovered from the reading") {
  const control::GrippedPayload p = testPayload();
  const control::WrenchEstimator estimator(p, kGravity, 0.001, 50, 20);
  const PayloadMotion m = testMotion(p);
  // The environment pushes the payload with −F at o_T and a couple −C (F, C: payload on
  // environment): the flange supplies F more, and C + (o − t) × F more about t.
  const Eigen::Vector3d F(0.5, -1.0, -10.0), C(0.02, -0.01, 0.005);
  const Eigen::Matrix3d& R_wt = m.T_world_tool.linear();
  const Eigen::Vector3d r_to = m.p_world_o - m.T_world_tool.translation();
  Vector6d reading = estimator.freeSensorReading(m);
  reading.head<3>() -= R_wt.transpose() * F;
  reading.tail<3>() -= R_wt.transpose() * (C + r_to.cross(F));
  const Vector6d estimate = estimator.contactWrenchWorld(reading, m);
  CHECK((estimate.head<3>() - F).norm() <= 1e-12);
  CHECK((estimate.tail<3>() - C).norm() <= 1e-12);
}

TEST_CASE("wrench estimator: the tare is the mean of reading minus free reading") {
  const control::GrippedPayload p = testPayload();
  control::WrenchEstimator estimator(p, kGravity, 0.001, 50, 20);
  const PayloadMotion m = testMotion(p);
  Vector6d bias;
  bias << 0.3, -0.2, 0.5, 0.01, -0.01, 0.005;
  Vector6d noise;
  noise << 0.05, -0.04, 0.03, 0.002, 0.001, -0.003;
  estimator.reset(Vector6d::Zero());
  estimator.beginTare();
  REQUIRE(estimator.taring());
  // 100 samples with noise of alternating sign: their mean is exactly the bias.
  for (int k = 0; k < 100; ++k)
    estimator.update(estimator.freeSensorReading(m) + bias + (k % 2 ? noise : Vector6d(-noise)), m);
  estimator.endTare();
  CHECK((estimator.sensorBias() - bias).norm() <= 1e-12);
  // Tared, a biased free reading is no contact.
  estimator.update(estimator.freeSensorReading(m) + bias, m);
  CHECK(estimator.wrenchWorldRaw().norm() <= 1e-12);
}

TEST_CASE("wrench estimator: each filter's step response is the backward-Euler low-pass's") {
  const control::GrippedPayload p = testPayload();
  const double dt = 0.001, wrench_hz = 50, disturbance_hz = 5;
  control::WrenchEstimator estimator(p, kGravity, dt, wrench_hz, disturbance_hz);
  const PayloadMotion m = testMotion(p);
  estimator.reset(Vector6d::Zero());
  // First sample: the filters start at it (no transient from zero).
  estimator.update(estimator.freeSensorReading(m), m);
  CHECK(estimator.wrenchWorld().norm() <= 1e-12);
  // A contact force step F: y_k = F (1 − (1 − α)^k), α = dt / (dt + 1 / (2π f_c)) (the exact
  // discrete response of y_k = y_(k−1) + α (x_k − y_(k−1))).
  const Eigen::Vector3d F(0, 0, -10);
  const Vector6d reading =
      estimator.freeSensorReading(m) -
      (Vector6d() << m.T_world_tool.linear().transpose() * F,
       m.T_world_tool.linear().transpose() * (m.p_world_o - m.T_world_tool.translation()).cross(F))
          .finished();
  const auto alpha = [&](double hz) { return dt / (dt + 1 / (2 * M_PI * hz)); };
  for (int k = 1; k <= 30; ++k) {
    estimator.update(reading, m);
    const double y = 1 - std::pow(1 - alpha(wrench_hz), k);
    const double y_disturbance = 1 - std::pow(1 - alpha(disturbance_hz), k);
    CHECK((estimator.wrenchWorldRaw().head<3>() - F).norm() <= 1e-12);
    CHECK((estimator.wrenchWorld().head<3>() - y * F).norm() <= 1e-12);
    CHECK((estimator.disturbanceForceWorld() - y_disturbance * F).norm() <= 1e-12);
  }
}

TEST_CASE("wrench estimator: a non-finite reading is replaced by the last finite one") {
  const control::GrippedPayload p = testPayload();
  control::WrenchEstimator estimator(p, kGravity, 0.001, 50, 20);
  const PayloadMotion m = testMotion(p);
  Vector6d reading = estimator.freeSensorReading(m);
  reading[2] -= 3.0;
  estimator.reset(reading);
  estimator.update(reading, m);
  const Vector6d before = estimator.wrenchWorldRaw();
  Vector6d broken = reading;
  broken[1] = std::numeric_limits<double>::quiet_NaN();
  broken[4] = std::numeric_limits<double>::infinity();
  estimator.update(broken, m);
  CHECK(estimator.wrenchWorldRaw().allFinite());
  CHECK((estimator.wrenchWorldRaw() - before).norm() == 0);
}

TEST_CASE(
    "wrench estimator: a mass error shows in the untransmitted directions and stays out of the "
    "contact moment") {
  // The plant's payload is 40 % heavier than the model's. It slides on a frictionless plane
  // (normal z of W, untransmitted x, y), accelerated along it without turning, and the plane
  // pushes back at o_T with a normal force and a couple only. Gravity is left out: the tare
  // takes the weight's share of the error (the test above), not the contact.
  const Eigen::Vector3d no_gravity = Eigen::Vector3d::Zero();
  control::GrippedPayload plant = testPayload();
  plant.inertial.mass = 1.4 * testPayload().inertial.mass;
  const control::WrenchEstimator truth(plant, no_gravity, 0.001, 50, 20);
  const control::WrenchEstimator model(testPayload(), no_gravity, 0.001, 50, 20);
  PayloadMotion m = testMotion(plant);
  m.twist_world_o << 0.05, -0.02, 0, 0, 0, 0;
  m.accel_world_o << 0.6, -0.8, 0, 0, 0, 0;
  const Eigen::Vector3d F(0, 0, -10.0), C(0.02, -0.01, 0);
  const Eigen::Matrix3d& R_wt = m.T_world_tool.linear();
  const Eigen::Vector3d r_to = m.p_world_o - m.T_world_tool.translation();
  Vector6d reading = truth.freeSensorReading(m);
  reading.head<3>() -= R_wt.transpose() * F;
  reading.tail<3>() -= R_wt.transpose() * (C + r_to.cross(F));
  Eigen::Matrix3d P = Eigen::Matrix3d::Zero();
  P(0, 0) = P(1, 1) = 1;
  // The force keeps the model's error along the plane in both cases: the flange supplies m a,
  // the model accounts for m̂ a, so the estimate finds (m − m̂) a of push there.
  const double dm = plant.inertial.mass - testPayload().inertial.mass;
  const Eigen::Vector3d force_error = dm * m.accel_world_o.head<3>();
  const Vector6d plain = model.contactWrenchWorld(reading, m);
  const Vector6d natural = model.contactWrenchWorld(reading, m, P);
  CHECK((plain.head<3>() - (F + force_error)).norm() <= 1e-12);
  CHECK((natural.head<3>() - (F + force_error)).norm() <= 1e-12);
  // Without the natural constraints the error, a force at the COM, reaches the moment about
  // o_T with its lever arm: r_oc × (m − m̂) a, 20 mN·m here, more than a 1 N force holds on a
  // 5 mm base. With them the moment is the plane's couple.
  const Eigen::Vector3d r_oc = m.T_world_payload * plant.inertial.com - m.p_world_o;
  CHECK((plain.tail<3>() - (C + r_oc.cross(force_error))).norm() <= 1e-12);
  CHECK(r_oc.cross(force_error).norm() > 5e-3);
  CHECK((natural.tail<3>() - C).norm() <= 1e-12);
}
