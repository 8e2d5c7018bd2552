#include "taskframe/control/gain_design.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace taskframe::control {
namespace {

std::string number(double x) {
  std::ostringstream out;
  out.precision(6);
  out << x;
  return out.str();
}

/// "e^{-5t}" for rate p = −5.
std::string exponential(double p) { return "e^{" + number(p) + "t}"; }

}  // namespace

SecondOrderDesign designFromPoles(double p1, double p2) {
  if (!(p1 < 0) || !(p2 < 0)) {
    throw std::invalid_argument("poles must be negative real numbers for a stable transient");
  }
  SecondOrderDesign d;
  // (s − p₁)(s − p₂) = s² − (p₁ + p₂) s + p₁ p₂.
  d.kd = -(p1 + p2);
  d.kp = p1 * p2;
  d.p1 = std::max(p1, p2);
  d.p2 = std::min(p1, p2);
  d.repeated = p1 == p2;
  return d;
}

SecondOrderDesign designFromDamping(double zeta, double omega_n) {
  if (!(zeta > 0) || !(omega_n > 0)) {
    throw std::invalid_argument("zeta and omega_n must be positive");
  }
  SecondOrderDesign d = designFromGains(omega_n * omega_n, 2 * zeta * omega_n);
  if (zeta == 1) {
    d.p1 = d.p2 = -omega_n;
    d.repeated = true;
  }
  return d;
}

SecondOrderDesign designFromGains(double kp, double kd) {
  if (!(kp > 0) || !(kd > 0)) throw std::invalid_argument("kp and kd must be positive");
  SecondOrderDesign d;
  d.kp = kp;
  d.kd = kd;
  const double discriminant = kd * kd - 4 * kp;
  if (discriminant > 0) {
    const double root = std::sqrt(discriminant);
    d.p1 = 0.5 * (-kd + root);
    d.p2 = 0.5 * (-kd - root);
  } else if (discriminant == 0) {
    d.p1 = d.p2 = -0.5 * kd;
    d.repeated = true;
  } else {
    const double omega = 0.5 * std::sqrt(-discriminant);
    d.p1 = {-0.5 * kd, omega};
    d.p2 = {-0.5 * kd, -omega};
  }
  return d;
}

double designedError(const SecondOrderDesign& d, double e0, double ed0, double t) {
  if (d.repeated) {
    // e = (e0 + (ė0 − p e0) t) e^{pt}.
    const double p = d.p1.real();
    return (e0 + (ed0 - p * e0) * t) * std::exp(p * t);
  }
  if (d.realPoles()) {
    // e = c1 e^{p1 t} + c2 e^{p2 t}, c1 + c2 = e0, p1 c1 + p2 c2 = ė0.
    const double p1 = d.p1.real(), p2 = d.p2.real();
    const double c1 = (ed0 - p2 * e0) / (p1 - p2);
    const double c2 = (p1 * e0 - ed0) / (p1 - p2);
    return c1 * std::exp(p1 * t) + c2 * std::exp(p2 * t);
  }
  // e = e^{σt} (e0 cos ωt + (ė0 − σ e0)/ω sin ωt).
  const double sigma = d.p1.real(), omega = std::abs(d.p1.imag());
  return std::exp(sigma * t) *
         (e0 * std::cos(omega * t) + (ed0 - sigma * e0) / omega * std::sin(omega * t));
}

std::string transientFormula(const SecondOrderDesign& d, const std::string& e0) {
  if (d.repeated) {
    const double p = d.p1.real();
    return e0 + "(1 + " + number(-p) + "t)" + exponential(p);
  }
  if (d.realPoles()) {
    const double p1 = d.p1.real(), p2 = d.p2.real();
    const double c1 = -p2 / (p1 - p2), c2 = p1 / (p1 - p2);  // per unit e(0), ė(0) = 0
    auto coefficient = [](double c) { return c == 1 ? std::string() : number(c); };
    return e0 + "(" + coefficient(c1) + exponential(p1) + (c2 < 0 ? " - " : " + ") +
           coefficient(std::abs(c2)) + exponential(p2) + ")";
  }
  const double sigma = d.p1.real(), omega = std::abs(d.p1.imag());
  return e0 + exponential(sigma) + "(cos " + number(omega) + "t + " + number(-sigma / omega) +
         " sin " + number(omega) + "t)";
}

}  // namespace taskframe::control
