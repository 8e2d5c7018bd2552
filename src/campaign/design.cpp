#include "taskframe/campaign/design.hpp"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <charconv>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

namespace taskframe::campaign {

std::vector<std::string> splitKeyPath(const std::string& key_path) {
  std::vector<std::string> segments;
  std::string segment;
  std::istringstream in(key_path);
  while (std::getline(in, segment, '.')) segments.push_back(segment);
  if (key_path.empty() || key_path.back() == '.') segments.emplace_back();
  return segments;
}

std::string exactText(double value) {
  char buf[32];
  const auto [end, error] = std::to_chars(buf, buf + sizeof buf, value);
  return error == std::errc() ? std::string(buf, end) : std::string("nan");
}

namespace {

Value numberValue(double x) { return {exactText(x), x}; }

/// The quantile of N(mean, sd²) truncated to [lo, hi]: Φ⁻¹ of Φ(lo') + u (Φ(hi') − Φ(lo')).
double truncatedNormalQuantile(const Distribution& d, double u) {
  const boost::math::normal_distribution<double> normal(d.mean, d.sd);
  const double c_lo = std::isfinite(d.lo) ? boost::math::cdf(normal, d.lo) : 0.0;
  const double c_hi = std::isfinite(d.hi) ? boost::math::cdf(normal, d.hi) : 1.0;
  const double c = c_lo + u * (c_hi - c_lo);
  // The extreme tails (c at 0 or 1 in double precision) are the bounds themselves.
  if (c <= 0.0) return d.lo;
  if (c >= 1.0) return d.hi;
  return std::clamp(boost::math::quantile(normal, c), d.lo, d.hi);
}

}  // namespace

std::vector<Value> Distribution::discreteValues() const {
  if (kind == Kind::kValues) return values;
  std::vector<Value> out;
  if (kind != Kind::kRange) return out;
  for (int k = 0; k < steps; ++k) {
    // The ends are written exactly as given, the inner points as lo + k h.
    const double x = k == steps - 1 ? hi : lo + k * (hi - lo) / (steps - 1);
    out.push_back(numberValue(x));
  }
  return out;
}

Value Distribution::quantile(double u) const {
  switch (kind) {
    case Kind::kUniform:
      return numberValue(lo + u * (hi - lo));
    case Kind::kLogUniform: {
      // log |x| uniform between log |lo| and log |hi|; both ends have one sign (a negative
      // interval is a force pushing from 1 to 100 N: lo = −100 at u = 0, hi = −1 at u = 1).
      const double sign = lo > 0 ? 1.0 : -1.0;
      const double a = std::log(sign * lo), b = std::log(sign * hi);
      return numberValue(sign * std::exp(a + u * (b - a)));
    }
    case Kind::kNormal:
      return numberValue(truncatedNormalQuantile(*this, u));
    case Kind::kValues:
    case Kind::kRange: {
      const std::vector<Value> all = discreteValues();
      const auto k = static_cast<std::size_t>(u * static_cast<double>(all.size()));
      return all[std::min(k, all.size() - 1)];
    }
  }
  return {};
}

double UniformStream::next() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

std::uint64_t UniformStream::below(std::uint64_t n) {
  const std::uint64_t limit =
      std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
  std::uint64_t x = engine_();
  while (x >= limit) x = engine_();
  return x % n;
}

namespace {

std::vector<Sample> gridSamples(const Campaign& c) {
  std::vector<std::vector<Value>> axes;
  for (const Parameter& p : c.parameters) axes.push_back(p.law.discreteValues());
  std::vector<Sample> samples;
  std::vector<std::size_t> index(axes.size(), 0);
  for (int s = 0; s < c.samples; ++s) {
    Sample sample;
    for (std::size_t d = 0; d < axes.size(); ++d) sample.push_back(axes[d][index[d]]);
    samples.push_back(std::move(sample));
    // Odometer: the last parameter fastest.
    for (std::size_t d = axes.size(); d-- > 0;) {
      if (++index[d] < axes[d].size()) break;
      index[d] = 0;
    }
  }
  return samples;
}

std::vector<Sample> randomSamples(const Campaign& c) {
  UniformStream stream(c.seed);
  std::vector<Sample> samples(static_cast<std::size_t>(c.samples));
  for (Sample& sample : samples) {
    for (const Parameter& p : c.parameters) sample.push_back(p.law.quantile(stream.next()));
  }
  return samples;
}

std::vector<Sample> latinHypercubeSamples(const Campaign& c) {
  UniformStream stream(c.seed);
  const auto n = static_cast<std::size_t>(c.samples);
  std::vector<Sample> samples(n);
  for (const Parameter& p : c.parameters) {
    // Fisher–Yates shuffle of the strata (Knuth, TAOCP vol. 2, §3.4.2, Algorithm P).
    std::vector<std::size_t> stratum(n);
    std::iota(stratum.begin(), stratum.end(), 0);
    for (std::size_t i = n; i-- > 1;) std::swap(stratum[i], stratum[stream.below(i + 1)]);
    for (std::size_t i = 0; i < n; ++i) {
      const double u = (static_cast<double>(stratum[i]) + stream.next()) / static_cast<double>(n);
      samples[i].push_back(p.law.quantile(u));
    }
  }
  return samples;
}

}  // namespace

std::vector<Sample> designSamples(const Campaign& campaign) {
  switch (campaign.design) {
    case Design::kGrid:
      return gridSamples(campaign);
    case Design::kRandom:
      return randomSamples(campaign);
    case Design::kLatinHypercube:
      return latinHypercubeSamples(campaign);
  }
  return {};
}

}  // namespace taskframe::campaign
