// Issue 13: the rows of its table, each a one-value change of tasks/cylinder_slide.yaml that used
// to lose the contact, now meeting the envelope's targets on Bullet's ground truth, with the
// controller's defaults. Short runs: the corner path (about 2 s of slide).
#include <catch2/catch.hpp>
#include <utility>
#include <vector>

#include "hybrid_fixture.hpp"

using namespace taskframe;
using namespace hybrid_test;

namespace {

using Edits = std::vector<std::pair<std::string, std::string>>;

/// `text` with each `from` replaced by its `to` (each must occur).
std::string edited(std::string text, const Edits& edits) {
  for (const auto& [from, to] : edits) {
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
  }
  return text;
}

/// tasks/cylinder_slide.yaml with each `from` text replaced by its `to` (each must occur) and the
/// corner path unless `file_path`, read through the real reader; a short tare unless `file_tare`.
task::HybridTask variant(const Edits& edits, bool file_tare = false, bool file_path = false) {
  std::string text = edited(readText(taskFile()), edits);
  if (!file_path) {
    const std::size_t a = text.find("points: [[");
    const std::size_t b = text.find("]]", a);
    std::ostringstream edited;
    edited << text.substr(0, a) << "points: " << kCornerPath << text.substr(b + 2);
    text = edited.str();
  }
  const auto reader = yaml::Reader::fromString(text, taskFile());
  task::HybridTask task = task::readHybridTask(reader);
  if (!file_tare) task.phases[0].until.threshold = 0.2;  // short tare
  return task;
}

/// The envelope's targets (issue 13) in the contact phases after 0.3 s: f_z rms ≤ max(2 % |f_z|,
/// 0.05 N), max ≤ max(10 % |f_z|, 0.3 N); path error ≤ 1 mm; contact never lost; tilt ≤ 0.1°;
/// no torque saturation.
struct Verdict {
  bool met = false;
  std::string why;
};

Verdict envelopeTargets(const task::HybridTask& task, const sim::HybridRunResult& run) {
  std::ostringstream why;
  if (run.contact_lost) why << "contact lost at " << run.contact_lost_at << " s; ";
  if (run.saturated_steps > 0) why << run.saturated_steps << " saturated steps; ";
  const sim::HybridEvaluation ev = sim::evaluateHybrid(task, run, 0.3);
  for (const sim::AxisStat& a : ev.artificial) {
    if (a.quantity != "f_z") continue;
    const double f = std::abs(a.reference);
    if (!(a.rms_error <= std::max(0.02 * f, 0.05))) why << "f_z rms " << a.rms_error << " N; ";
    if (!(a.max_error <= std::max(0.1 * f, 0.3))) why << "f_z max " << a.max_error << " N; ";
  }
  if (!(ev.path_error_max <= 1e-3)) why << "path error " << ev.path_error_max << " m; ";
  if (!(ev.contact_lost_time == 0)) why << "no contact for " << ev.contact_lost_time << " s; ";
  if (!(ev.tilt_max <= 0.1 * M_PI / 180)) why << "tilt " << ev.tilt_max << " rad; ";
  if (ev.samples < 1000) why << "only " << ev.samples << " samples; ";
  return {why.str().empty(), why.str()};
}

/// A control experiment: the task must miss the envelope's targets.
void requireMissed(const task::HybridTask& task,
                   const sim::HybridRunOptions& options = shortOptions(-1)) {
  const sim::HybridRunResult run = sim::runHybrid(task, options);
  const Verdict v = envelopeTargets(task, run);
  INFO(v.why);
  CHECK_FALSE(v.met);
}

/// The task must meet the envelope's targets.
void requireMet(const task::HybridTask& task,
                const sim::HybridRunOptions& options = shortOptions(-1)) {
  const sim::HybridRunResult run = sim::runHybrid(task, options);
  REQUIRE_FALSE(run.refusal);
  REQUIRE_FALSE(run.diverged);
  const Verdict v = envelopeTargets(task, run);
  INFO(v.why);
  CHECK(v.met);
}

void requireEnvelope(const Edits& edits, bool file_path = false) {
  requireMet(variant(edits, false, file_path));
}

/// The law as it was until the moment integrals held while the base turns back from its rim
/// (docs/hybrid-control.md, "Default gains"): the integral running there, and the moments'
/// proportional term (0.5) on the rim. The control experiments of the rounds before it found
/// what they name under this law; with the hold their samples meet the targets either way.
task::HybridTask beforeTheHold(task::HybridTask task) {
  task.settings.controller.hold_moments_turning_back = false;
  task.settings.controller.force_kp.segment<2>(3).setConstant(0.5);
  return task;
}

}  // namespace

