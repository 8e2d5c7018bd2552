// `taskframe schema [KIND] [--out DIR]`: the JSON Schema of every file kind (schema/*.schema.json,
// embedded at build time by cmake/embed_schemas.cmake), for editors' YAML language servers.
// Without KIND it prints one schema that dispatches on `kind:` (files without `kind:` are robot
// files); with --out it writes taskframe.schema.json and one <kind>.schema.json per kind.
#include <fstream>
#include <iostream>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

#include "commands.hpp"

namespace taskframe::app {

const std::vector<std::pair<std::string_view, std::string_view>>& embeddedSchemas();

namespace {

std::string trimmed(std::string_view s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.remove_suffix(1);
  return std::string(s);
}

/// The combined schema: every kind under $defs (each keeps its own $id, so its internal
/// "#/$defs/…" references resolve inside it), selected by `kind` with if/then.
std::string combinedSchema() {
  std::ostringstream os;
  os << "{\n\"$schema\": \"https://json-schema.org/draft/2020-12/schema\",\n"
     << "\"$id\": \"urn:taskframe:schema\",\n"
     << "\"title\": \"taskframe files: tasks (by kind) and robots\",\n"
     << "\"type\": \"object\",\n\"properties\": {\"kind\": {\"enum\": [";
  bool first = true;
  for (const auto& [kind, text] : embeddedSchemas()) {
    if (kind == "robot") continue;
    os << (first ? "" : ", ") << '"' << kind << '"';
    first = false;
  }
  os << "]}},\n\"$defs\": {\n";
  first = true;
  for (const auto& [kind, text] : embeddedSchemas()) {
    os << (first ? "" : ",\n") << "\"" << kind << "\": " << trimmed(text);
    first = false;
  }
  os << "\n},\n\"allOf\": [\n";
  first = true;
  for (const auto& [kind, text] : embeddedSchemas()) {
    os << (first ? "" : ",\n");
    first = false;
    if (kind == "robot") {
      os << "  {\"if\": {\"not\": {\"required\": [\"kind\"]}}, \"then\": {\"$ref\": "
            "\"urn:taskframe:schema:robot\"}}";
    } else {
      os << "  {\"if\": {\"required\": [\"kind\"], \"properties\": {\"kind\": {\"const\": \""
         << kind << "\"}}}, \"then\": {\"$ref\": \"urn:taskframe:schema:" << kind << "\"}}";
    }
  }
  os << "\n]\n}\n";
  return os.str();
}

}  // namespace

int schemaCommand(const std::string& kind, const std::filesystem::path& out_dir) {
  if (!out_dir.empty()) {
    std::filesystem::create_directories(out_dir);
    std::ofstream(out_dir / "taskframe.schema.json") << combinedSchema();
    for (const auto& [k, text] : embeddedSchemas()) {
      std::ofstream(out_dir / (std::string(k) + ".schema.json")) << trimmed(text) << "\n";
    }
    return kExitOk;
  }
  if (kind.empty()) {
    std::cout << combinedSchema();
    return kExitOk;
  }
  std::string known;
  for (const auto& [k, text] : embeddedSchemas()) {
    if (k == kind) {
      std::cout << trimmed(text) << "\n";
      return kExitOk;
    }
    known += (known.empty() ? "" : ", ") + std::string(k);
  }
  std::cerr << "taskframe: error: no schema for kind '" << kind << "' (known: " << known << ")\n";
  return kExitBadInput;
}

}  // namespace taskframe::app
