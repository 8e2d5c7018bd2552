// The exam's Ex. 5 laws on the Bullet plant (issue 7). Expected values: the exam's designed
// transients (gain_design_test checks them against the exam), the static equilibrium equation
// K_P (q_d − q) + g(q_d) − g(q) = 0 for PD + gravity compensation, and the designed Cartesian
// rate (the poles).
#include "taskframe/sim/regulation_run.hpp"

#include <catch2/catch.hpp>

#include "taskframe/control/regulation_task.hpp"
#include "taskframe/control/regulation_task_reader.hpp"
#include "taskframe/dynamics/dynamics.hpp"
#include "taskframe/yaml/reader.hpp"

using namespace taskframe;

namespace {

const std::string kDir = std::string(TASKFRAME_SOURCE_DIR) + "/tasks/";

control::RegulationTask examTask() {
  return control::readRegulationTask(yaml::Reader::load(kDir + "exam_regulation.yaml"));
}

const control::RegulationLawSpec& lawOf(const control::RegulationTask& task,
                                        control::RegulationLaw law) {
  for (const auto& spec : task.laws) {
    if (spec.law == law) return spec;
  }
  throw std::runtime_error("law missing from the exam task");
}

}  // namespace

TEST_CASE("feedback linearization follows the exam's designed transients on Bullet",
          "[regulation]") {
  const control::RegulationTask task = examTask();
  const auto& spec = lawOf(task, control::RegulationLaw::kFeedbackLinearization);
  CHECK(spec.kp == Eigen::Vector2d(25, 50));
  CHECK(spec.kd == Eigen::Vector2d(10, 15));
  const sim::RegulationOutcome out = sim::runRegulationLaw(task, spec);
  CHECK_FALSE(out.diverged);
  CHECK(out.max_deviation <= 1e-3);
  CHECK(out.final_error <= 1e-4);
  // The measured error at t = 0.2 s against the exam's formulas directly.
  const std::size_t j = 200;
  REQUIRE(out.trace.t[j] == Approx(0.2));
  const double e1 = 0.9 * (1 + 5 * 0.2) * std::exp(-1.0);
  const double e2 = 1.0 * (2 * std::exp(-1.0) - std::exp(-2.0));
  CHECK(std::abs(out.trace.e[j][0] - e1) <= 1e-3 * 0.9);
  CHECK(std::abs(out.trace.e[j][1] - e2) <= 1e-3 * 1.0);
}

TEST_CASE("without hold compensation the 1 kHz sample-and-hold shows as an O(T) deviation",
          "[regulation]") {
  // The same law evaluated at the sampled state: the zero-order hold delays the torque by T/2
  // on average, which moves the transient by ≈ 1.3e-3 of e(0) (docs/regulation.md derives it).
  control::RegulationTask task = examTask();
  task.hold = control::HoldCompensation::kNone;
  task.duration = 2.0;
  const auto out =
      sim::runRegulationLaw(task, lawOf(task, control::RegulationLaw::kFeedbackLinearization));
  CHECK(out.max_deviation > 1e-3);
  CHECK(out.max_deviation < 2e-3);
}

TEST_CASE("PD with gravity cancellation or compensation converges to q_d", "[regulation]") {
  const control::RegulationTask task = examTask();
  const auto cancel =
      sim::runRegulationLaw(task, lawOf(task, control::RegulationLaw::kPdGravityCancellation));
  CHECK(cancel.final_error <= 1e-4);
  const auto comp =
      sim::runRegulationLaw(task, lawOf(task, control::RegulationLaw::kPdGravityCompensation));
  CHECK(comp.condition_holds);
  CHECK(comp.alpha == Approx(52.7629).epsilon(1e-4));
  CHECK(comp.final_error <= 1e-4);
}

TEST_CASE("PD with gravity compensation and too small Kp settles at a wrong equilibrium",
          "[regulation]") {
  // q_d near the upright position: ∂g/∂q(q_d) is negative definite there, so with
  // λ_min(K_P) = 10 < α the goal is an unstable equilibrium and the arm falls to another one.
  const control::RegulationTask task = control::readRegulationTask(yaml::Reader::load(
      std::string(TASKFRAME_SOURCE_DIR) + "/tests/regulation/data/small_kp.yaml"));
  const auto& spec = task.laws.front();
  const auto out = sim::runRegulationLaw(task, spec);
  CHECK_FALSE(out.condition_holds);
  CHECK(out.final_error > 0.1);
  // Where it settled is an equilibrium of the closed loop: K_P (q_d − q) + g(q_d) − g(q) = 0.
  const Eigen::VectorXd q = out.trace.q.back();
  model::Workspace ws(task.robot);
  const Eigen::VectorXd g_goal = dynamics::gravity(task.robot, ws, spec.q_goal);
  const Eigen::VectorXd g_q = dynamics::gravity(task.robot, ws, q);
  const Eigen::VectorXd residual = spec.kp.cwiseProduct(spec.q_goal - q) + g_goal - g_q;
  CHECK(residual.cwiseAbs().maxCoeff() < 1e-3);
  CHECK(out.trace.qd.back().cwiseAbs().maxCoeff() < 1e-3);
}

TEST_CASE("Cartesian feedback linearization decays at the designed rate", "[regulation]") {
  const control::RegulationTask task = examTask();
  const auto out = sim::runRegulationLaw(
      task, lawOf(task, control::RegulationLaw::kCartesianFeedbackLinearization));
  CHECK_FALSE(out.stopped_near_singularity);
  CHECK(out.designed_decay_rate == 4.0);
  CHECK(std::abs(out.decay_rate - 4.0) <= 0.05 * 4.0);
  CHECK(out.final_error <= 1e-4);
}

TEST_CASE("the time-scale fit recovers a known rate", "[regulation]") {
  // Synthetic ‖e‖ of a double pole at −4.4 against a design at −4: k = 1.1.
  const control::SecondOrderDesign d = control::designFromPoles(-4, -4);
  const control::SecondOrderDesign actual = control::designFromPoles(-4.4, -4.4);
  std::vector<double> t, norm;
  for (int k = 0; k <= 3000; ++k) {
    t.push_back(k * 1e-3);
    norm.push_back(std::abs(control::designedError(actual, 0.2, 0, t.back())) * std::sqrt(2.0));
  }
  const double k =
      sim::fitTimeScale(t, norm, {d, d}, Eigen::Vector2d(0.2, 0.2), Eigen::Vector2d::Zero());
  CHECK(k == Approx(1.1).epsilon(1e-6));
}

TEST_CASE("the Cartesian law stops near a singular Jacobian", "[regulation]") {
  control::RegulationTask task = examTask();
  // Start almost stretched: |det J| = ℓ² |sin q2| = 0.25 sin 0.02 ≈ 5e-3 < det_min = 0.01.
  task.q0 = Eigen::Vector2d(0.5, 0.02);
  const auto& spec = lawOf(task, control::RegulationLaw::kCartesianFeedbackLinearization);
  const auto out = sim::runRegulationLaw(task, spec);
  CHECK(out.stopped_near_singularity);
  CHECK(out.stop_time == 0.0);
  CHECK(out.trace.det_J.back() == Approx(0.25 * std::sin(0.02)).epsilon(1e-9));
}
