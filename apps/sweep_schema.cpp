// A campaign's key paths against the base kind's JSON Schema (schema/*.schema.json, embedded):
// the path must lead somewhere in the language, and every value its law can take must have a
// type and lie within the bounds the schema gives there.
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "sweep.hpp"
#include "taskframe/task/describe.hpp"

namespace taskframe::app {

const std::vector<std::pair<std::string_view, std::string_view>>&
embeddedSchemas();  // schema_command

namespace {

using campaign::Distribution;
using campaign::Parameter;

/// What a schema says about the value at the end of a key path.
struct Leaf {
  std::vector<std::string> types;  ///< "number", "integer", "string", "boolean", … (empty: any)
  std::vector<std::string> words;  ///< const / enum values
  double minimum = -std::numeric_limits<double>::infinity();
  double maximum = std::numeric_limits<double>::infinity();
  bool exclusive_minimum = false;
  bool exclusive_maximum = false;

  bool has(std::string_view type) const {
    for (const std::string& t : types) {
      if (t == type) return true;
    }
    return false;
  }
  bool acceptsAny() const { return types.empty() && words.empty(); }
  bool numeric() const { return acceptsAny() || has("number") || has("integer"); }
  bool inBounds(double x) const {
    return (exclusive_minimum ? x > minimum : x >= minimum) &&
           (exclusive_maximum ? x < maximum : x <= maximum);
  }
  bool accepts(const campaign::Value& v) const {
    if (acceptsAny()) return true;
    for (const std::string& w : words) {
      if (w == v.text) return true;
    }
    if (v.number) {
      const bool integral = std::floor(*v.number) == *v.number;
      if ((has("number") || (has("integer") && integral)) && inBounds(*v.number)) return true;
    }
    if (has("boolean") && (v.text == "true" || v.text == "false")) return true;
    return has("string") && !v.number;
  }
  std::string bounds() const {
    std::string out;
    if (std::isfinite(minimum))
      out += (exclusive_minimum ? "> " : ">= ") + task::formatNumber(minimum);
    if (std::isfinite(maximum)) {
      out += (out.empty() ? "" : " and ") + std::string(exclusive_maximum ? "< " : "<= ") +
             task::formatNumber(maximum);
    }
    return out;
  }
};

class SchemaWalker {
 public:
  explicit SchemaWalker(const YAML::Node& root) : root_(root) {}

  /// Every leaf the key path reaches (several through oneOf); empty: no such path.
  std::vector<Leaf> leaves(const std::vector<std::string>& path) const {
    std::vector<Leaf> out;
    walk(root_, path, 0, out, 0);
    return out;
  }

 private:
  YAML::Node resolve(const YAML::Node& schema) const {
    if (!schema.IsMap() || !schema["$ref"]) return schema;
    const std::string ref = schema["$ref"].as<std::string>();
    const std::string prefix = "#/$defs/";
    if (ref.rfind(prefix, 0) != 0) return YAML::Node();
    return root_["$defs"][ref.substr(prefix.size())];
  }

  void walk(const YAML::Node& node, const std::vector<std::string>& path, std::size_t at,
            std::vector<Leaf>& out, int depth) const {
    const YAML::Node schema = resolve(node);
    if (!schema.IsDefined() || depth > 64) return;
    if (schema.IsScalar()) {  // `true` accepts anything, `false` nothing
      if (schema.as<std::string>() == "true") out.push_back(Leaf{});
      return;
    }
    if (!schema.IsMap()) return;
    if (const YAML::Node one_of = schema["oneOf"]) {
      for (const YAML::Node& branch : one_of) walk(branch, path, at, out, depth + 1);
      return;
    }
    if (at == path.size()) {
      out.push_back(leaf(schema));
      return;
    }
    const std::string& key = path[at];
    if (const YAML::Node properties = schema["properties"]; properties && properties[key]) {
      walk(properties[key], path, at + 1, out, depth + 1);
    } else if (const YAML::Node extra = schema["additionalProperties"]; extra && extra.IsMap()) {
      walk(extra, path, at + 1, out, depth + 1);
    } else if (const YAML::Node items = schema["items"];
               items && !key.empty() && key.find_first_not_of("0123456789") == std::string::npos) {
      walk(items, path, at + 1, out, depth + 1);
    } else if (!schema["properties"] && !schema["items"] && !schema["additionalProperties"]) {
      out.push_back(Leaf{});  // a free-form map or list: the kind's reader is the check
    }
  }

