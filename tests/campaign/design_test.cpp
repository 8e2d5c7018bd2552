// The campaign designs (src/campaign/design.cpp): each checked against its definition, with the
// distribution functions written here independently of the quantiles the designs use.
#include "taskframe/campaign/design.hpp"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <set>
#include <vector>

#include "taskframe/campaign/campaign_reader.hpp"
#include "taskframe/yaml/reader.hpp"

using namespace taskframe;
using campaign::Campaign;
using campaign::Distribution;
using Kind = campaign::Distribution::Kind;

namespace {

Campaign readText(const std::string& text) {
  return campaign::readCampaign(yaml::Reader::fromString(text, "campaign.yaml"));
}

double number(const campaign::Value& v) {
  REQUIRE(v.number.has_value());
  return *v.number;
}

}  // namespace

TEST_CASE("A grid is the full product of its values, each combination once, the last fastest") {
  const Campaign c = readText(
      "kind: campaign\nname: g\nbase: t.yaml\ndesign: grid\nvary:\n"
      "  a: {values: [1, 2, 3]}\n  b: {range: {from: 0, to: 1, steps: 4}}\n"
      "  c: {values: [x, y]}\n");
  const auto samples = campaign::designSamples(c);
  REQUIRE(samples.size() == 3 * 4 * 2);
  std::set<std::string> combos;
  for (const auto& s : samples) combos.insert(s[0].text + "|" + s[1].text + "|" + s[2].text);
  CHECK(combos.size() == samples.size());
  CHECK(samples[0][2].text == "x");
  CHECK(samples[1][2].text == "y");
  CHECK(samples[1][1].text == samples[0][1].text);
  // The range's points: from + k (to − from)/(steps − 1), both ends included.
  std::set<double> b;
  for (const auto& s : samples) b.insert(number(s[1]));
  CHECK(b == std::set<double>{0.0, 1.0 / 3, 2.0 / 3, 1.0});
}

TEST_CASE("A Latin hypercube puts exactly one sample in each stratum of every parameter") {
  const int n = 64;
  const Campaign c = readText(
      "kind: campaign\nname: l\nbase: t.yaml\ndesign: latin-hypercube\nsamples: 64\nseed: 7\n"
      "vary:\n  u: {uniform: [-100, -1]}\n  m: {log-uniform: [0.05, 5.0]}\n"
      "  s: {normal: {mean: 0.05, sd: 0.02, min: 0}}\n  k: {values: [a, b, c, d]}\n"
      "  g: {log-uniform: [-100, -1]}\n");
  const auto samples = campaign::designSamples(c);
  REQUIRE(samples.size() == static_cast<std::size_t>(n));
  // Each parameter's distribution function F, written from its definition.
  const boost::math::normal_distribution<double> normal(0.05, 0.02);
  const double c0 = boost::math::cdf(normal, 0.0);
  const auto F = [&](int d, double x) {
    switch (d) {
      case 0:
        return (x + 100) / 99;
      case 1:
        return std::log(x / 0.05) / std::log(5.0 / 0.05);
      case 4:  // log |x| uniform from |−100| down to |−1|: F(−100) = 0, F(−1) = 1
        return 1 - std::log(-x) / std::log(100.0);
      default:
        return (boost::math::cdf(normal, x) - c0) / (1 - c0);  // truncated at 0
    }
  };
  std::vector<std::vector<int>> order(5);
  for (int d : {0, 1, 2, 4}) {
    std::set<int> strata;
    for (const auto& s : samples) {
      strata.insert(static_cast<int>(std::floor(F(d, number(s[d])) * n)));
      order[d].push_back(static_cast<int>(std::floor(F(d, number(s[d])) * n)));
    }
    INFO("parameter " << d);
    CHECK(strata.size() == static_cast<std::size_t>(n));
    CHECK(*strata.begin() == 0);
    CHECK(*strata.rbegin() == n - 1);
  }
  // Each parameter has its own permutation of the strata (not the samples' order, nor another's).
  CHECK(order[0] != order[1]);
  CHECK(order[1] != order[2]);
  CHECK(!std::is_sorted(order[0].begin(), order[0].end()));
  // A discrete law of 4 values over 64 strata: each value exactly 16 times.
  std::map<std::string, int> count;
  for (const auto& s : samples) ++count[s[3].text];
  CHECK(count == std::map<std::string, int>{{"a", 16}, {"b", 16}, {"c", 16}, {"d", 16}});
  // The truncation holds.
  for (const auto& s : samples) CHECK(number(s[2]) >= 0.0);
}

