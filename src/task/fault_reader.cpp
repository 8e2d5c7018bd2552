// readFaults: the `faults:` section → FaultSpec list (issue 16; docs/task-language.md, "Faults").
#include "fault_reader.hpp"

#include <string>

namespace taskframe::task {
namespace {

using yaml::Reader;
using Type = FaultSpec::Type;

struct TypeEntry {
  std::string_view name;
  Type type;
};
constexpr TypeEntry kTypes[] = {
    {"sensor-dropout", Type::kSensorDropout},
    {"sensor-nan", Type::kSensorNaN},
    {"sensor-spike", Type::kSensorSpike},
    {"sensor-saturation", Type::kSensorSaturation},
    {"delay", Type::kDelay},
    {"encoder-noise", Type::kEncoderNoise},
    {"payload-slip", Type::kPayloadSlip},
    {"obstacle", Type::kObstacle},
    {"plane-drop", Type::kPlaneDrop},
};

/// The keys an entry of `type` may have besides `type` and `at`.
std::vector<std::string> keysOf(Type type) {
  switch (type) {
    case Type::kSensorDropout:
    case Type::kSensorNaN:
      return {"duration"};
    case Type::kSensorSpike:
      return {"value"};
    case Type::kSensorSaturation:
      return {"limit", "duration"};
    case Type::kDelay:
      return {"cycles", "duration"};
    case Type::kEncoderNoise:
      return {"sd", "seed", "duration"};
    case Type::kPayloadSlip:
      return {};
    case Type::kObstacle:
      return {"position", "size"};
    case Type::kPlaneDrop:
      return {"depth"};
  }
  return {};
}

Type readType(const Reader& r, const YAML::Node& node) {
  const std::string t =
      r.choice(node, "fault type",
               {"sensor-dropout", "sensor-nan", "sensor-spike", "sensor-saturation", "delay",
                "encoder-noise", "payload-slip", "obstacle", "plane-drop"});
  for (const TypeEntry& e : kTypes)
    if (e.name == t) return e.type;
  r.fail(node, "unknown fault type '" + t + "'");
}

/// A vector of positive numbers (edges, limits).
template <int N>
Eigen::Matrix<double, N, 1> positiveVector(const Reader& r, const YAML::Node& node,
                                           const std::string& what) {
  const Eigen::VectorXd v = r.vector(node, what, N);
  for (int i = 0; i < N; ++i) {
    if (!(v[i] > 0)) r.fail(node[i], what + " entries must be positive");
  }
  return v;
}

/// The fields of one entry's type (its keys are already checked).
void readFields(const Reader& r, const YAML::Node& n, FaultSpec& f, const std::string& where) {
  if (auto d = r.optional(n, "duration")) f.duration = r.nonNegative(*d, where + " duration");
  switch (f.type) {
    case Type::kSensorDropout:
    case Type::kSensorNaN:
      f.duration = r.nonNegative(r.require(n, "duration", where), where + " duration");
      break;
    case Type::kSensorSpike:
      f.value = r.vector(r.require(n, "value", where), where + " value", 6);
      break;
    case Type::kSensorSaturation:
      f.limit = positiveVector<6>(r, r.require(n, "limit", where), where + " limit");
      break;
    case Type::kDelay: {
      const YAML::Node c = r.require(n, "cycles", where);
      f.cycles = r.integer(c, where + " cycles");
      if (f.cycles < 0) r.fail(c, where + " cycles must not be negative");
      if (f.cycles > FaultSpec::kMaxDelayCycles) {
        r.fail(c, where + " cycles " + std::to_string(f.cycles) + " is more than the " +
                      std::to_string(FaultSpec::kMaxDelayCycles) + " the delay line holds");
      }
      break;
    }
    case Type::kEncoderNoise:
      f.sd = r.nonNegative(r.require(n, "sd", where), where + " sd");
      if (auto s = r.optional(n, "seed")) {
        const int seed = r.integer(*s, where + " seed");
        if (seed < 0) r.fail(*s, where + " seed must not be negative");
        f.seed = static_cast<unsigned long long>(seed);
      }
      break;
    case Type::kPayloadSlip:
      break;
    case Type::kObstacle:
      f.position = r.vector3(r.require(n, "position", where), where + " position");
      f.size = positiveVector<3>(r, r.require(n, "size", where), where + " size");
      break;
    case Type::kPlaneDrop:
      f.depth = 0.01;
      if (auto d = r.optional(n, "depth")) f.depth = r.positive(*d, where + " depth");
      break;
  }
}

FaultSpec readFault(const Reader& r, const YAML::Node& n, std::size_t index) {
  const std::string where = "fault " + std::to_string(index + 1);
  if (!n.IsMap()) r.fail(n, where + " must be a map {type: …, at: …}");
  FaultSpec f;
  f.type = readType(r, r.require(n, "type", where));
  const std::string typed = where + " (" + std::string(faultTypeName(f.type)) + ")";
  std::vector<std::string> keys = keysOf(f.type);
  keys.push_back("type");
  keys.push_back("at");
  r.expectKeys(n, typed, keys);
  f.at = r.nonNegative(r.require(n, "at", typed), typed + " at");
  f.line = r.mark(n).line;
  readFields(r, n, f, typed);
  return f;
}

}  // namespace

std::string_view faultTypeName(FaultSpec::Type type) {
  for (const TypeEntry& e : kTypes)
    if (e.type == type) return e.name;
  return "?";
}

std::vector<FaultSpec> readFaults(const Reader& r, const YAML::Node& root) {
  std::vector<FaultSpec> out;
  const auto list = r.optional(root, "faults");
  if (!list) return out;
  if (!list->IsSequence()) r.fail(*list, "faults must be a list of {type: …, at: …} entries");
  for (std::size_t i = 0; i < list->size(); ++i) out.push_back(readFault(r, (*list)[i], i));
  return out;
}

}  // namespace taskframe::task
