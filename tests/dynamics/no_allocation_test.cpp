// No heap allocation in the hot calls once the Workspace exists (issue 2). Eigen's
// EIGEN_RUNTIME_NO_MALLOC would only check code compiled with it (not the library), so this
// program counts every allocation itself: it replaces the global operator new/delete and, on
// glibc without AddressSanitizer, malloc/calloc/realloc too (Eigen allocates with malloc, not new).
// Under ASan the malloc family belongs to the sanitizer and only operator new is counted.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <new>

#include "dynamics/test_robots.hpp"
#include "taskframe/dynamics/crba.hpp"
#include "taskframe/dynamics/dynamics.hpp"
#include "taskframe/dynamics/rnea.hpp"
#include "taskframe/kinematics/forward_kinematics.hpp"
#include "taskframe/kinematics/jacobian.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define TASKFRAME_COUNT_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TASKFRAME_COUNT_MALLOC 0
#endif
#endif
#if !defined(TASKFRAME_COUNT_MALLOC) && defined(__GLIBC__)
#define TASKFRAME_COUNT_MALLOC 1
#endif
#ifndef TASKFRAME_COUNT_MALLOC
#define TASKFRAME_COUNT_MALLOC 0
#endif

namespace {
// Plain ints: the counters must not allocate, and the tests are single-threaded.
long g_allocations = 0;
}  // namespace

#if TASKFRAME_COUNT_MALLOC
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
#if !TASKFRAME_COUNT_MALLOC
  ++g_allocations;
#endif
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
#if !TASKFRAME_COUNT_MALLOC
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

using namespace taskframe;

/// Number of heap allocations made by `call`.
template <typename Call>
long allocationsIn(Call&& call) {
  const long before = g_allocations;
  call();
  return g_allocations - before;
}

}  // namespace

TEST_CASE("the counter sees allocations (Eigen's malloc and operator new)", "[dynamics][alloc]") {
  // Without this the test below could pass because nothing is counted.
  // Explicit ::operator new calls (unlike new-expressions) may not be elided by the compiler.
  CHECK(allocationsIn([] { ::operator delete(::operator new(16)); }) == 1);
#if TASKFRAME_COUNT_MALLOC
  CHECK(allocationsIn([] {
          Eigen::VectorXd v(100);
          v.setZero();
          REQUIRE(v.sum() == 0);
        }) == 1);
#endif
}

TEST_CASE("kinematics and dynamics allocate nothing once the workspace exists",
          "[dynamics][alloc]") {
  std::mt19937 rng(31);
  for (const auto& robot : testing::propertyRobots()) {
    INFO(robot.name);
    model::Workspace ws(robot);
    Eigen::VectorXd q, qd;
    testing::randomState(robot, rng, q, qd);
    const Eigen::VectorXd qdd = Eigen::VectorXd::Constant(robot.dof(), 0.3);
    const Eigen::VectorXd tau = Eigen::VectorXd::Constant(robot.dof(), 1.0);
    const Eigen::Vector3d point(0.1, 0.0, 0.05);
    const int last = robot.dof() - 1;
    double sink = 0;  // keeps the results alive
    CHECK(allocationsIn([&] { kinematics::forwardKinematics(robot, ws, q); }) == 0);
    CHECK(allocationsIn([&] { sink += dynamics::rnea(robot, ws, q, qd, qdd)[0]; }) == 0);
    CHECK(allocationsIn([&] { sink += dynamics::crba(robot, ws, q)(0, 0); }) == 0);
    CHECK(allocationsIn([&] { sink += dynamics::gravity(robot, ws, q)[0]; }) == 0);
    CHECK(allocationsIn([&] { sink += dynamics::coriolis(robot, ws, q, qd)[0]; }) == 0);
    CHECK(allocationsIn([&] { sink += dynamics::nonlinearEffects(robot, ws, q, qd)[0]; }) == 0);
    CHECK(allocationsIn([&] { sink += dynamics::forwardDynamics(robot, ws, q, qd, tau)[0]; }) == 0);
    CHECK(allocationsIn([&] { sink += dynamics::kineticEnergy(robot, ws, q, qd); }) == 0);
    CHECK(allocationsIn([&] { sink += dynamics::potentialEnergy(robot, ws, q); }) == 0);
    CHECK(allocationsIn([&] { sink += kinematics::toolJacobian(robot, ws, q)(0, 0); }) == 0);
    CHECK(allocationsIn(
              [&] { sink += kinematics::pointJacobian(robot, ws, q, last, point)(0, 0); }) == 0);
    CHECK(allocationsIn([&] { sink += kinematics::toolJdotQdot(robot, ws, q, qd)[0]; }) == 0);
    CHECK(allocationsIn(
              [&] { sink += kinematics::pointJdotQdot(robot, ws, q, qd, last, point)[0]; }) == 0);
    CHECK(std::isfinite(sink));
  }
}
