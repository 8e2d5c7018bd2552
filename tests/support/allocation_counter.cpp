#include "support/allocation_counter.hpp"

#include <cstdlib>
#include <new>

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
long g_allocations = 0;  // a plain counter: counting must not allocate
}  // namespace

namespace taskframe::test {
bool countsMalloc() { return TASKFRAME_COUNT_MALLOC != 0; }
long allocationCount() { return g_allocations; }
}  // namespace taskframe::test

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
