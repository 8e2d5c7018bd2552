#include "taskframe/campaign/campaign_reader.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "taskframe/yaml/reader.hpp"

namespace taskframe::campaign {
namespace {

using Kind = Distribution::Kind;

/// `[lo, hi]` with lo < hi.
void readInterval(const yaml::Reader& r, const YAML::Node& node, std::string_view what,
                  Distribution& law) {
  const Eigen::VectorXd v = r.vector(node, what, 2);
  if (!(v[0] < v[1])) r.fail(node, std::string(what) + " needs [low, high] with low < high");
  law.lo = v[0];
  law.hi = v[1];
}

Distribution readLaw(const yaml::Reader& r, const YAML::Node& node) {
  r.expectKeys(node, "a varied parameter", {"uniform", "log-uniform", "normal", "values", "range"});
  if (node.size() != 1) {
    r.fail(node, "a varied parameter has one law: uniform, log-uniform, normal, values or range");
  }
  const std::string name = node.begin()->first.Scalar();  // expectKeys: a known word
  const YAML::Node body = node.begin()->second;
  Distribution law;
  if (name == "uniform") {
    law.kind = Kind::kUniform;
    readInterval(r, body, "uniform", law);
  } else if (name == "log-uniform") {
    law.kind = Kind::kLogUniform;
    readInterval(r, body, "log-uniform", law);
    if (!(law.lo > 0 || law.hi < 0))
      r.fail(body, "log-uniform needs both ends of one sign: 0 < low < high or low < high < 0");
  } else if (name == "normal") {
    law.kind = Kind::kNormal;
    r.expectKeys(body, "normal", {"mean", "sd", "min", "max"});
    law.mean = r.number(r.require(body, "mean", "normal"), "mean");
    law.sd = r.positive(r.require(body, "sd", "normal"), "sd");
    law.lo = -std::numeric_limits<double>::infinity();
    law.hi = std::numeric_limits<double>::infinity();
    if (auto lo = r.optional(body, "min")) law.lo = r.number(*lo, "min");
    if (auto hi = r.optional(body, "max")) law.hi = r.number(*hi, "max");
    if (!(law.lo < law.hi)) r.fail(body, "normal needs min < max");
  } else if (name == "values") {
    law.kind = Kind::kValues;
    if (!body.IsSequence() || body.size() == 0) r.fail(body, "values needs a non-empty list");
    for (const YAML::Node& v : body) {
      if (!v.IsScalar()) r.fail(v, "each of values must be a number, a word or true/false");
      Value value{v.Scalar(), std::nullopt};
      double number = 0.0;
      if (YAML::convert<double>::decode(v, number) && std::isfinite(number)) {
        value.number = number;
      }
      law.values.push_back(std::move(value));
    }
  } else {
    law.kind = Kind::kRange;
    r.expectKeys(body, "range", {"from", "to", "steps"});
    law.lo = r.number(r.require(body, "from", "range"), "from");
    law.hi = r.number(r.require(body, "to", "range"), "to");
    const YAML::Node steps = r.require(body, "steps", "range");
    law.steps = r.integer(steps, "steps");
    if (law.steps < 2) r.fail(steps, "steps must be at least 2 (from and to are both included)");
    if (!(law.lo != law.hi)) r.fail(body, "range needs from != to");
  }
  return law;
}

Design readDesign(const yaml::Reader& r, const YAML::Node& node) {
  const std::string d = r.choice(node, "design", {"grid", "random", "latin-hypercube"});
  if (d == "grid") return Design::kGrid;
  return d == "random" ? Design::kRandom : Design::kLatinHypercube;
}

}  // namespace

Campaign readCampaign(const yaml::Reader& r) {
  const YAML::Node& root = r.root();
  r.expectKeys(root, "the campaign", {"kind", "name", "base", "design", "samples", "seed", "vary"});
  Campaign c;
  c.file = r.path();
  c.name = r.string(r.require(root, "name", "the campaign"), "name");
  const YAML::Node base = r.require(root, "base", "the campaign");
  c.base = r.relativePath(base, "base");
  c.base_mark = r.mark(base);
  const YAML::Node design = r.require(root, "design", "the campaign");
  c.design = readDesign(r, design);

  const std::optional<YAML::Node> samples = r.optional(root, "samples");
  const std::optional<YAML::Node> seed = r.optional(root, "seed");
  if (c.design == Design::kGrid) {
    if (samples) r.fail(*samples, "a grid has no samples: key (it runs the product of its values)");
    if (seed) r.fail(*seed, "a grid has no seed: key (nothing in it is random)");
  } else {
    if (!samples) r.fail(design, "a random or latin-hypercube design needs samples:");
    if (!seed)
      r.fail(design, "a random or latin-hypercube design needs seed: (runs repeat exactly)");
    c.samples = r.integer(*samples, "samples");
    if (c.samples < 1) r.fail(*samples, "samples must be at least 1");
    const int s = r.integer(*seed, "seed");
    if (s < 0) r.fail(*seed, "seed must be a whole number >= 0");
    c.seed = static_cast<std::uint64_t>(s);
  }

  const YAML::Node vary = r.require(root, "vary", "the campaign");
  if (!vary.IsMap() || vary.size() == 0) r.fail(vary, "vary needs a map of key paths to laws");
  for (const auto& entry : vary) {
    Parameter p;
    if (!entry.first.IsScalar())
      r.fail(entry.first, "a key path must be a word, not a list or a map");
    p.key_path = entry.first.Scalar();
    p.key_mark = r.mark(entry.first);
    for (const Parameter& earlier : c.parameters) {
      if (earlier.key_path == p.key_path)
        r.fail(entry.first, "'" + p.key_path + "' is varied twice");
    }
    for (const std::string& segment : splitKeyPath(p.key_path)) {
      if (segment.empty()) r.fail(entry.first, "'" + p.key_path + "' has an empty segment");
    }
    p.law = readLaw(r, entry.second);
    p.law_mark = r.mark(entry.second);
    if (c.design == Design::kGrid && !p.law.isDiscrete()) {
      r.fail(entry.second, "a grid needs values: or range: for '" + p.key_path + "'");
    }
    c.parameters.push_back(std::move(p));
  }
  if (c.design == Design::kGrid) {
    double product = 1.0;
    for (const Parameter& p : c.parameters)
      product *= static_cast<double>(p.law.discreteValues().size());
    if (product > 1e6) r.fail(vary, "the grid has more than a million samples");
    c.samples = static_cast<int>(product);
  }
  return c;
}

Campaign readCampaign(const std::filesystem::path& file) {
  return readCampaign(yaml::Reader::load(file));
}

}  // namespace taskframe::campaign
