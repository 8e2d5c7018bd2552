#include "taskframe/model/robot_model.hpp"

namespace taskframe::model {

Eigen::MatrixXd thetaFromQ(const std::vector<Body>& bodies, Coordinates coordinates) {
  const int n = static_cast<int>(bodies.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n, n);
  if (coordinates == Coordinates::kAbsolute) {
    // θ_i = q_i − q_j for revolute i after revolute j (planar absolute angles; exam Ex. 1).
    int previous_revolute = -1;
    for (int i = 0; i < n; ++i) {
      if (bodies[i].type != JointType::kRevolute) continue;
      if (previous_revolute >= 0) A(i, previous_revolute) = -1;
      previous_revolute = i;
    }
  }
  return A;
}

void finalize(RobotModel& model) {
  model.theta_from_q = thetaFromQ(model.bodies, model.coordinates);
}

}  // namespace taskframe::model
