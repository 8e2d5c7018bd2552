// Before trusting the plant (issue 7): the Bullet robot's zero-torque motion against the
// library's own forward dynamics q̈ = M⁻¹(−c − g) integrated by classical RK4, over 1 s.
//
// The bound: Bullet integrates semi-implicit Euler, a first-order method, so its distance to the
// exact motion is ≈ C·h. RK4 at h = 1.25e-5 s is far closer to the exact motion (error ∝ h⁴), so
// the measured distance is Bullet's integration error alone — if the conversion is right. A
// modelling error (a wrong inertia, offset or axis) would leave a distance that does not shrink
// with h. The test therefore asserts first-order convergence: from h = 1e-4 s (the regulation
// runs' plant step) to 5e-5 the distance halves within 10 %, from 5e-5 to 2.5e-5 within 5 %.
// (Measured: planar-2r 3.4e-4 rad at 1e-4, ratio 2.000; rail-3r 1.0e-3, 2.000; ur5e, whose light
// wrist spins fast, 9.6e-2 with ratios 1.92 and 1.96.)
#include <catch2/catch.hpp>
#include <filesystem>

#include "taskframe/dynamics/dynamics.hpp"
#include "taskframe/model/robot_reader.hpp"
#include "taskframe/sim/robot_body.hpp"

using namespace taskframe;

namespace {

struct State {
  Eigen::VectorXd q, qd;
};

/// Library reference: RK4 on (q, q̇) with τ = 0, sampled every `sample` s.
std::vector<Eigen::VectorXd> referenceMotion(const model::RobotModel& robot, State x,
                                             double duration, double h, double sample) {
  model::Workspace ws(robot);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.dof());
  auto f = [&](const State& s) {
    return State{s.qd, dynamics::forwardDynamics(robot, ws, s.q, s.qd, zero)};
  };
  std::vector<Eigen::VectorXd> out{x.q};
  const long steps = std::lround(duration / h), every = std::lround(sample / h);
  for (long k = 1; k <= steps; ++k) {
    const State k1 = f(x);
    const State k2 = f({x.q + 0.5 * h * k1.q, x.qd + 0.5 * h * k1.qd});
    const State k3 = f({x.q + 0.5 * h * k2.q, x.qd + 0.5 * h * k2.qd});
    const State k4 = f({x.q + h * k3.q, x.qd + h * k3.qd});
    x.q += h / 6 * (k1.q + 2 * k2.q + 2 * k3.q + k4.q);
    x.qd += h / 6 * (k1.qd + 2 * k2.qd + 2 * k3.qd + k4.qd);
    if (k % every == 0) out.push_back(x.q);
  }
  return out;
}

/// Largest |q_bullet − q_ref| over the samples, Bullet stepped at h with zero torque.
double bulletDistance(const model::RobotModel& robot, const State& x0, double duration, double h,
                      double sample, const std::vector<Eigen::VectorXd>& reference) {
  sim::World world(robot, {.dt = h, .solver_iterations = 10});
  sim::RobotBody body(world, robot);
  body.setState(x0.q, x0.qd);
  const long steps = std::lround(duration / h), every = std::lround(sample / h);
  double worst = 0;
  for (long k = 1; k <= steps; ++k) {
    world.step();
    if (k % every == 0) {
      worst = std::max(worst, (body.jointPositions() - reference[k / every]).cwiseAbs().maxCoeff());
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("zero-torque Bullet motion converges to the library's RK4 motion", "[sim]") {
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(TASKFRAME_SOURCE_DIR) + "/tasks/robots")) {
    if (entry.path().extension() != ".yaml") continue;
    const model::RobotModel robot = model::readRobot(entry.path());
    INFO(entry.path().filename().string());
    const int n = robot.dof();
    State x0{Eigen::VectorXd::LinSpaced(n, 0.3, -0.4), Eigen::VectorXd::LinSpaced(n, 0.5, -0.2)};
    const double duration = 1.0, sample = 1e-3;
    const auto reference = referenceMotion(robot, x0, duration, 1.25e-5, sample);
    const double d1 = bulletDistance(robot, x0, duration, 1e-4, sample, reference);
    const double d2 = bulletDistance(robot, x0, duration, 5e-5, sample, reference);
    const double d4 = bulletDistance(robot, x0, duration, 2.5e-5, sample, reference);
    INFO("distance at h = 1e-4: " << d1 << ", 5e-5: " << d2 << ", 2.5e-5: " << d4);
    CHECK(d1 / d2 == Approx(2.0).epsilon(0.10));
    CHECK(d2 / d4 == Approx(2.0).epsilon(0.05));
  }
}
