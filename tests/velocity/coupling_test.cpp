// The velocity interface's moment coupling (issue 17; docs/hybrid-control.md, "Limits" and "The
// sensor's sampling"): the coupling task on the velocity interface at 3e6 N/m, the v_x step's
// response on m_y. The wrench estimate subtracts the payload's inertial wrench m Δv / T,
// the q̇ difference over the control period, for a velocity step the servo made within one
// physics step; a sensor that reads the instant of the tick (`sampling: instant`) did not see
// it, an averaging sensor (`sampling: period-mean`) saw its mean over the same period.
// - Instant (tasks/cylinder_coupling.yaml made velocity-controlled): the entry is 209 %. Bounding
// the commanded acceleration at the path's own
//   0.25 m/s² (the 1 cm/s step over 20 periods instead of one) must take it down by well over
//   half (measured: 54 %), not to 5 %.
// - Period-mean (tasks/cylinder_coupling_velocity.yaml, its approach at 4 mm/s): the whole
//   matrix within the 5 % (measured: 0.37 %, its largest entry v_y after v_x), where the
//   same file with the sensor read at the instant gives 209 %.
#include <catch2/catch.hpp>

#include "taskframe/sim/hybrid_coupling.hpp"
#include "velocity_fixture.hpp"

using namespace taskframe;
using namespace velocity_test;

namespace {

struct Entry {
  double m_y_after_v_x = NAN;  ///< normalized by m_y's own response
  double v_x_response = NAN;   ///< m/s, the step's own response (10 ms average)
  bool lost = false;
};

/// The coupling matrix of the task in `file` (its text through `edit`) as `taskframe run` measures
/// it. `all`: every step (else only the two runs the m_y entry needs: v_x's and m_y's own).
template <class Edit>
sim::CouplingMatrix couplingOf(const std::string& file, Edit edit, bool all) {
  const auto reader = yaml::Reader::fromString(edit(readText(file)), file);
  const task::HybridTask task = task::readHybridTask(reader);
  REQUIRE(task.coupling);
  task::CouplingRequest request = *task.coupling;
  if (!all) {
    for (int i = 0; i < task::kAxisCount; ++i)
      if (i != 0 && i != 4) request.step[i].reset();
  }
  REQUIRE(request.step[0]);
  REQUIRE(request.step[4]);
  // As `taskframe run` (its start clearance above the plane); the slide starts before 4 s even
  // at a 4 mm/s approach.
  return hybrid_test::couplingOf(task, request, {}, 4.0);
}

/// tasks/cylinder_coupling.yaml on the velocity interface at 3e6 N/m, `admittance` appended to its
/// `controller:`: the v_x step's m_y entry.
Entry couplingWith(const std::string& admittance) {
  auto onVelocityInterface = [&admittance](std::string text) {
    text = replaced(text, "plane: {height: 0.0, friction: 0.0}",
                    "plane: {height: 0.0, friction: 0.0, stiffness: 3.0e6}");
    const std::size_t a = text.find("controller:\n");
    const std::size_t b = text.find("sensor:", a);
    REQUIRE(a != std::string::npos);
    REQUIRE(b != std::string::npos);
    std::ostringstream edited;
    edited << text.substr(0, a) << "controller: {interface: velocity, rate: 500, servo_delay: 1"
           << admittance << "}\n"
           << text.substr(b);
    return edited.str();
  };
  const sim::CouplingMatrix m =
      couplingOf(hybrid_test::couplingTaskFile(), onVelocityInterface, false);
  REQUIRE(m.quantities.size() == 2);
  Entry e;
  e.m_y_after_v_x = m.normalized(1, 0);
  e.v_x_response = m.response(0, 0);
  e.lost = m.contact_lost;
  return e;
}

}  // namespace

TEST_CASE("the acceleration bound takes the velocity interface's m_y coupling down") {
  const Entry free = couplingWith("");
  const Entry bounded = couplingWith(", admittance: {max_acceleration: [0.25, 0.25, 0, 0, 0, 0]}");
  INFO("m_y after the v_x step: " << free.m_y_after_v_x * 100 << " % without a bound, "
                                  << bounded.m_y_after_v_x * 100 << " % at 0.25 m/s²; v_x "
                                  << free.v_x_response << " → " << bounded.v_x_response << " m/s");
  REQUIRE_FALSE(free.lost);
  REQUIRE_FALSE(bounded.lost);
  // Unbounded, the entry is far off the 5 % (the 209 %): the effect is there to remove.
  CHECK(free.m_y_after_v_x > 1.0);
  CHECK(bounded.m_y_after_v_x < 0.5 * free.m_y_after_v_x);
  // The step itself still arrives: 1 cm/s within 10 % unbounded. Bounded it overshoots (measured
  // 1.38 cm/s): the bound ramps V*, but the desired pose moves with the stepped reference, and
  // the pose feedback makes up the lag after the ramp (docs/hybrid-control.md, "Limits").
  CHECK(free.v_x_response == Approx(0.01).epsilon(0.1));
  CHECK(bounded.v_x_response >= 0.9 * 0.01);
}

TEST_CASE("with a period-mean sensor the velocity interface's coupling matrix is within 5 %",
          "[release-only]") {
  // tasks/cylinder_coupling_velocity.yaml as shipped, and the same file with the sensor read at
  // the tick's instant.
  const std::string file = sourceFile("tasks/cylinder_coupling_velocity.yaml");
  const sim::CouplingMatrix mean = couplingOf(
      file, [](std::string text) { return text; }, true);
  const sim::CouplingMatrix instant = couplingOf(
      file,
      [](const std::string& text) {
        const std::string key =
            "filter_hz: 0, sampling: period-mean}";  // the sensor's, not a comment's
        REQUIRE(text.find(key) != std::string::npos);
        return replaced(text, key, "filter_hz: 0, sampling: instant}");
      },
      false);
  REQUIRE(mean.quantities.size() == 6);
  INFO("period-mean: largest off-diagonal entry "
       << mean.max_off_diagonal * 100 << " % (" << mean.quantities[mean.worst_row] << " after "
       << mean.quantities[mean.worst_column] << "); instant: m_y after v_x "
       << instant.normalized(1, 0) * 100 << " %");
  REQUIRE_FALSE(mean.contact_lost);
  REQUIRE_FALSE(instant.contact_lost);
  CHECK(mean.max_off_diagonal <= 0.05);
  CHECK(mean.met);
  // The same plant and task with the sensor read at the instant: the aliasing is there.
  CHECK(instant.normalized(1, 0) > 1.0);
}
