#include "taskframe/redundancy/pseudoinverse.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace taskframe::redundancy {

Eigen::VectorXd singularValues(const Eigen::MatrixXd& J) {
  if (J.size() == 0) return Eigen::VectorXd();
  return Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues();
}

int rank(const Eigen::MatrixXd& J, double tolerance) {
  const Eigen::VectorXd sigma = singularValues(J);
  return static_cast<int>((sigma.array() > tolerance).count());
}

Eigen::MatrixXd pseudoinverse(const Eigen::MatrixXd& J, double tolerance) {
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(J.cols(), J.rows());
  if (J.size() == 0) return out;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  for (Eigen::Index i = 0; i < sigma.size(); ++i) {
    if (sigma(i) > tolerance) {
      out.noalias() += svd.matrixV().col(i) * (svd.matrixU().col(i).transpose() / sigma(i));
    }
  }
  return out;
}

Eigen::MatrixXd dampedPseudoinverse(const Eigen::MatrixXd& J, double damping) {
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(J.cols(), J.rows());
  if (J.size() == 0) return out;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  const double lambda2 = damping * damping;
  for (Eigen::Index i = 0; i < sigma.size(); ++i) {
    const double denominator = sigma(i) * sigma(i) + lambda2;
    if (denominator > 0) {
      out.noalias() +=
          svd.matrixV().col(i) * (svd.matrixU().col(i).transpose() * (sigma(i) / denominator));
    }
  }
  return out;
}

double dampingFromSmallestSingularValue(double sigma_min, double epsilon, double lambda_max) {
  if (sigma_min >= epsilon) return 0.0;
  const double ratio = sigma_min / epsilon;
  return lambda_max * std::sqrt(std::max(0.0, 1.0 - ratio * ratio));
}

Eigen::MatrixXd nullSpaceProjector(const Eigen::MatrixXd& J, double tolerance) {
  const Eigen::Index n = J.cols();
  return Eigen::MatrixXd::Identity(n, n) - pseudoinverse(J, tolerance) * J;
}

}  // namespace taskframe::redundancy