TEST_CASE("Random designs repeat for a seed, differ between seeds and cover their law") {
  const auto text = [](int seed) {
    return "kind: campaign\nname: r\nbase: t.yaml\ndesign: random\nsamples: 2000\nseed: " +
           std::to_string(seed) +
           "\nvary:\n  u: {uniform: [2, 4]}\n  n: {normal: {mean: 1, sd: 0.5}}\n";
  };
  const auto a = campaign::designSamples(readText(text(1)));
  const auto b = campaign::designSamples(readText(text(1)));
  const auto other = campaign::designSamples(readText(text(2)));
  REQUIRE(a.size() == 2000);
  int same = 0, differ = 0;
  double sum_u = 0, sum_n = 0, sum_n2 = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    same += a[i][0].text == b[i][0].text && a[i][1].text == b[i][1].text;
    differ += a[i][0].text != other[i][0].text;
    const double u = number(a[i][0]), x = number(a[i][1]);
    CHECK((u >= 2 && u < 4));
    sum_u += u;
    sum_n += x;
    sum_n2 += x * x;
  }
  CHECK(same == 2000);
  CHECK(differ == 2000);
  // Sample means within 4 standard errors of the law's (uniform: sd 2/√12; normal: 0.5).
  const double m = 2000;
  CHECK(std::abs(sum_u / m - 3.0) < 4 * (2 / std::sqrt(12.0)) / std::sqrt(m));
  CHECK(std::abs(sum_n / m - 1.0) < 4 * 0.5 / std::sqrt(m));
  CHECK(std::abs(std::sqrt(sum_n2 / m - (sum_n / m) * (sum_n / m)) - 0.5) < 0.05);
}

TEST_CASE("A sampled number is written so that reading it back gives the same double") {
  for (double x :
       {0.1, 1.0 / 3, -14.0, 6.02214076e23, 2.2250738585072014e-308, 0.05000000000000001}) {
    const std::string text = campaign::exactText(x);
    CHECK(std::stod(text) == x);
  }
  CHECK(campaign::exactText(0.1) == "0.1");
  CHECK(campaign::exactText(-14.0) == "-14");
}

TEST_CASE("The campaign reader refuses what it cannot run, at the line and column") {
  const auto error = [](const std::string& text) {
    try {
      readText(text);
    } catch (const yaml::SpecError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string head = "kind: campaign\nname: e\nbase: t.yaml\n";
  CHECK(error(head + "design: grid\nvary:\n  a: {uniform: [0, 1]}\n") ==
        "campaign.yaml:6:6: error: a grid needs values: or range: for 'a'");
  CHECK(error(head + "design: random\nsamples: 3\nvary:\n  a: {uniform: [0, 1]}\n") ==
        "campaign.yaml:4:9: error: a random or latin-hypercube design needs seed: (runs repeat "
        "exactly)");
  CHECK(
      error(head + "design: grid\nsamples: 3\nvary:\n  a: {values: [1]}\n") ==
      "campaign.yaml:5:10: error: a grid has no samples: key (it runs the product of its values)");
  CHECK(error(head + "design: random\nsamples: 3\nseed: 1\nvary:\n  a: {uniform: [1, 0]}\n") ==
        "campaign.yaml:8:16: error: uniform needs [low, high] with low < high");
  CHECK(error(head + "design: random\nsamples: 3\nseed: 1\nvary:\n  a: {log-uniform: [0, 1]}\n") ==
        "campaign.yaml:8:20: error: log-uniform needs both ends of one sign: 0 < low < high or "
        "low < high < 0");
  CHECK(error(head + "design: random\nsamples: 3\nseed: 1\nvary:\n  a: {log-uniform: [-1, 2]}\n") ==
        "campaign.yaml:8:20: error: log-uniform needs both ends of one sign: 0 < low < high or "
        "low < high < 0");
  CHECK(error(head + "design: random\nsamples: 3\nseed: 1\nvary:\n  a: {poisson: 3}\n") ==
        "campaign.yaml:8:7: error: unknown key 'poisson' in a varied parameter (allowed: uniform, "
        "log-uniform, normal, values, range)");
  CHECK(error(head + "design: random\nsamples: 3\nseed: 1\nvary:\n  a..b: {values: [1]}\n") ==
        "campaign.yaml:8:3: error: 'a..b' has an empty segment");
  CHECK(error(head + "design: grid\nvary:\n  a: {range: {from: 0, to: 1, steps: 1}}\n") ==
        "campaign.yaml:6:38: error: steps must be at least 2 (from and to are both included)");
}
