#include "taskframe/control/payload_mass_fit.hpp"

#include <algorithm>

namespace taskframe::control {

void PayloadMassFit::add(const Eigen::Vector3d& residual, const Eigen::Vector3d& accel) {
  const double aa = accel.squaredNorm();
  // y |a|² = δm |a|² − r · a: the sample's own y needs no division by a small |a|².
  sum_ya_ += correction_ * aa - residual.dot(accel);
  sum_aa_ += aa;
  correction_ = std::max((kMinMassFraction - 1) * model_mass_, sum_ya_ / (sum_aa_ + kPrior));
}

}  // namespace taskframe::control
