#include "taskframe/timing/trajectory.hpp"

#include <algorithm>
#include <stdexcept>

namespace taskframe::timing {

CubicSpline::CubicSpline(std::vector<double> knots, std::vector<Eigen::VectorXd> points)
    : knots_(std::move(knots)), points_(std::move(points)) {
  const std::size_t m = knots_.size();
  if (m < 2 || points_.size() != m) throw std::invalid_argument("a spline needs ≥ 2 knots");
  for (std::size_t k = 1; k < m; ++k) {
    if (!(knots_[k] > knots_[k - 1])) throw std::invalid_argument("spline knots must increase");
  }
  // Natural end conditions q''(s_0) = q''(s_m) = 0 and C² continuity at the inner knots give a
  // tridiagonal system for the knot second derivatives (de Boor, ch. IV, eq. 10), solved by the
  // Thomas algorithm for all joints at once.
  const Eigen::Index n = points_.front().size();
  second_.assign(m, Eigen::VectorXd::Zero(n));
  if (m == 2) return;
  std::vector<double> diag(m, 0.0), upper(m, 0.0);
  std::vector<Eigen::VectorXd> rhs(m, Eigen::VectorXd::Zero(n));
  for (std::size_t k = 1; k + 1 < m; ++k) {
    const double h0 = knots_[k] - knots_[k - 1];
    const double h1 = knots_[k + 1] - knots_[k];
    const double lower = h0 / 6.0;
    diag[k] = (h0 + h1) / 3.0;
    upper[k] = h1 / 6.0;
    rhs[k] = (points_[k + 1] - points_[k]) / h1 - (points_[k] - points_[k - 1]) / h0;
    if (k > 1) {
      const double w = lower / diag[k - 1];
      diag[k] -= w * upper[k - 1];
      rhs[k] -= w * rhs[k - 1];
    }
  }
  for (std::size_t k = m - 2; k >= 1; --k) {
    second_[k] = (rhs[k] - upper[k] * second_[k + 1]) / diag[k];
  }
}

void CubicSpline::evaluate(double s, Eigen::VectorXd& q, Eigen::VectorXd& dq,
                           Eigen::VectorXd& ddq) const {
  s = std::clamp(s, knots_.front(), knots_.back());
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), s);
  std::size_t k = static_cast<std::size_t>(it - knots_.begin());
  k = std::clamp<std::size_t>(k, 1, knots_.size() - 1) - 1;
  const double h = knots_[k + 1] - knots_[k];
  const double A = (knots_[k + 1] - s) / h;
  const double B = 1.0 - A;
  const Eigen::VectorXd& y0 = points_[k];
  const Eigen::VectorXd& y1 = points_[k + 1];
  const Eigen::VectorXd& m0 = second_[k];
  const Eigen::VectorXd& m1 = second_[k + 1];
  // Cubic between knots from its end values and second derivatives (de Boor, ch. IV, eq. 5).
  q = A * y0 + B * y1 + ((A * A * A - A) * h * h / 6.0) * m0 + ((B * B * B - B) * h * h / 6.0) * m1;
  dq = (y1 - y0) / h - ((3.0 * A * A - 1.0) * h / 6.0) * m0 + ((3.0 * B * B - 1.0) * h / 6.0) * m1;
  ddq = A * m0 + B * m1;
}

Trajectory::Trajectory(CubicSpline path, TimeLaw law, double duration)
    : path_(std::move(path)), law_(law), duration_(duration) {}

void Trajectory::timeLaw(double t, double& s, double& sd, double& sdd) const {
  if (law_ == TimeLaw::kIdentity) {
    s = path_.start() + t;
    sd = 1.0;
    sdd = 0.0;
    return;
  }
  // Quintic rest-to-rest polynomial σ(τ) = 10τ³ − 15τ⁴ + 6τ⁵ (Siciliano et al., §4.2.1).
  const double T = duration_;
  const double tau = std::clamp(t / T, 0.0, 1.0);
  const double length = path_.end() - path_.start();
  const double t2 = tau * tau;
  s = path_.start() + length * t2 * tau * (10.0 - 15.0 * tau + 6.0 * t2);
  sd = length * 30.0 * t2 * (1.0 - 2.0 * tau + t2) / T;
  sdd = length * 60.0 * tau * (1.0 - 3.0 * tau + 2.0 * t2) / (T * T);
}

void Trajectory::sample(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd,
                        Eigen::VectorXd& qdd) const {
  double s = 0, sd = 0, sdd = 0;
  timeLaw(t, s, sd, sdd);
  path_.evaluate(s, q, qd, qdd);  // q, q', q''
  qdd = qdd * (sd * sd) + qd * sdd;
  qd *= sd;
}

Trajectory quinticTrajectory(const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_end,
                             double duration) {
  return Trajectory(CubicSpline({0.0, 1.0}, {q_start, q_end}), TimeLaw::kQuintic, duration);
}

Trajectory waypointTrajectory(const std::vector<Eigen::VectorXd>& waypoints, double duration) {
  std::vector<double> knots{0.0};
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    knots.push_back(knots.back() + (waypoints[k] - waypoints[k - 1]).norm());
  }
  return Trajectory(CubicSpline(std::move(knots), waypoints), TimeLaw::kQuintic, duration);
}

Trajectory sampledTrajectory(const std::vector<double>& times,
                             const std::vector<Eigen::VectorXd>& samples) {
  const double duration = times.back() - times.front();
  return Trajectory(CubicSpline(times, samples), TimeLaw::kIdentity, duration);
}

}  // namespace taskframe::timing