TEST_CASE("a light normal force (f_z -4 N, -2 N) keeps the base flat on the plane") {
  // Used to rock rim to rim after the impact and lose the contact (docs/hybrid-control.md,
  // "Why the task failed near its shipped values").
  requireEnvelope({{"f_z: -10", "f_z: -4"}});
  requireEnvelope({{"f_z: -10", "f_z: -2"}});
}

TEST_CASE("without the force axes' damping the light-force task rocks on the base's rim") {
  // The control experiment of the test above: the same task at −2 N with force.kd = 0 (Khatib's
  // −Λ K_vf ẋ removed) rocks on the base's rim and fails (f_z max 4.5 N). At −4 N it meets the
  // targets since the touch's force reference starts between 0 and its reference
  // (docs/hybrid-control.md, "Phases"): no rim to rock on after the touch.
  const task::HybridTask task =
      variant({{"f_z: -10", "f_z: -2"}, {"sim: {", "controller: {force: {kd: 0}}\nsim: {"}});
  const sim::HybridRunResult run = sim::runHybrid(task, shortOptions(-1));
  CHECK_FALSE(envelopeTargets(task, run).met);
}

TEST_CASE("a light payload (0.2 kg) meets the envelope's targets") {
  requireEnvelope({{"mass: 0.8", "mass: 0.2"}});
}

TEST_CASE("a narrow base (radius 3 cm, 2 cm, and 3 cm with 1.4 kg) meets the envelope's targets") {
  requireEnvelope({{"radius: 0.04", "radius: 0.03"}});
  requireEnvelope({{"radius: 0.04", "radius: 0.02"}});
  requireEnvelope({{"radius: 0.04", "radius: 0.03"}, {"mass: 0.8", "mass: 1.4"}});
}

TEST_CASE("a controller model 2x lighter than the plant's payload: no drop at the tare switch") {
  // The plant carries 0.8 kg, the controller's model 0.4 kg. The PD holds the missing weight with
  // a position error; the switch tare → approach restarts the desired pose and the payload fell
  // (the issue: 264 N impact). The motion integral takes the load over from the position error
  // during the file's 0.5 s tare (its slowest pole is at −25/s), and it survives the switch.
  const task::HybridTask task =
      variant({{"sim: {", "controller: {model: {payload: {mass: 0.4}}}\nsim: {"}}, true);
  REQUIRE(task.settings.controller.model_payload.mass.value() == 0.4);
  // 1 cm above the plane as the file starts: the sag under the missing weight (about 3 mm before
  // the integral takes it up) must not touch the plane during the tare.
  sim::HybridRunOptions options = shortOptions(-1);
  options.start_clearance = 0.01;
  const sim::HybridRunResult run = sim::runHybrid(task, options);
  REQUIRE(run.phases.size() >= 2);
  const double t_switch = run.phases[1].start;
  // The approach's reference is −1 cm/s, blended from the measured 0 over 0.1 s: the vertical
  // speed stays within 2 mm/s of its reference after the switch (closed form of a jump-free
  // switch: no error to recover), where the drop gives about 10 mm/s (the test below).
  CHECK(maxAbs(run.log, "v_z", t_switch, t_switch + 0.3, "v_z_ref") <= 2e-3);
  const Verdict v = envelopeTargets(task, run);
  INFO(v.why);
  CHECK(v.met);
}

