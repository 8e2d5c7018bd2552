#pragma once
/// @file The payload's mass identified in contact (docs/hybrid-control.md, "Identifying the
/// payload's mass"). Where the contact transmits no force (its natural constraints f_i = 0: a
/// frictionless plane's tangent directions), the wrench estimate's force is the model's error in
/// the payload's inertial force, r = (m̂ + δm − m) P a: each sample in which the arm accelerates
/// the payload along the contact measures m − m̂. Allocation-free; never throws.

#include <Eigen/Core>

namespace taskframe::control {

class PayloadMassFit {
 public:
  /// m²/s⁴: the weight of the prior δm = 0, (1 m/s²)² over 10 samples. Until the path has
  /// accelerated the payload about that much, the fit stays near the model.
  static constexpr double kPrior = 10.0;

  /// The fitted mass never goes below this fraction of the model's (m̂ + δm ≥ 0.1 m̂).
  static constexpr double kMinMassFraction = 0.1;

  /// `model_mass` (kg, > 0): m̂. The correction never takes the mass below kMinMassFraction of it.
  explicit PayloadMassFit(double model_mass) : model_mass_(model_mass) {}

  void reset() { correction_ = sum_ya_ = sum_aa_ = 0; }

  /// One sample: `residual` the estimate's force in the untransmitted directions (N, W; the
  /// payload's force on the environment there, computed with m̂ + correction()), `accel` the
  /// payload's acceleration projected on the same directions (m/s², W). Weighted least squares
  /// of y = δm − (r · a) / |a|² = m − m̂, weights |a|².
  void add(const Eigen::Vector3d& residual, const Eigen::Vector3d& accel);

  /// δm = m − m̂ as fitted so far (kg).
  double correction() const { return correction_; }
  /// m̂ + δm: the payload's mass as identified so far (kg).
  double mass() const { return model_mass_ + correction_; }
  /// Σ |a|² of the samples so far (m²/s⁴). Were every residual exact, δm would be
  /// (m − m̂) · weight / (weight + kPrior): the prior's share is what is not yet identified.
  double weight() const { return sum_aa_; }

 private:
  double model_mass_;
  double correction_ = 0;  // kg
  double sum_ya_ = 0;      // Σ y |a|², kg·m²/s⁴
  double sum_aa_ = 0;      // Σ |a|², m²/s⁴
};

}  // namespace taskframe::control
