// Trajectories: the spline interpolates, its derivatives match finite differences, the quintic
// starts and ends at rest, and the CSV reader reproduces the file's samples.
#include "taskframe/timing/trajectory.hpp"

#include <catch2/catch.hpp>

#include "taskframe/timing/time_scaling_task_reader.hpp"

using namespace taskframe;

TEST_CASE("cubic spline interpolates with C2 continuity and FD-consistent derivatives",
          "[timing]") {
  const std::vector<double> knots{0.0, 0.4, 1.1, 1.5, 2.6};
  std::vector<Eigen::VectorXd> points;
  for (double s : knots) points.push_back(Eigen::Vector2d(std::sin(2 * s), s * s - s));
  const timing::CubicSpline spline(knots, points);
  Eigen::VectorXd q(2), dq(2), ddq(2), qa(2), qb(2), unused(2), dqa(2), dqb(2);
  for (std::size_t k = 0; k < knots.size(); ++k) {
    spline.evaluate(knots[k], q, dq, ddq);
    CHECK((q - points[k]).norm() < 1e-12);
  }
  // Natural end conditions.
  spline.evaluate(0.0, q, dq, ddq);
  CHECK(ddq.norm() < 1e-12);
  spline.evaluate(2.6, q, dq, ddq);
  CHECK(ddq.norm() < 1e-12);
  // Central differences of q and q' (second computation of q', q''), also across knots.
  const double h = 1e-6;
  for (double s : {0.2, 0.4, 0.77, 1.1, 1.3, 2.0}) {
    spline.evaluate(s, q, dq, ddq);
    spline.evaluate(s - h, qa, dqa, unused);
    spline.evaluate(s + h, qb, dqb, unused);
    CHECK(((qb - qa) / (2 * h) - dq).norm() < 1e-7);
    CHECK(((dqb - dqa) / (2 * h) - ddq).norm() < 1e-5);
  }
}

TEST_CASE("quintic trajectory is rest to rest and matches the textbook polynomial", "[timing]") {
  const Eigen::Vector2d q0(0.2, -0.3), q1(1.0, 0.5);
  const double T = 2.0;
  const timing::Trajectory traj = timing::quinticTrajectory(q0, q1, T);
  Eigen::VectorXd q(2), qd(2), qdd(2);
  traj.sample(0.0, q, qd, qdd);
  CHECK((q - q0).norm() < 1e-14);
  CHECK(qd.norm() < 1e-14);
  CHECK(qdd.norm() < 1e-14);
  traj.sample(T, q, qd, qdd);
  CHECK((q - q1).norm() < 1e-14);
  CHECK(qd.norm() < 1e-14);
  CHECK(qdd.norm() < 1e-12);
  // Siciliano et al. eq. 4.12 at τ = 0.3: σ = 10τ³ − 15τ⁴ + 6τ⁵, peak speed 15/8 Δq/T at τ = ½.
  traj.sample(0.3 * T, q, qd, qdd);
  const double tau = 0.3;
  const double sigma = 10 * std::pow(tau, 3) - 15 * std::pow(tau, 4) + 6 * std::pow(tau, 5);
  CHECK((q - (q0 + sigma * (q1 - q0))).norm() < 1e-14);
  traj.sample(0.5 * T, q, qd, qdd);
  CHECK((qd - 15.0 / 8.0 * (q1 - q0) / T).norm() < 1e-12);
}

TEST_CASE("CSV trajectory passes through the file's samples", "[timing]") {
  std::vector<double> times;
  std::vector<Eigen::VectorXd> samples;
  timing::readTrajectoryCsv(std::string(TASKFRAME_SOURCE_DIR) + "/tests/timing/data/two_r.csv", 2,
                            times, samples);
  REQUIRE(times.size() == 7);
  CHECK(samples[3][1] == 0.40);  // row 5 of the file
  const timing::Trajectory traj = timing::sampledTrajectory(times, samples);
  CHECK(traj.duration() == 1.5);
  Eigen::VectorXd q(2), qd(2), qdd(2);
  for (std::size_t k = 0; k < times.size(); ++k) {
    traj.sample(times[k], q, qd, qdd);
    CHECK((q - samples[k]).norm() < 1e-12);
  }
}
