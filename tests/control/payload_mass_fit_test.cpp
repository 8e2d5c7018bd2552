// The payload's mass identified in contact (control/payload_mass_fit.hpp) alone: the weighted
// least-squares fit against its closed form, the prior, the floor.
#include "taskframe/control/payload_mass_fit.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace taskframe;

namespace {

/// The estimate's residual along the contact for a payload of mass `m` modelled as m̂ + δm:
/// (m̂ + δm − m) a (control/wrench_estimator.hpp, contactWrenchWorld).
Eigen::Vector3d residual(double m_model, double delta, double m, const Eigen::Vector3d& a) {
  return (m_model + delta - m) * a;
}

}  // namespace

TEST_CASE("payload mass fit: noise-free samples give (m - m_model) S / (S + prior)") {
  // Every sample measures y = m − m̂ exactly, so the weighted mean with the prior's weight is the
  // closed form (m − m̂) S / (S + kPrior), S = Σ |a|², whatever the order of the samples.
  const double m_model = 0.7 * 3.5, m = 3.5;
  control::PayloadMassFit fit(m_model);
  double S = 0;
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector3d a(0.75 * std::cos(0.01 * k), 0.4 * std::sin(0.02 * k), 0);
    fit.add(residual(m_model, fit.correction(), m, a), a);
    S += a.squaredNorm();
  }
  const double expected = (m - m_model) * S / (S + control::PayloadMassFit::kPrior);
  CHECK(fit.correction() == Approx(expected).epsilon(1e-12));
  CHECK(fit.correction() == Approx(m - m_model).epsilon(0.1));
}

TEST_CASE("payload mass fit: zero-mean noise averages out over an accelerated path") {
  // ±0.2 N of alternating noise on each sample: its weighted sum over a constant acceleration
  // cancels pairwise, so only the prior's shrink remains.
  const double m_model = 1.0, m = 1.4;
  control::PayloadMassFit fit(m_model);
  const Eigen::Vector3d a(0.5, 0, 0), noise(0.2, -0.1, 0);
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector3d r = residual(m_model, fit.correction(), m, a);
    fit.add(k % 2 ? Eigen::Vector3d(r + noise) : Eigen::Vector3d(r - noise), a);
  }
  const double S = 400 * a.squaredNorm();
  CHECK(fit.correction() ==
        Approx((m - m_model) * S / (S + control::PayloadMassFit::kPrior)).epsilon(1e-9));
}

TEST_CASE("payload mass fit: without acceleration it stays at the model, and never below 10 %") {
  control::PayloadMassFit fit(2.0);
  // At rest nothing is observable: a residual (here a constant push) with a = 0 moves nothing.
  for (int k = 0; k < 100; ++k) fit.add(Eigen::Vector3d(1.5, 0, 0), Eigen::Vector3d::Zero());
  CHECK(fit.correction() == 0);
  // A residual that claims a negative mass: the floor m̂ + δm = 0.1 m̂.
  for (int k = 0; k < 100; ++k) fit.add(Eigen::Vector3d(50, 0, 0), Eigen::Vector3d(1, 0, 0));
  CHECK(fit.correction() == Approx(-0.9 * 2.0));
  fit.reset();
  CHECK(fit.correction() == 0);
}
