#pragma once
// Counts heap allocations in this test program (operator new is replaced in alloc_counter.cpp).
namespace taskframe::test {
long allocationCount();
}
