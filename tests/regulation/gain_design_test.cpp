// Gain design from error transients (issue 7). Expected values: the exam's Ex. 5a solution
// (Kp = (25, 50), Kd = (10, 15) and its closed-form transients) and finite differences of the
// designed e(t) put back into ë + kd ė + kp e = 0.
#include "taskframe/control/gain_design.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace taskframe::control;

namespace {

/// Residual of ë + kd ė + kp e at t, by central differences (step 1e-4: error ~1e-8 |e|·rate⁴).
double odeResidual(const SecondOrderDesign& d, double e0, double ed0, double t) {
  const double h = 1e-4;
  const double em = designedError(d, e0, ed0, t - h), e = designedError(d, e0, ed0, t),
               ep = designedError(d, e0, ed0, t + h);
  return (ep - 2 * e + em) / (h * h) + d.kd * (ep - em) / (2 * h) + d.kp * e;
}

}  // namespace

TEST_CASE("the exam's transients give Kp = (25, 50) and Kd = (10, 15)", "[regulation]") {
  // Exam Ex. 5a: a double pole at −5 (joint 1), poles −5 and −10 (joint 2).
  const SecondOrderDesign joint1 = designFromPoles(-5, -5);
  const SecondOrderDesign joint2 = designFromPoles(-5, -10);
  CHECK(joint1.kp == 25);
  CHECK(joint1.kd == 10);
  CHECK(joint1.repeated);
  CHECK(joint2.kp == 50);
  CHECK(joint2.kd == 15);
  CHECK_FALSE(joint2.repeated);
  CHECK(transientFormula(joint1, "e1(0)") == "e1(0)(1 + 5t)e^{-5t}");
  CHECK(transientFormula(joint2, "e2(0)") == "e2(0)(2e^{-5t} - e^{-10t})");
  for (double t = 0; t <= 3; t += 0.05) {
    // The exam's closed forms, e(0) = 0.9 and −1.0 (this task's initial errors), ė(0) = 0.
    CHECK(designedError(joint1, 0.9, 0, t) ==
          Approx(0.9 * (1 + 5 * t) * std::exp(-5 * t)).margin(1e-15));
    CHECK(designedError(joint2, -1.0, 0, t) ==
          Approx(-(2 * std::exp(-5 * t) - std::exp(-10 * t))).margin(1e-15));
  }
}

TEST_CASE("designed transients solve the error dynamics and meet the initial conditions",
          "[regulation]") {
  const SecondOrderDesign designs[] = {designFromPoles(-3, -3), designFromPoles(-2, -7),
                                       designFromDamping(0.4, 6), designFromDamping(1, 4),
                                       designFromGains(20, 3)};
  for (const auto& d : designs) {
    const double e0 = 0.7, ed0 = -1.3;
    CHECK(designedError(d, e0, ed0, 0) == Approx(e0).margin(1e-14));
    const double h = 1e-6;
    CHECK((designedError(d, e0, ed0, h) - designedError(d, e0, ed0, 0)) / h ==
          Approx(ed0).margin(1e-4));
    for (double t = 0.01; t < 2; t += 0.13) {
      CHECK(std::abs(odeResidual(d, e0, ed0, t)) < 1e-5);
    }
  }
}

TEST_CASE("zeta and omega_n map to kp = omega_n², kd = 2 zeta omega_n", "[regulation]") {
  const SecondOrderDesign d = designFromDamping(0.5, 10);
  CHECK(d.kp == Approx(100));
  CHECK(d.kd == Approx(10));
  CHECK_FALSE(d.realPoles());
  CHECK(d.p1.real() == Approx(-5));
  CHECK(std::abs(d.p1.imag()) == Approx(std::sqrt(75.0)));
  CHECK(designFromDamping(1, 4).repeated);
  CHECK(designFromDamping(1, 4).slowestRate() == Approx(4));
}

TEST_CASE("unstable or meaningless designs are refused", "[regulation]") {
  CHECK_THROWS_AS(designFromPoles(0.5, -1), std::invalid_argument);
  CHECK_THROWS_AS(designFromPoles(-1, 0), std::invalid_argument);
  CHECK_THROWS_AS(designFromDamping(-0.1, 3), std::invalid_argument);
  CHECK_THROWS_AS(designFromGains(10, 0), std::invalid_argument);
}