  static Leaf leaf(const YAML::Node& schema) {
    Leaf l;
    if (const YAML::Node type = schema["type"]) {
      if (type.IsSequence()) {
        for (const YAML::Node& t : type) l.types.push_back(t.as<std::string>());
      } else {
        l.types.push_back(type.as<std::string>());
      }
    }
    if (const YAML::Node c = schema["const"]) l.words.push_back(c.as<std::string>());
    if (const YAML::Node e = schema["enum"]) {
      for (const YAML::Node& w : e) l.words.push_back(w.as<std::string>());
    }
    if (const YAML::Node m = schema["minimum"]) l.minimum = m.as<double>();
    if (const YAML::Node m = schema["exclusiveMinimum"]) {
      l.minimum = m.as<double>();
      l.exclusive_minimum = true;
    }
    if (const YAML::Node m = schema["maximum"]) l.maximum = m.as<double>();
    if (const YAML::Node m = schema["exclusiveMaximum"]) {
      l.maximum = m.as<double>();
      l.exclusive_maximum = true;
    }
    return l;
  }

  YAML::Node root_;
};

YAML::Node kindSchema(std::string_view kind) {
  for (const auto& [name, text] : embeddedSchemas()) {
    if (name == kind) return YAML::Load(std::string(text));
  }
  return YAML::Node();
}

/// The text of what `leaves` accept, for messages.
std::string accepted(const std::vector<Leaf>& leaves) {
  std::string out;
  for (const Leaf& l : leaves) {
    std::string one;
    for (const std::string& t : l.types) one.append(one.empty() ? "" : " or ").append(t);
    for (const std::string& w : l.words)
      one.append(one.empty() ? "'" : " or '").append(w).append("'");
    if (!l.bounds().empty()) one.append(" ").append(l.bounds());
    if (!one.empty()) out.append(out.empty() ? "" : "; or ").append(one);
  }
  return out.empty() ? "a map or a list" : out;
}

/// Throws a SpecError at `mark` whose message is the parts written one after the other (a stream:
/// GCC 12 reports false -Wrestrict overlaps in long chains of string +).
template <class... Parts>
[[noreturn]] void failAt(const yaml::Mark& mark, const Parts&... parts) {
  std::ostringstream message;
  (message << ... << parts);
  throw yaml::SpecError(mark, message.str());
}

/// A continuous law (uniform, log-uniform, normal) takes every number of [lo, hi].
void checkInterval(const Parameter& p, const std::vector<Leaf>& leaves) {
  const Distribution& law = p.law;
  bool numeric = false, integer_only = true;
  for (const Leaf& l : leaves) {
    numeric = numeric || l.numeric();
    integer_only = integer_only && !l.acceptsAny() && !l.has("number");
  }
  if (!numeric) {
    failAt(p.law_mark, "'", p.key_path, "' is not a number in the base file's language (it takes ",
           accepted(leaves), ")");
  }
  if (integer_only) {
    failAt(p.law_mark, "'", p.key_path,
           "' is a whole number: give it values: or a range: with whole steps");
  }
  for (const Leaf& l : leaves) {
    if (!(l.acceptsAny() || l.has("number"))) continue;
    if (l.inBounds(law.lo) && l.inBounds(law.hi)) return;
  }
  failAt(p.law_mark, "the law of '", p.key_path, "' takes values in [", task::formatNumber(law.lo),
         ", ", task::formatNumber(law.hi), "], which crosses the bound of the language (",
         accepted(leaves), ")",
         std::isfinite(law.lo) && std::isfinite(law.hi) ? "" : "; give the normal min: and max:");
}

}  // namespace

void checkAgainstSchema(const Parameter& p, std::string_view kind) {
  const YAML::Node schema = kindSchema(kind);
  if (!schema.IsDefined()) return;  // a kind without a schema: its reader is the only check
  const std::vector<Leaf> leaves = SchemaWalker(schema).leaves(campaign::splitKeyPath(p.key_path));
  if (leaves.empty()) {
    failAt(p.key_mark, "'", p.key_path, "' is not a key path of a ", kind,
           " task (see `taskframe schema ", kind, "`)");
  }
  if (!p.law.isDiscrete()) return checkInterval(p, leaves);
  for (const campaign::Value& v : p.law.discreteValues()) {
    bool ok = false;
    for (const Leaf& l : leaves) ok = ok || l.accepts(v);
    if (!ok) {
      failAt(p.law_mark, "'", p.key_path, "' cannot be ", v.text, " (it takes ", accepted(leaves),
             ")");
    }
  }
}

}  // namespace taskframe::app
