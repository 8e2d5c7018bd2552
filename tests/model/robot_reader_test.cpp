#include "taskframe/model/robot_reader.hpp"

#include <catch2/catch.hpp>

TEST_CASE("the exam's robots read", "[model]") {
  const std::string dir = std::string(TASKFRAME_SOURCE_DIR) + "/tasks/robots/";
  CHECK(taskframe::model::readRobot(dir + "planar-2r.yaml").dof() == 2);
  CHECK(taskframe::model::readRobot(dir + "rail-3r.yaml").dof() == 4);
  CHECK(taskframe::model::readRobot(dir + "ur5e.yaml").dof() == 6);
}
