// The coupling matrix (decoupling test 4, `coupling:`) of the scenes beyond the horizontal plane
// (issue 14; docs/hybrid-control.md, "Scenes"): a small step on each artificial reference of the
// contact phase in turn, normalized by each row's own step response, on a plant whose contact
// solve is converged. Where the matrix falls with the solver's iterations alone, the coupling
// is the plant's solve, not the law's.
#include <algorithm>
#include <catch2/catch.hpp>
#include <sstream>

#include "scenes/scene_fixture.hpp"
#include "taskframe/sim/hybrid_coupling.hpp"

using namespace taskframe;

namespace {

/// tasks/`name` with `iterations` Bullet solver iterations and a `coupling:` section stepping
/// `steps` in `phase`, `after` s into it, observed for `observe` s, and the `extra` edits; its
/// matrix as `taskframe run` measures it.
sim::CouplingMatrix couplingOf(
    const std::string& name, int iterations, const std::string& phase, const std::string& steps,
    double after = 0.6, double observe = 0.4, scene_test::Edits extra = {},
    const sim::HybridRunOptions& options = hybrid_test::shortOptions(-1)) {
  std::ostringstream scene, coupling;
  scene << "scene:\n  solver_iterations: " << iterations << "\n";
  coupling << "coupling: {phase: " << phase << ", after: " << after << ", observe: " << observe
           << ", steps: {" << steps << "}, max: 0.05}\nexpect:";
  extra.insert(extra.begin(), {{"scene:\n", scene.str()}, {"expect:", coupling.str()}});
  task::HybridTask task = scene_test::editedTask(name, extra);
  REQUIRE(task.coupling);
  REQUIRE(task.settings.scene.solver_iterations == iterations);
  REQUIRE(task.coupling->phase == phase);
  return hybrid_test::couplingOf(task, *task.coupling, options, 4.0);
}

void show(const sim::CouplingMatrix& m) {
  INFO("largest off-diagonal entry " << 100 * m.max_off_diagonal << " % ("
                                     << m.quantities[m.worst_row] << " after the step on "
                                     << m.quantities[m.worst_column] << ")");
  CHECK_FALSE(m.contact_lost);
  CHECK(m.max_off_diagonal <= 0.05);
  CHECK(m.met);
}

}  // namespace

TEST_CASE("tilted plane: the coupling matrix is within 5 % on a converged plant") {
  // tasks/tilted_slide.yaml at 100 iterations, as tasks/cylinder_coupling.yaml (measured: 2.2 %,
  // m_x after the f_z step).
  show(couplingOf("tilted_slide.yaml", 100, "slide",
                  "v_x: 0.01, v_y: 0.002, f_z: -2.0, m_x: 0.02, m_y: 0.02, w_z: 0.02"));
}

TEST_CASE(
    "stylus: the coupling matrix is within 5 % on a converged plant, and not at 30 iterations") {
  // tasks/stylus_contour.yaml: v_y after the f_z step is the largest entry, 26 % at 30
  // iterations, 6.9 % at 100, 1.0 % at 300 (measured): it falls with the plant's solve alone.
  const std::string steps = "v_x: 0.01, v_y: 0.002, f_z: -1.0, w_x: 0.02, w_y: 0.02, w_z: 0.02";
  const sim::CouplingMatrix converged = couplingOf("stylus_contour.yaml", 300, "trace", steps);
  show(converged);
  const sim::CouplingMatrix coarse = couplingOf("stylus_contour.yaml", 30, "trace", steps);
  INFO("at 30 iterations: " << 100 * coarse.max_off_diagonal << " %");
  CHECK(coarse.max_off_diagonal > 3 * converged.max_off_diagonal);
}

TEST_CASE("crank: the coupling matrix is within 5 % on a converged plant", "[release-only]") {
  // tasks/turn_crank.yaml: the closed chain (arm, weld, handle, hinge) converges slowly under
  // projected Gauss–Seidel. Measured, 0.6 s after the start, observed 0.4 s: the largest entry
  // (m_y after the f_z step) 122 % at 100 iterations, 56 % at 300, 15 % at 1000, 1.5 % at 3000;
  // here 0.5 s after (the w_z ramp's end) and observed 0.3 s: 62 % at 300, 1.8 % at 3000. Ten
  // times slower under the sanitizers: a Release-only test (tests/CMakeLists.txt).
  const std::string steps = "f_x: 0.5, f_y: 0.5, f_z: 0.5, m_x: 0.02, m_y: 0.02, w_z: 0.05";
  const sim::CouplingMatrix converged =
      couplingOf("turn_crank.yaml", 3000, "turn", steps, 0.5, 0.3);
  show(converged);
  const sim::CouplingMatrix coarse = couplingOf("turn_crank.yaml", 300, "turn", steps, 0.5, 0.3);
  INFO("at 300 iterations: " << 100 * coarse.max_off_diagonal << " %");
  CHECK(coarse.max_off_diagonal > 3 * converged.max_off_diagonal);
}

