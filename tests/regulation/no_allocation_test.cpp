// The control loop allocates nothing (STYLE.md, issue 7): RegulationController::torque for every
// law and hold mode, and the RobotBody calls the loop makes. Allocations are counted by replacing
// operator new and, on glibc without AddressSanitizer, malloc/calloc/realloc (Eigen allocates
// with malloc) — the same scheme as tests/dynamics/no_allocation_test.cpp.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <new>

#include "taskframe/control/regulation_task.hpp"
#include "taskframe/sim/robot_body.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define TASKFRAME_REGULATION_COUNT_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TASKFRAME_REGULATION_COUNT_MALLOC 0
#endif
#endif
#if !defined(TASKFRAME_REGULATION_COUNT_MALLOC) && defined(__GLIBC__)
#define TASKFRAME_REGULATION_COUNT_MALLOC 1
#endif
#ifndef TASKFRAME_REGULATION_COUNT_MALLOC
#define TASKFRAME_REGULATION_COUNT_MALLOC 0
#endif

namespace {
long g_allocations = 0;  // single-threaded tests; a plain counter cannot allocate
}

#if TASKFRAME_REGULATION_COUNT_MALLOC
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* malloc(std::size_t size) {
  ++g_allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  ++g_allocations;
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) {
  ++g_allocations;
  return __libc_realloc(pointer, size);
}
}
#endif

void* operator new(std::size_t size) {
#if !TASKFRAME_REGULATION_COUNT_MALLOC
  ++g_allocations;
#endif
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
#if !TASKFRAME_REGULATION_COUNT_MALLOC
  ++g_allocations;
#endif
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
  return operator new(size, tag);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {

template <typename Call>
long allocationsIn(Call&& call) {
  const long before = g_allocations;
  call();
  return g_allocations - before;
}

}  // namespace

TEST_CASE("the allocation counter counts", "[regulation][alloc]") {
  CHECK(allocationsIn([] { ::operator delete(::operator new(16)); }) == 1);
}

TEST_CASE("the regulation control loop allocates nothing", "[regulation][alloc]") {
  using namespace taskframe;
  const control::RegulationTask task = control::readRegulationTask(
      yaml::Reader::load(std::string(TASKFRAME_SOURCE_DIR) + "/tasks/exam_regulation.yaml"));
  sim::World world(task.robot);
  sim::RobotBody body(world, task.robot);
  body.setState(task.q0, task.qd0);
  Eigen::VectorXd q(2), qd(2), tau(2);
  for (const auto hold : {control::HoldCompensation::kNone, control::HoldCompensation::kMidpoint}) {
    for (const auto& spec : task.laws) {
      INFO(control::lawName(spec.law));
      control::RegulationController controller(task.robot, spec, task.dt, hold);
      body.jointPositions(q);
      body.jointVelocities(qd);
      controller.torque(q, qd, tau);  // the first call primes the hold prediction
      CHECK(allocationsIn([&] {
              body.jointPositions(q);
              body.jointVelocities(qd);
              controller.torque(q, qd, tau);
              body.applyTorques(tau);
            }) == 0);
      CHECK(tau.allFinite());
    }
  }
}