TEST_CASE("the controller identifies the plant's payload mass along the slide") {
  // The plant carries 0.8 kg, the controller's model 0.4 kg (the corner path: two straight
  // segments and a blended corner). Along the frictionless plane the contact transmits no force, so
  // the estimate's residual there is the model's mass error times the payload's acceleration
  // (PayloadMassFit): the identified mass must move from the model's to the plant's. The fit's
  // prior (δm = 0 worth (1 m/s²)² × 10 samples) shrinks it by S / (S + prior), S = Σ |P a|²
  // over the samples its gate admits: with exact residuals the slide would end with that
  // fraction of the error identified; the residual, the sensor's a sample late and filtered,
  // must give at least 90 % of it (measured: 95 %, S = 42, 77 % of the error). No sample may take
  // the mass past the plant's by more than 2 %.
  const task::HybridTask task =
      variant({{"sim: {", "controller: {model: {payload: {mass: 0.4}}}\nsim: {"}});
  const double m_plant = task.settings.scene.payload.mass, m_model = 0.4;
  REQUIRE(m_plant == 0.8);
  const sim::HybridRunResult run = sim::runHybrid(task, shortOptions(-1));
  const sim::HybridLogColumns& c = run.columns;
  REQUIRE(c.payload_mass >= 0);
  REQUIRE(run.log.rows() > 0);
  const std::size_t last = run.log.rows() - 1;
  const double identified = run.log.at(last, c.payload_mass);
  double highest = 0;
  for (std::size_t r = 0; r < run.log.rows(); ++r)
    highest = std::max(highest, run.log.at(r, c.payload_mass));
  CHECK(run.log.at(0, c.payload_mass) == m_model);  // the model's until the contact
  const double S = run.payload_mass_weight, prior = control::PayloadMassFit::kPrior;
  INFO("identified " << identified << " kg, highest " << highest << " kg, Σ|a|² " << S
                     << ", S / (S + prior) " << S / (S + prior));
  CHECK(S > prior);  // m²/s⁴: the path accelerated the payload more than the prior weighs
  CHECK(identified - m_model >= 0.9 * S / (S + prior) * (m_plant - m_model));
  CHECK(highest <= 1.02 * m_plant);
  CHECK(run.payload_mass_model == m_model);  // what summary.json reports
  CHECK(run.payload_mass_identified == identified);
}

TEST_CASE("without the motion integral the payload drops at the tare switch") {
  // The control experiment of the test above: motion.ki = 0, and the joint disturbance observer
  // off: from the tare's end on, the observer cancels the weight error too (it reads it through
  // the tared sensor), and with it the payload does not drop either.
  const task::HybridTask task =
      variant({{"sim: {",
                "controller: {motion: {ki: 0}, model: {payload: {mass: 0.4}}, "
                "joint_observer_hz: 0}\nsim: {"}},
              true);
  // 1 cm above the plane as the file starts: the sag under the missing weight (about 3 mm before
  // the integral takes it up) must not touch the plane during the tare.
  sim::HybridRunOptions options = shortOptions(-1);
  options.start_clearance = 0.01;
  const sim::HybridRunResult run = sim::runHybrid(task, options);
  REQUIRE(run.phases.size() >= 2);
  const double t_switch = run.phases[1].start;
  CHECK(maxAbs(run.log, "v_z", t_switch, t_switch + 0.3, "v_z_ref") > 5e-3);
}

TEST_CASE("a heavy payload pressed lightly: no tare bias from the plant's first reading") {
  // Cause 5 of docs/hybrid-control.md: before Bullet's first step the weld had no impulse, the
  // first reading was 0, and the tare averaged it in: a bias of m g / tare samples on f_z for the
  // whole run (0.054 N for 2.75 kg over a 0.5 s tare), which the controller's estimate cannot see.
  // On a converged plant, without noise or bias, the ground truth's mean error must then be far
  // below that: m g / 200 samples = 0.13 N for this short tare.
  task::HybridTask task =
      variant({{"f_z: -10", "f_z: -1.29"},
               {"mass: 0.8", "mass: 2.75"},
               {"bias: [0.3, -0.2, 0.5, 0.01, -0.01, 0.005]", "bias: [0, 0, 0, 0, 0, 0]"},
               {"force_sd: 0.05, torque_sd: 0.002", "force_sd: 0, torque_sd: 0"}});
  task.settings.scene.solver_iterations = 100;
  const sim::HybridRunResult run = sim::runHybrid(task, shortOptions(-1));
  REQUIRE_FALSE(run.refusal);
  REQUIRE_FALSE(run.contact_lost);
  const int t = run.log.find("t"), f = run.log.find("f_z_avg10ms"), ref = run.log.find("f_z_ref");
  const int phase = run.log.find("phase");
  const double slide = slideStart(run);
  double sum = 0;
  long count = 0;
  for (std::size_t r = 0; r < run.log.rows(); ++r) {
    if (run.log.at(r, t) < slide + 0.3 || run.log.at(r, phase) != 2) continue;  // phase 2: slide
    sum += run.log.at(r, f) - run.log.at(r, ref);
    ++count;
  }
  REQUIRE(count > 1000);
  const double bias_without_fix = 2.75 * 9.81 / 200;
  INFO("mean f_z error " << sum / count << " N");
  CHECK(std::abs(sum / count) <= 0.05 * bias_without_fix);
}

