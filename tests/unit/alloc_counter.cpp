#include "alloc_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

// GCC says so with __SANITIZE_*__, clang only through __has_feature.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define ILDVS_ALLOC_COUNTER_NEW_ONLY 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define ILDVS_ALLOC_COUNTER_NEW_ONLY 1
#endif
#endif

namespace {
std::atomic<std::uint64_t> g_allocations{0};
}

namespace ildvs::testing {
std::uint64_t allocation_count() {
  return g_allocations.load(std::memory_order_relaxed);
}
#ifdef ILDVS_ALLOC_COUNTER_NEW_ONLY
bool counts_malloc() {
  return false;
}
#else
bool counts_malloc() {
  return true;
}
#endif
}  // namespace ildvs::testing

#ifndef ILDVS_ALLOC_COUNTER_NEW_ONLY
// glibc's own entry points: the definitions below interpose malloc for the whole process and forward to them.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);

void* malloc(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(alignment, n);
}
void* memalign(std::size_t alignment, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  void* p = __libc_memalign(alignment, n);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
}
#else
// Sanitizer builds: count operator new (the sanitizer runtime keeps malloc).
void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
#endif
