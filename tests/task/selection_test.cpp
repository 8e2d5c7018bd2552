// The derived selection matrices and the example library's constraint sets.
#include <catch2/catch.hpp>

#include "taskframe/task/hybrid_task.hpp"
#include "taskframe/task/hybrid_task_reader.hpp"
#include "taskframe/yaml/reader.hpp"

using namespace taskframe;

namespace {
task::HybridTask load(const std::string& rel) {
  return task::readHybridTask(yaml::Reader::load(std::string(TASKFRAME_SOURCE_DIR) + "/" + rel));
}
}  // namespace

TEST_CASE("Exercise 3: S_f = diag(0, 0, 1, 1, 1, 0) in the task frame") {
  // Expected value: the exam's solution of Exercise 3 (f_z, m_x, m_y force-controlled; v_x, v_y,
  // w_z motion-controlled).
  const task::HybridTask t = load("tasks/cylinder_slide.yaml");
  task::Matrix6d expected = task::Matrix6d::Zero();
  expected.diagonal() << 0, 0, 1, 1, 1, 0;
  CHECK(t.selection.S_f == expected);
  CHECK(t.selection.S_v == task::Matrix6d::Identity() - expected);
  const task::Phase* slide = nullptr;
  for (const auto& p : t.phases) {
    if (p.name == "slide") slide = &p;
  }
  REQUIRE(slide);
  CHECK(slide->selection.S_f == expected);
  CHECK(slide->follows_path);
}