TEST_CASE("unmodelled joint friction stiffer than the wrist's step keeps the plant stable") {
  // 0.4 N·m·s/rad on every joint with a 0.07 kg payload: on the last joint b dt / I ≈ 3
  // (I ≈ 1.3e-4 kg·m²). Applied as an explicit torque −b q̇ the wrist's velocity doubled every
  // step and the watchdog stopped the run 17 ms in (a sample of the envelope campaign); the plant
  // now integrates it backward (sim/joint_friction.hpp, tests/sim/joint_friction_test.cpp).
  requireEnvelope({{"mass: 0.8", "mass: 0.07"},
                   {"radius: 0.04", "radius: 0.03"},
                   {"solver_iterations: 30", "solver_iterations: 30\n  joint_friction: 0.4"}});
}

TEST_CASE(
    "link masses 10 % heavier in the model: no jump of the moments at the approach-slide "
    "switch") {
  // In free space the motion integral holds the model's gravity error; when z, w_x, w_y become
  // force axes at the slide, its held value keeps acting there (bumpless transfer) instead of
  // vanishing, which put the error's moment (several times the 2 N × 4 cm the support holds) on
  // the contact at once: the base tipped (tilt 0.4°, f_z max 3 N).
  const task::HybridTask task = variant(
      {{"f_z: -10", "f_z: -2"}, {"sim: {", "controller: {model: {link_mass_scale: 1.1}}\nsim: {"}},
      true);
  const sim::HybridRunResult run = sim::runHybrid(task, shortOptions(-1));
  const Verdict v = envelopeTargets(task, run);
  INFO(v.why);
  CHECK(v.met);
}

TEST_CASE(
    "a heavy payload with its model 10 % light, pressed lightly and accelerated: the free-space "
    "integral held on as a wrench in W") {
  // Modelled on sample 127 of the envelope campaign (docs/hybrid-control.md, "The envelope
  // campaign"): 4 kg on a 7.8 cm base at 0.12 m/s on the file's path, the model's payload 0.4 kg
  // light (3.6 kg) and its links 10 % light. In free space the motion integral holds the missing
  // weight; held on as an acceleration after the switch it became Λ(q) K_i ∫ e, and Λ changes along
  // the path: f_z drifted off its reference (rms 0.14 N against the 0.07 N bound; red without
  // HybridController::transferMotionIntegral). Held as the wrench it produced at the switch, it
  // stays what the missing weight needs.
  requireEnvelope(
      {{"f_z: -10", "f_z: -3.5"},
       {"mass: 0.8", "mass: 4.0"},
       {"radius: 0.04", "radius: 0.078"},
       {"speed: 0.05, accel: 0.25", "speed: 0.12, accel: 0.57"},
       {"sim: {", "controller: {model: {payload: {mass: 3.6}, link_mass_scale: 0.9}}\nsim: {"}},
      true);
}

/// Sample 210's payload and force on tasks/cylinder_slide.yaml (the two tests below).
const Edits kHeavyNarrowBase = {
    {"f_z: -10", "f_z: -5.92"},
    {"radius: 0.04, height: 0.12, mass: 0.8", "radius: 0.015, height: 0.059, mass: 2.0"},
    {"grasp: {xyz: [0, 0, 0.06], rpy: [3.141592653589793, 0, 0]}", "grasp: top-face"}};

TEST_CASE(
    "a heavy payload on a narrow base: the rocking after the touch dies out within the settling") {
  // Modelled on sample 210 of the envelope campaign (docs/hybrid-control.md, "Default gains"):
  // 2 kg on a 1.5 cm base pressed at −5.92 N (the support holds |f_z| r = 0.089 N·m), gripped at
  // its top face. The touch puts the base on its rim; the force axes' damping −K_vf V_T is what
  // brings it back flat. With the motion axes' K_d = 3 ω_m = 75/s the rocking was gone before the
  // 0.3 s of settling ended (f_z max 0.047 N), and with the loop's 1 / (4 dt) = 250/s it is; with
  // the former 40/s it still rocks then (0.64 N against the 0.59 N bound: the test below).
  REQUIRE(variant(kHeavyNarrowBase).settings.controller.force_kd[3] ==
          task::forceRotationDamping(1e-3));
  requireEnvelope(kHeavyNarrowBase);
  // The damping alone, as its control below has it: the joint disturbance observer off, the law
  // before the moment integrals' hold.
  Edits without_observer = kHeavyNarrowBase;
  without_observer.push_back({"sim: {", "controller: {joint_observer_hz: 0}\nsim: {"});
  requireMet(beforeTheHold(variant(without_observer)));
}

