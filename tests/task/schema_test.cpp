// `taskframe schema`: every file in tasks/ and tasks/robots/ validates against the embedded JSON
// Schema (Debian's python3-jsonschema as the validator), and a file with a mistake does not.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {
const fs::path kSource = TASKFRAME_SOURCE_DIR;

int run(const std::string& command) { return std::system(command.c_str()); }

/// Validates `files` against DIR/taskframe.schema.json; python exits 0 when all are valid, 1 and
/// prints the first error otherwise.
int validate(const fs::path& schema_dir, const std::vector<fs::path>& files) {
  const fs::path script = schema_dir / "validate.py";
  std::ofstream(script) << "import json, sys, yaml, jsonschema\n"
                           "schema = json.load(open(sys.argv[1]))\n"
                           "jsonschema.Draft202012Validator.check_schema(schema)\n"
                           "v = jsonschema.Draft202012Validator(schema)\n"
                           "bad = 0\n"
                           "for f in sys.argv[2:]:\n"
                           "    for e in v.iter_errors(yaml.safe_load(open(f))):\n"
                           "        print(f, list(e.absolute_path), e.message[:200]); bad = 1\n"
                           "sys.exit(bad)\n";
  std::string cmd = std::string("python3 ") + script.string() + " " +
                    (schema_dir / "taskframe.schema.json").string();
  for (const auto& f : files) {
    cmd += ' ';
    cmd += f.string();
  }
  return run(cmd);
}

std::vector<fs::path> yamlFiles(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

TEST_CASE("Every task and robot file validates against `taskframe schema`") {
  const fs::path dir = fs::temp_directory_path() / "taskframe_schema_test";
  fs::remove_all(dir);
  REQUIRE(run(std::string(TASKFRAME_BINARY) + " schema --out " + dir.string()) == 0);
  REQUIRE(fs::exists(dir / "taskframe.schema.json"));
  REQUIRE(fs::exists(dir / "hybrid.schema.json"));
  std::vector<fs::path> files = yamlFiles(kSource / "tasks");
  const auto robots = yamlFiles(kSource / "tasks" / "robots");
  files.insert(files.end(), robots.begin(), robots.end());
  const auto campaigns = yamlFiles(kSource / "tasks" / "campaigns");
  files.insert(files.end(), campaigns.begin(), campaigns.end());
  REQUIRE(files.size() >= 7);
  CHECK(validate(dir, files) == 0);

  // The schema catches mistakes: an unknown key, a wrong type and an unknown contact model.
  const fs::path bad = dir / "bad.yaml";
  std::ofstream(bad) << "kind: hybrid\nname: bad\nrobot: robots/ur5e.yaml\n"
                        "task_frame: {origin: tool, z: plane-normal, x: world-x}\n"
                        "contact: {type: face-on-face}\n"
                        "constraints: {artificial: {v_x: fast}}\ngains: 1\n";
  CHECK(validate(dir, {bad}) != 0);
}
