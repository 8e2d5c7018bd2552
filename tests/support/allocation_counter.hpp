#pragma once
// Counts heap allocations in a test program, for the "allocates nothing" checks (docs/style.md).
// Every test program links tests/support/allocation_counter.cpp, which replaces the global
// operator new/delete and, on glibc without AddressSanitizer, malloc/calloc/realloc too: Eigen
// allocates with malloc, not new. (Eigen's EIGEN_RUNTIME_NO_MALLOC would only check code compiled
// with it, not the library.) Under ASan the malloc family belongs to the sanitizer and only
// operator new is counted. The counter is a plain integer: the tests are single-threaded.

namespace taskframe::test {

/// True when malloc/calloc/realloc are counted as well as operator new.
bool countsMalloc();

/// Allocations counted since the program started.
long allocationCount();

/// Number of heap allocations made by `call`.
template <typename Call>
long allocationsIn(Call&& call) {
  const long before = allocationCount();
  call();
  return allocationCount() - before;
}

}  // namespace taskframe::test