TEST_CASE("with the force axes' former damping (40/s) the heavy payload still rocks at 0.3 s") {
  // The control experiment of the test above: the same task with controller.force.kd = 40, the
  // joint disturbance observer off and the law before the moment integrals' hold, as in the
  // round that found it: with the observer, or with the hold, the sample meets its targets at
  // 40/s too.
  Edits edits = kHeavyNarrowBase;
  edits.push_back({"sim: {", "controller: {force: {kd: 40}, joint_observer_hz: 0}\nsim: {"});
  requireMissed(beforeTheHold(variant(edits)));
}

namespace {

/// A task file of tests/hybrid/data with each `from` replaced by its `to`.
task::HybridTask dataTask(const std::string& name, const Edits& edits = {}) {
  const std::string file = std::string(TASKFRAME_SOURCE_DIR) + "/tests/hybrid/data/" + name;
  return task::readHybridTask(yaml::Reader::fromString(edited(readText(file), edits), file));
}

}  // namespace

TEST_CASE("a base landing on its rim at the touch lands flat: the moment integral holds") {
  // Arc sample 157 (tests/hybrid/data/envelope_rim_landing.yaml; docs/hybrid-control.md,
  // "Default gains"): 0.28 kg on a 2.3 cm base at −3.91 N, the model's payload 46 % light. The
  // touch puts the base on its rim, where the estimate's moment is the support's whole
  // capacity. The moment integrals hold while the base turns back from there, and it lands
  // flat: f_z max 0.039 N after the settling. Integrating on (the control below) they gather
  // the rim's moment while it turns back, and it lands past the support onto the other rim:
  // 0.55 N against the 0.39 N bound.
  requireMet(dataTask("envelope_rim_landing.yaml"),  // arc sample 157
             sim::HybridRunOptions{});               // the campaign's start, 1 cm up
  // Before the hold, the moments' proportional term on the rim was what tipped the base back
  // before the integral overshot: it meets the targets that way too.
  requireMet(beforeTheHold(dataTask("envelope_rim_landing.yaml")), sim::HybridRunOptions{});
}

TEST_CASE("with neither the hold nor a moment term on the rim the base rocks at 0.3 s") {
  // The control experiment of both runs above: the integral running while the base turns back,
  // and no proportional term on the moments (today's default).
  task::HybridTask task = dataTask("envelope_rim_landing.yaml");
  task.settings.controller.hold_moments_turning_back = false;
  requireMissed(task, sim::HybridRunOptions{});
}

TEST_CASE("a heavy payload after a light touch lands flat without a moment term on the rim") {
  // Arc sample 111 (tests/hybrid/data/envelope_light_touch_landing.yaml; docs/hybrid-control.md,
  // "Default gains"): 3.53 kg on a 3.5 cm base at −1.04 N, whose support holds 0.034 N·m. The
  // touch bounces the base off the plane for 47 ms and it lands on its rim. With no
  // proportional term on the moments it turns back only as fast as the integral's held moment
  // drives it, and lands 0.41 s after the touch with f_z 0.20 N off. With the term on the rim
  // (the test below, controller.force.kp 0.5) it turns back faster, lands 0.31 s after the
  // touch, and that landing bounces: f_z 0.55 N short for 10 ms, 0.37 N off over the 10 ms mean
  // against the 0.3 N bound.
  requireMet(dataTask("envelope_light_touch_landing.yaml"), sim::HybridRunOptions{});
}

TEST_CASE("with the moments' proportional term on the rim the heavy payload lands hard") {
  requireMissed(dataTask("envelope_light_touch_landing.yaml",
                         {{"controller:\n", "controller:\n  force: {kp: 0.5}\n"}}),
                sim::HybridRunOptions{});
}

