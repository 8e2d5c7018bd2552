#pragma once
/// @file The samples of a campaign's design: deterministic for a given campaign and seed, on any
/// machine (the random numbers are drawn from std::mt19937_64's raw output, whose sequence the
/// C++ standard fixes, never from the library's distributions, whose algorithms it does not).

#include <cstdint>
#include <random>
#include <vector>

#include "taskframe/campaign/campaign.hpp"

namespace taskframe::campaign {

/// One sample: the value of each parameter, in the campaign's order.
using Sample = std::vector<Value>;

/// Every sample of the campaign, numbered 1… in this order.
/// - grid: the product of the parameters' values, the last parameter varying fastest;
/// - random: sample i's parameters drawn in order from one stream seeded with `seed`;
/// - latin-hypercube: for each parameter a random permutation π of 0…n−1 and
///   u_i = (π(i) + U_i)/n, so that exactly one sample lies in each stratum [k/n, (k+1)/n) of
///   every parameter's distribution function (McKay, Beckman & Conover, Technometrics 21, 1979).
std::vector<Sample> designSamples(const Campaign& campaign);

/// The uniform number generator of the designs.
class UniformStream {
 public:
  explicit UniformStream(std::uint64_t seed) : engine_(seed) {}
  /// A double in [0, 1) from the top 53 bits of one 64-bit draw.
  double next();
  /// An integer in [0, n), unbiased (rejection of the draws above the largest multiple of n).
  std::uint64_t below(std::uint64_t n);

 private:
  std::mt19937_64 engine_;
};

}  // namespace taskframe::campaign
