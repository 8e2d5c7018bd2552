#pragma once
/// @file Gains of a decoupled second-order error dynamics ë + k_d ė + k_p e = 0 from the
/// transient one wants (Siciliano et al., Robotics, §8.5.2; the exam's Ex. 5a): from its two
/// poles, from (ζ, ω_n), or given directly, and the closed-form error e(t) that results.

#include <complex>
#include <string>

namespace taskframe::control {

/// One axis of the design: s² + k_d s + k_p = (s − p₁)(s − p₂).
struct SecondOrderDesign {
  double kp = 0;                ///< 1/s² (times the axis's inertia when used as a torque gain)
  double kd = 0;                ///< 1/s
  std::complex<double> p1, p2;  ///< closed-loop poles, 1/s; p1 is the slower one when real
  bool repeated = false;        ///< p1 == p2 (critically damped)

  bool realPoles() const { return p1.imag() == 0 && p2.imag() == 0; }
  /// Rate of the slowest mode, 1/s: −max Re(p).
  double slowestRate() const { return -std::max(p1.real(), p2.real()); }
};

/// From two real poles (1/s). Throws std::invalid_argument unless both are < 0.
SecondOrderDesign designFromPoles(double p1, double p2);
/// From damping ratio ζ > 0 and natural frequency ω_n > 0 (rad/s): k_p = ω_n², k_d = 2ζω_n.
SecondOrderDesign designFromDamping(double zeta, double omega_n);
/// From k_p > 0, k_d > 0 (the poles follow).
SecondOrderDesign designFromGains(double kp, double kd);

/// The closed-form solution of ë + k_d ė + k_p e = 0 with e(0) = e0, ė(0) = ed0, at t ≥ 0.
double designedError(const SecondOrderDesign& design, double e0, double ed0, double t);

/// The transient as text for e(0) = e0 symbol and ė(0) = 0, e.g. "e1(0)(1 + 5t)e^{-5t}" or
/// "e2(0)(2e^{-5t} - e^{-10t})" (the exam's notation).
std::string transientFormula(const SecondOrderDesign& design, const std::string& e0_symbol);

}  // namespace taskframe::control