TEST_CASE("a tall heavy payload on a narrow base: no moment term while the base is flat") {
  // Sample 193 of the spline campaign (tests/hybrid/data/envelope_flat_moments.yaml;
  // docs/hybrid-control.md, "Default gains"): 3.0 kg, 23.6 cm tall, on a 2.3 cm base at −1.94 N
  // (the support holds 0.045 N·m), 0.19 m/s, the joint disturbance observer off (with it the
  // pair below meets its targets either way). Under the law before the moment integrals' hold
  // the moments' proportional term acted only while the base was on its rim: f_z max 0.22 N
  // after the settling. With it on every step (the test below) it turns the estimate's fast
  // content into commanded moment while the base is flat, and the base goes from rim to rim
  // 0.38 s into the slide: 0.34 N against the 0.3 N bound. Today's default has no term there.
  requireMet(dataTask("envelope_flat_moments.yaml"), sim::HybridRunOptions{});
  requireMet(beforeTheHold(dataTask("envelope_flat_moments.yaml")), sim::HybridRunOptions{});
}

TEST_CASE("with the moments' proportional term while flat too the tall payload rocks") {
  // The control experiment of the test above under the law before the hold: the term on every
  // step (ControllerSettings::rim_fraction = 0). With the hold it meets the targets either way.
  task::HybridTask task = beforeTheHold(dataTask("envelope_flat_moments.yaml"));
  task.settings.controller.rim_fraction = 0;
  requireMissed(task, sim::HybridRunOptions{});
}

TEST_CASE("a light payload on a 1 cm base stays flat through the corner: force integral in W") {
  // Sample 470 of the envelope campaign (tests/hybrid/data/envelope_corner_turn.yaml;
  // docs/hybrid-control.md, "The force integral in W"): the moments' integral holds the model's
  // errors about o_T, 0.19 N·m here against a support of 0.012 N·m, and those are fixed in W.
  // Kept in T's axes, it turned a quarter turn with T in the corner's blend: the base tipped
  // there and stayed tipped while the integral converged again at the rate the rim allows
  // (tilt max 1.9°, f_z rms 0.061 N). Kept in W: tilt max 0.034°, f_z rms 0.030 N.
  requireMet(dataTask("envelope_corner_turn.yaml"), sim::HybridRunOptions{});
}

TEST_CASE("a touch's impact is not where the force reference starts: the base lands flat") {
  // Sample 325 of the envelope campaign (tests/hybrid/data/envelope_touch_impact.yaml;
  // docs/hybrid-control.md, "Phases"): 1.42 kg touches at 1 cm/s, a 43 N impact, and at the
  // switch the filtered estimate reads f_z −15.4 N and moments (−0.42, 0.30) N·m against the
  // support's 0.039 N·m. The slide's references blended from those values pressed the base onto
  // its rim and lifted the payload off the plane for 38 ms: f_z max 0.63 N after the settling
  // (bound 0.3 N). Started between 0 and the reference: f_z max 0.09 N.
  requireMet(dataTask("envelope_touch_impact.yaml"), sim::HybridRunOptions{});
}

TEST_CASE("through a touch's impact the force loop holds: the payload stays on the plane") {
  // Sample 128 of the envelope campaign (tests/hybrid/data/envelope_touch_hold.yaml;
  // docs/hybrid-control.md, "Through an impact"): 3.94 kg touches at 1 cm/s, a 67 N impact, and
  // the estimate reads f_z −29 N against the −1.12 N reference: the impact through the filter
  // and the model's inertial error (m − m̂) a_c of the deceleration. Answered, the loop's error
  // of +28 N pulled the payload off the plane and the contact was lost. Held (no proportional
  // term, the integral frozen) until the payload follows the command again and the filter has
  // forgotten it: f_z max 0.03 N. The hold is the impact's only: a few filter memories, not the
  // slide.
  const task::HybridTask task = dataTask("envelope_touch_hold.yaml");
  const sim::HybridRunResult run = sim::runHybrid(task, sim::HybridRunOptions{});
  REQUIRE_FALSE(run.refusal);
  const Verdict v = envelopeTargets(task, run);
  INFO(v.why);
  CHECK(v.met);
  CHECK(run.impact_hold_steps > 0);
  CHECK(run.impact_hold_steps <= 100);
}

