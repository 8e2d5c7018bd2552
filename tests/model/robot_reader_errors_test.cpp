// Malformed robot files (tests/model/data/): each must be rejected with the exact message and the
// line:column of the offending node (positions counted by hand in each file, 1-based).
#include <catch2/catch.hpp>

#include "taskframe/model/robot_reader.hpp"
#include "taskframe/yaml/reader.hpp"

namespace {

struct BadFile {
  const char* file;
  int line, column;
  const char* message;
};

const BadFile kBadFiles[] = {
    {"unknown_key.yaml", 6, 5,
     "unknown key 'colour' in a link (allowed: name, joint, mass, com, inertia, tau_max, q_min, "
     "q_max, qd_max)"},
    {"missing_mass.yaml", 3, 5, "missing 'mass' in link 'link1'"},
    {"negative_mass.yaml", 5, 11, "link 'link1' mass must not be negative"},
    {"nonsymmetric_inertia.yaml", 7, 7, "inertia matrix is not symmetric"},
    {"triangle_inequality.yaml", 6, 14,
     "inertia violates the triangle inequality of principal moments (0.100000 + 0.100000 < "
     "0.500000)"},
    {"non_psd.yaml", 6, 14, "inertia is not positive semi-definite"},
    {"zero_axis.yaml", 4, 35, "link 'link1' joint axis is zero"},
    {"wrong_vector_length.yaml", 6, 10, "link 'link1' com must have 3 values, not 2"},
    {"nan_mass.yaml", 5, 11, "link 'link1' mass must be finite"},
    {"inf_dh_length.yaml", 3, 43, "DH row 1 d must be finite"},
    {"empty_chain.yaml", 2, 8, "the robot has no links"},
    {"links_and_dh.yaml", 6, 1, "give either 'links' or 'dh', not both"},
    {"bad_joint_type.yaml", 4, 12, "joint type 'helical' is not one of: revolute, prismatic"},
    {"absolute_nonparallel.yaml", 9, 14,
     "absolute coordinates need parallel revolute axes; link 'link2' is not parallel to the "
     "first revolute joint"},
    {"not_a_number.yaml", 2, 17, "gravity must be a number, not 'minus-nine'"},
};

}  // namespace

TEST_CASE("malformed robot files are rejected with the message and its position", "[model]") {
  const std::string dir = std::string(TASKFRAME_SOURCE_DIR) + "/tests/model/data/";
  for (const BadFile& bad : kBadFiles) {
    const std::string path = dir + bad.file;
    INFO(bad.file);
    try {
      taskframe::model::readRobot(path);
      FAIL("accepted " << bad.file);
    } catch (const taskframe::yaml::SpecError& e) {
      CHECK(e.message() == bad.message);
      CHECK(e.mark().line == bad.line);
      CHECK(e.mark().column == bad.column);
      CHECK(std::string(e.what()) == path + ":" + std::to_string(bad.line) + ":" +
                                         std::to_string(bad.column) + ": error: " + bad.message);
    }
  }
}

TEST_CASE("a YAML syntax error reports the parser's position", "[model]") {
  // syntax_error.yaml: the flow map opened on line 4 is never closed; yaml-cpp notices at the
  // start of line 5 where a block key appears inside the flow map.
  const std::string path =
      std::string(TASKFRAME_SOURCE_DIR) + "/tests/model/data/syntax_error.yaml";
  try {
    taskframe::model::readRobot(path);
    FAIL("accepted syntax_error.yaml");
  } catch (const taskframe::yaml::SpecError& e) {
    CHECK(e.message().rfind("YAML syntax: ", 0) == 0);
    CHECK(e.mark().line == 5);
  }
}

TEST_CASE("a robot built from a string names the given file", "[model]") {
  const auto reader = taskframe::yaml::Reader::fromString(
      "name: r\nlinks:\n  - {name: a, joint: {type: revolute, axis: [0, 0, 1]}, mass: -1}\n",
      "inline.yaml");
  CHECK_THROWS_WITH(taskframe::model::readRobot(reader, reader.root()),
                    "inline.yaml:3:63: error: link 'a' mass must not be negative");
}
