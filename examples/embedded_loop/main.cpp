// hybrid_driver TASK_FILE [SECONDS]: a robot driver's 1 kHz loop around taskframe's hybrid
// controller. Each cycle reads q, q̇ and the wrist wrench from the arm, asks control::HybridLoop
// for τ and writes τ to the arm; an operator thread changes the references meanwhile. The "arm"
// here is a stand-in that holds still (replace FakeArm by your robot's interface): the point is
// the loop's shape, its timing and that a cycle allocates nothing.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <new>
#include <thread>

#include "taskframe/control/hybrid_loop.hpp"
#include "taskframe/task/hybrid_task_reader.hpp"
#include "taskframe/yaml/spec_error.hpp"

namespace {

// Counts the heap allocations of this program, to show that a control cycle makes none.
std::atomic<long> g_allocations = 0;

/// Stand-in for a torque-controlled arm with a wrist force/torque sensor.
struct FakeArm {
  Eigen::VectorXd q = (Eigen::VectorXd(6) << 0, -1.5708, 1.5708, -1.5708, -1.5708, 0).finished();
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(6);
  taskframe::control::Vector6d wrench_tool =
      (taskframe::control::Vector6d() << 0.3, -0.2, -7.3, 0.01, -0.01, 0.005).finished();
  void read(Eigen::VectorXd& q_out, Eigen::VectorXd& qd_out,
            taskframe::control::Vector6d& wrench_out) const {
    q_out = q;
    qd_out = qd;
    wrench_out = wrench_tool;
  }
  void write(const Eigen::VectorXd& /*tau*/) {}
};

}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

int main(int argc, char** argv) {
  using namespace taskframe;
  using Clock = std::chrono::steady_clock;
  if (argc < 2) {
    std::fprintf(stderr, "usage: hybrid_driver TASK_FILE [SECONDS]\n");
    return 2;
  }
  const double seconds = argc > 2 ? std::strtod(argv[2], nullptr) : 1.0;
  try {
    const task::HybridTask task = task::readHybridTask(argv[1]);  // validated, no YAML past here
    control::HybridLoop loop(task);
    const auto period = std::chrono::duration<double>(loop.dt());
    const long cycles = static_cast<long>(seconds / loop.dt());

    // The operator: raises every reference offset a little each 100 ms (they act in the phases
    // in contact; the loop picks a new set up at its next cycle, without waiting).
    std::atomic<bool> done = false;
    std::thread operator_thread([&] {
      for (int i = 1; !done; ++i) {
        loop.setReferenceOffsets(control::Vector6d::Constant(1e-4 * i));
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    });

    FakeArm arm;
    Eigen::VectorXd q(6), qd(6);
    control::Vector6d wrench;
    double worst_us = 0;
    long late = 0, allocations = 0;
    Clock::time_point next = Clock::now();
    for (long k = 0; k < cycles; ++k) {
      const long before = g_allocations;
      const Clock::time_point start = Clock::now();
      arm.read(q, qd, wrench);
      const control::LoopStatus status = loop.step(q, qd, wrench);
      arm.write(loop.torque());
      const double us = std::chrono::duration<double, std::micro>(Clock::now() - start).count();
      allocations += g_allocations - before;
      worst_us = std::max(worst_us, us);
      if (status == control::LoopStatus::kDiverged) {
        std::fprintf(stderr, "diverged at t = %.3f s: stop the arm\n", loop.time());
        break;
      }
      if (k % 250 == 0) {
        std::printf("t = %5.3f s  phase %-8s  tau = [", loop.time(), loop.phaseName().c_str());
        for (int j = 0; j < 6; ++j) std::printf(" %8.3f", loop.torque()[j]);
        std::printf(" ] N m\n");
      }
      next += std::chrono::duration_cast<Clock::duration>(period);
      if (Clock::now() > next) ++late;
      std::this_thread::sleep_until(next);
    }
    done = true;
    operator_thread.join();
    std::printf("%ld cycles of %.0f us: worst cycle %.1f us, %ld late, %ld allocations\n", cycles,
                loop.dt() * 1e6, worst_us, late, allocations);
    return allocations == 0 ? 0 : 1;
  } catch (const yaml::SpecError& e) {
    std::fprintf(stderr, "%s\n", e.what());  // FILE:LINE:COL: error: message
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