TEST_CASE("a heavy payload tipped onto its rim by the touch: the rotation damped at once") {
  // Sample 139 of the envelope campaign (tests/hybrid/data/envelope_touch_rocking.yaml;
  // docs/hybrid-control.md, "Default gains"): 4.84 kg on a 2.3 cm base at −1.18 N, a support of
  // 0.027 N·m. The touch tips the base onto its rim; damped at the loop's rate, 1 / (4 dt) =
  // 250/s, the rotation stops before the base leaves the plane's full face: f_z max 0.024 N
  // after the settling, the base on at least 5 of its 8 ring points. At the motion loop's 75/s
  // (the test below) it rocks from rim to rim for 0.35 s: 0.36 N against the 0.3 N bound.
  requireMet(dataTask("envelope_touch_rocking.yaml"), sim::HybridRunOptions{});
  requireMet(beforeTheHold(dataTask("envelope_touch_rocking.yaml")), sim::HybridRunOptions{});
}

TEST_CASE("with the rotations damped at the motion loop's 75/s the heavy payload still rocks") {
  // Under the law before the moment integrals' hold, as in the round that found it: with the
  // hold the sample meets its targets at 75/s too.
  requireMissed(beforeTheHold(dataTask(
                    "envelope_touch_rocking.yaml",
                    {{"controller:\n", "controller:\n  force: {kd: [40, 40, 40, 75, 75, 75]}\n"}})),
                sim::HybridRunOptions{});
}

TEST_CASE(
    "unmodelled joint friction around a circle: the observer cancels it, the base stays flat") {
  // Sample 15 of the circle campaign (tests/hybrid/data/envelope_circle_joint_friction.yaml;
  // docs/hybrid-control.md, "The joint disturbance observer"): 0.08 kg on a 7.3 cm base at
  // −1.06 N, 0.23 m/s around an 8.3 cm circle over 0.94 N·m·s/rad of the plant's joint friction.
  // With the observer f_z rms 0.041 N after the settling (bound 0.05 N); without it (the test
  // below) the moment the wrist joints' friction puts on the base grows as their speeds turn
  // with the circle, the moment loop trails it, and the payload lifts (contact lost).
  requireMet(dataTask("envelope_circle_joint_friction.yaml"), sim::HybridRunOptions{});
}

TEST_CASE("without the joint disturbance observer the light payload lifts off the circle") {
  requireMissed(dataTask("envelope_circle_joint_friction.yaml",
                         {{"controller:\n", "controller:\n  joint_observer_hz: 0\n"}}),
                sim::HybridRunOptions{});
}

namespace {

/// Sample 465's payload and force on tasks/cylinder_slide.yaml (the test below): 0.053 kg on a
/// 1.3 cm base pressed at −30 N.
const Edits kLightPressedHard = {
    {"f_z: -10", "f_z: -30"},
    {"radius: 0.04, height: 0.12, mass: 0.8", "radius: 0.0128, height: 0.077, mass: 0.0525"},
    {"grasp: {xyz: [0, 0, 0.06], rpy: [3.141592653589793, 0, 0]}", "grasp: top-face"}};

/// rad: the payload's largest tilt in the slide after 0.3 s, at the plant's `contact_erp`.
double slideTilt(double contact_erp) {
  task::HybridTask task = variant(kLightPressedHard);
  task.settings.scene.contact_erp = contact_erp;
  const sim::HybridRunResult run = sim::runHybrid(task, shortOptions(-1));
  REQUIRE_FALSE(run.refusal);
  REQUIRE_FALSE(run.contact_lost);
  return sim::evaluateHybrid(task, run, 0.3).tilt_max;
}

}  // namespace

TEST_CASE("a light payload pressed hard: the tilt is the plant's, gone at contact_erp 0.8") {
  // docs/hybrid-control.md, "Plant fidelity": at Bullet's contact error reduction (0.2) the
  // base keeps a pattern of penetration depths across its ring, a steady tilt with the moments
  // at zero, beyond the envelope's 0.1°; correcting 80 % of the depth per step leaves a rigid
  // plane's flat base. The controller is the same in both runs.
  const double tilt_bullet = slideTilt(0.2);
  const double tilt_corrected = slideTilt(0.8);
  INFO("tilt at 0.2: " << tilt_bullet << " rad, at 0.8: " << tilt_corrected << " rad");
  CHECK(tilt_bullet > 0.1 * M_PI / 180);
  CHECK(tilt_corrected <= 0.1 * M_PI / 180);
}
