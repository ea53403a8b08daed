#include "heap_counter.hpp"

#include <dlfcn.h>

#include <atomic>
#include <cstdlib>

namespace {
std::atomic<std::size_t> g_allocations{0};

template <typename Fn>
Fn next(const char* name) {
  return reinterpret_cast<Fn>(dlsym(RTLD_NEXT, name));
}
}  // namespace

namespace incontact::test {
std::size_t heap_allocations() { return g_allocations.load(std::memory_order_relaxed); }
}  // namespace incontact::test

// Under AddressSanitizer the sanitizer owns malloc: no interposer (and no counting; the tests
// that count carry the label "heap", which the sanitizer stage does not run).
#if defined(__SANITIZE_ADDRESS__)
#define INCONTACT_HEAP_COUNTER_OFF 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define INCONTACT_HEAP_COUNTER_OFF 1
#endif
#endif

#ifndef INCONTACT_HEAP_COUNTER_OFF
// glibc's dlsym may call calloc before the real one is known: serve those from a static pool.
namespace {
alignas(16) char g_bootstrap[4096];
std::size_t g_bootstrap_used = 0;
bool in_bootstrap(void* p) {
  return p >= static_cast<void*>(g_bootstrap) && p < static_cast<void*>(g_bootstrap + sizeof g_bootstrap);
}
}  // namespace

extern "C" {

void* malloc(std::size_t n) {
  static auto real = next<void* (*)(std::size_t)>("malloc");
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return real(n);
}

void* calloc(std::size_t count, std::size_t size) {
  static void* (*real)(std::size_t, std::size_t) = nullptr;
  static bool resolving = false;
  if (!real) {
    if (resolving) {
      std::size_t bytes = (count * size + 15) & ~static_cast<std::size_t>(15);
      if (g_bootstrap_used + bytes > sizeof g_bootstrap) return nullptr;
      void* p = g_bootstrap + g_bootstrap_used;
      g_bootstrap_used += bytes;
      return p;  // static storage is already zero
    }
    resolving = true;
    real = next<void* (*)(std::size_t, std::size_t)>("calloc");
    resolving = false;
  }
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return real(count, size);
}

void* realloc(void* p, std::size_t n) {
  static auto real = next<void* (*)(void*, std::size_t)>("realloc");
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return real(p, n);
}

void free(void* p) {
  static auto real = next<void (*)(void*)>("free");
  if (in_bootstrap(p)) return;
  real(p);
}

int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  static auto real = next<int (*)(void**, std::size_t, std::size_t)>("posix_memalign");
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return real(out, alignment, n);
}

void* aligned_alloc(std::size_t alignment, std::size_t n) {
  static auto real = next<void* (*)(std::size_t, std::size_t)>("aligned_alloc");
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return real(alignment, n);
}

}  // extern "C"
#endif  // INCONTACT_HEAP_COUNTER_OFF
