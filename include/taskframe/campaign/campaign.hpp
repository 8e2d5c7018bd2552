#pragma once
/// @file A campaign (`kind: campaign`, docs/campaigns.md): one base task file and the parameters
/// that vary over its samples. Plain structs; campaign_reader.hpp reads them from YAML.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "taskframe/yaml/spec_error.hpp"

namespace taskframe::campaign {

/// How a sample is drawn (docs/campaigns.md, "Designs").
enum class Design {
  kGrid,            ///< the full product of every parameter's values
  kRandom,          ///< each parameter drawn independently
  kLatinHypercube,  ///< one sample in each of `samples` equal-probability strata per parameter
};

/// A value a parameter takes: its text as it is written into the task file, and its number
/// when it is one (for plots).
struct Value {
  std::string text;
  std::optional<double> number;
};

/// The law of one varied parameter.
struct Distribution {
  enum class Kind {
    kUniform,     ///< [lo, hi]
    kLogUniform,  ///< log |x| uniform between log |lo| and log |hi|; 0 < lo < hi or lo < hi < 0
    kNormal,      ///< N(mean, sd²) truncated to [lo, hi] (either may be infinite)
    kValues,      ///< one of `values`, equally likely
    kRange,       ///< `steps` evenly spaced numbers from lo to hi (both included)
  };
  Kind kind = Kind::kUniform;
  double lo = 0.0;
  double hi = 0.0;
  double mean = 0.0;
  double sd = 0.0;
  int steps = 0;
  std::vector<Value> values;  ///< kValues only

  /// True for the laws a grid can enumerate (values and range).
  bool isDiscrete() const { return kind == Kind::kValues || kind == Kind::kRange; }
  /// The discrete laws' values in order (range: lo + k (hi − lo)/(steps − 1)).
  std::vector<Value> discreteValues() const;
  /// The inverse of the law's distribution function at u ∈ [0, 1): the value a uniform draw u
  /// maps to (discrete laws: value ⌊u n⌋).
  Value quantile(double u) const;
};

/// One `vary:` entry: a dotted key path into the base file and its law.
struct Parameter {
  std::string key_path;  ///< e.g. `scene.payload.mass`; integer segments index sequences
  Distribution law;
  yaml::Mark key_mark;  ///< where the key path is written in the campaign file
  yaml::Mark law_mark;  ///< where its law is written
};

struct Campaign {
  std::string name;
  std::filesystem::path file;  ///< the campaign file
  std::filesystem::path base;  ///< the base task file (resolved against the campaign's folder)
  yaml::Mark base_mark;
  Design design = Design::kGrid;
  int samples = 0;  ///< random and latin-hypercube; the grid's product otherwise
  std::uint64_t seed = 0;
  std::vector<Parameter> parameters;
};

/// The key path split at its dots.
std::vector<std::string> splitKeyPath(const std::string& key_path);

/// Writes a number so that reading it back gives the same double (the shortest such text).
std::string exactText(double value);

}  // namespace taskframe::campaign