TEST_CASE(
    "wipe (mu = 0.3): with the friction fed forward the coupling matrix is within 5 % on a "
    "converged plant, without it the f_z step's friction reaches m_y",
    "[release-only]") {
  // tasks/wipe_circle.yaml. The f_z step raises the friction μ Δf_z = 0.6 N at once; fed forward
  // from the commanded normal force and centre of pressure (docs/hybrid-control.md, "Friction
  // feed-forward") it is cancelled in the same step. Measured: the largest entry 6.6 % at 100
  // iterations, 5.2 % at 300, 2.1 % at 1000 (w_z after the v_x step); without the feed-forward
  // m_y after the f_z step is 372 % at 100 and 378 % at 1000 (the law's, not the plant's). Since
  // the joint disturbance observer: 4.2 % at 1000 and 3000 iterations, w_z after the v_x step, from
  // the file's own start 1 cm above the plane as `taskframe run` has it (5.3 % from the tests'
  // 2 mm start; 2.1 % without the observer): the observer's, not the plant's
  // (docs/hybrid-control.md, "The joint disturbance observer").
  const std::string steps = "v_x: 0.01, v_y: 0.002, f_z: -2.0, m_x: 0.02, m_y: 0.02, w_z: 0.02";
  show(couplingOf("wipe_circle.yaml", 1000, "wipe", steps, 0.6, 0.4, {}, sim::HybridRunOptions{}));
  const sim::CouplingMatrix without =
      couplingOf("wipe_circle.yaml", 100, "wipe", steps, 0.6, 0.4,
                 {{"sim:", "controller: {friction_feedforward: false}\nsim:"}});
  const auto at = [&](const std::string& q) {
    return std::find(without.quantities.begin(), without.quantities.end(), q) -
           without.quantities.begin();
  };
  INFO("without the feed-forward, m_y after the f_z step: "
       << 100 * without.normalized(at("m_y"), at("f_z")) << " %");
  CHECK(without.normalized(at("m_y"), at("f_z")) > 1.0);
}

TEST_CASE(
    "peg in a fitted hole: within 5 % on a converged plant, not at 300 iterations nor "
    "without the model",
    "[release-only]") {
  // tasks/peg_in_hole.yaml with a hole of the peg's radius: a fitted pair, held by the scene's
  // cylindrical joint, where the peg-in-hole model's natural constraints hold exactly (in the
  // shipped 0.3 mm clearance they do not: docs/hybrid-control.md, "Scenes"). Measured with
  // `taskframe run` on such a copy, 1.0 s in, observed 0.4 s: the largest entry (m_x after the
  // f_y step) 57 % at 100 iterations, 37 % at 300, 16 % at 1000, 6.2 % at 3000, 3.2 % at 5000,
  // 0.97 % at 10000: the closed chain's solve, as the crank's. The Jacobian-transpose law at
  // 5000: m_y after the v_z step 105 % (the insertion's inertia, which that law does not model,
  // reaches the constrained moments).
  const std::string steps = "v_z: 0.002, w_z: 0.02, f_x: 0.5, f_y: 0.5, m_x: 0.01, m_y: 0.01";
  const sim::CouplingMatrix converged =
      couplingOf("peg_in_hole.yaml", 5000, "insert", steps, 1.0, 0.4, scene_test::kFittedPeg);
  show(converged);
  const sim::CouplingMatrix coarse =
      couplingOf("peg_in_hole.yaml", 300, "insert", steps, 1.0, 0.4, scene_test::kFittedPeg);
  INFO("at 300 iterations: " << 100 * coarse.max_off_diagonal << " %");
  CHECK(coarse.max_off_diagonal > 3 * converged.max_off_diagonal);
  scene_test::Edits transpose = scene_test::kFittedPeg;
  transpose.push_back({"sim:", "controller: {law: jacobian-transpose}\nsim:"});
  const sim::CouplingMatrix unmodelled =
      couplingOf("peg_in_hole.yaml", 5000, "insert", steps, 1.0, 0.4, transpose);
  INFO("the Jacobian-transpose law: " << 100 * unmodelled.max_off_diagonal << " %");
  CHECK(unmodelled.max_off_diagonal > 10 * converged.max_off_diagonal);
}
