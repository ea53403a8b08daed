// The heap proof on Linux, where static glibc brings malloc: the firmware is linked with
// -Wl,--wrap=SYM for every heap entry point (target.cmake, INCONTACT_HEAP_SYMBOLS_LINUX), so
// each call from the program, libstdc++ or libc's own callers of those names lands here, is
// counted and goes on to the real one. A firmware reads heap_calls() around its control steps:
// any call there fails it (skill_replay.cpp); target.heap_counter_catches_an_allocating_step shows that it would.
#include <cstddef>
#include <cstdint>
#include <new>

#include "platform.hpp"

namespace {
std::uint64_t g_heap_calls = 0;
}  // namespace

namespace incontact::target {
bool heap_counted() { return true; }
std::uint64_t heap_calls() { return g_heap_calls; }
}  // namespace incontact::target

#define INCONTACT_COUNTED(ret, name, params, args)   \
  ret __real_##name params;                          \
  ret __wrap_##name params {                         \
    ++g_heap_calls;                                  \
    return __real_##name args;                       \
  }

extern "C" {
INCONTACT_COUNTED(void*, malloc, (std::size_t n), (n))
INCONTACT_COUNTED(void, free, (void* p), (p))
INCONTACT_COUNTED(void*, calloc, (std::size_t n, std::size_t size), (n, size))
INCONTACT_COUNTED(void*, realloc, (void* p, std::size_t n), (p, n))
INCONTACT_COUNTED(void*, aligned_alloc, (std::size_t a, std::size_t n), (a, n))
INCONTACT_COUNTED(int, posix_memalign, (void** p, std::size_t a, std::size_t n), (p, a, n))
INCONTACT_COUNTED(void*, memalign, (std::size_t a, std::size_t n), (a, n))
INCONTACT_COUNTED(void*, valloc, (std::size_t n), (n))
INCONTACT_COUNTED(void*, pvalloc, (std::size_t n), (n))
// operator new and delete (size_t is unsigned long: _Znwm), plain, sized, nothrow, aligned.
INCONTACT_COUNTED(void*, _Znwm, (std::size_t n), (n))
INCONTACT_COUNTED(void*, _Znam, (std::size_t n), (n))
INCONTACT_COUNTED(void, _ZdlPv, (void* p), (p))
INCONTACT_COUNTED(void, _ZdaPv, (void* p), (p))
INCONTACT_COUNTED(void, _ZdlPvm, (void* p, std::size_t n), (p, n))
INCONTACT_COUNTED(void, _ZdaPvm, (void* p, std::size_t n), (p, n))
INCONTACT_COUNTED(void*, _ZnwmRKSt9nothrow_t, (std::size_t n, const std::nothrow_t& t), (n, t))
INCONTACT_COUNTED(void*, _ZnamRKSt9nothrow_t, (std::size_t n, const std::nothrow_t& t), (n, t))
INCONTACT_COUNTED(void, _ZdlPvRKSt9nothrow_t, (void* p, const std::nothrow_t& t), (p, t))
INCONTACT_COUNTED(void, _ZdaPvRKSt9nothrow_t, (void* p, const std::nothrow_t& t), (p, t))
INCONTACT_COUNTED(void*, _ZnwmSt11align_val_t, (std::size_t n, std::align_val_t a), (n, a))
INCONTACT_COUNTED(void*, _ZnamSt11align_val_t, (std::size_t n, std::align_val_t a), (n, a))
INCONTACT_COUNTED(void, _ZdlPvSt11align_val_t, (void* p, std::align_val_t a), (p, a))
INCONTACT_COUNTED(void, _ZdaPvSt11align_val_t, (void* p, std::align_val_t a), (p, a))
INCONTACT_COUNTED(void, _ZdlPvmSt11align_val_t, (void* p, std::size_t n, std::align_val_t a), (p, n, a))
INCONTACT_COUNTED(void, _ZdaPvmSt11align_val_t, (void* p, std::size_t n, std::align_val_t a), (p, n, a))
}
