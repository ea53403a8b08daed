// aarch64 Linux under qemu-aarch64: the same interface over POSIX system calls (no stdio, so
// no hidden buffers). firmware_main runs on a stack of its own, mapped and painted before it
// starts, with a no-access guard page below it (like the boards' MPU guard), so the stack's
// high-water mark is measured as on the boards. Instructions are not counted here.
#include <fcntl.h>
#include <sys/mman.h>
#include <time.h>
#include <ucontext.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>

#include "platform.hpp"

namespace {
int g_argc = 0;
char** g_argv = nullptr;

constexpr std::size_t kStackBytes = 1024 * 1024;  // boot copies a prepared model through it
constexpr std::size_t kGuardBytes = 64 * 1024;    // no access (any page size up to 64 KiB)
constexpr std::uint32_t kStackPaint = 0xC0FFEE55u;
std::uint32_t* g_stack_bottom = nullptr;  // lowest usable word, above the guard
std::uint32_t* g_stack_top = nullptr;
ucontext_t g_main_context, g_firmware_context;
int g_exit_code = 0;

void run_firmware() { g_exit_code = incontact::target::firmware_main(); }
}  // namespace

// command_line() re-joins argv the way semihosting hands it over.
int main(int argc, char** argv) {
  g_argc = argc;
  g_argv = argv;
  void* const map = ::mmap(nullptr, kGuardBytes + kStackBytes, PROT_READ | PROT_WRITE,
                           MAP_PRIVATE | MAP_ANONYMOUS | MAP_STACK, -1, 0);
  if (map == MAP_FAILED || ::mprotect(map, kGuardBytes, PROT_NONE) != 0) {
    incontact::target::write("platform: cannot map the firmware stack\n");
    return 125;
  }
  g_stack_bottom = reinterpret_cast<std::uint32_t*>(static_cast<unsigned char*>(map) + kGuardBytes);
  g_stack_top = g_stack_bottom + kStackBytes / sizeof(std::uint32_t);
  for (std::uint32_t* word = g_stack_bottom; word < g_stack_top;) *word++ = kStackPaint;
  if (::getcontext(&g_firmware_context) != 0) return 125;
  g_firmware_context.uc_stack.ss_sp = g_stack_bottom;
  g_firmware_context.uc_stack.ss_size = kStackBytes;
  g_firmware_context.uc_link = &g_main_context;
  ::makecontext(&g_firmware_context, run_firmware, 0);
  if (::swapcontext(&g_main_context, &g_firmware_context) != 0) return 125;
  return g_exit_code;
}

namespace incontact::target {

void write(const char* text) {
  std::size_t left = std::strlen(text);
  while (left > 0) {
    const ssize_t n = ::write(1, text, left);
    if (n <= 0) return;
    text += n;
    left -= static_cast<std::size_t>(n);
  }
}

void exit(int code) { ::_exit(code); }

int command_line(char* buf, int capacity) {
  int n = 0;
  for (int i = 0; i < g_argc; ++i) {
    for (const char* s = g_argv[i]; *s && n + 1 < capacity; ++s) buf[n++] = *s;
    if (i + 1 < g_argc && n + 1 < capacity) buf[n++] = ' ';
  }
  if (capacity <= 0) return -1;
  buf[n] = '\0';
  return n;
}

int open_read(const char* path) { return ::open(path, O_RDONLY); }
int open_write(const char* path) { return ::open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644); }

long read(int handle, void* buf, std::size_t bytes) {
  std::size_t done = 0;
  auto* out = static_cast<unsigned char*>(buf);
  while (done < bytes) {
    const ssize_t n = ::read(handle, out + done, bytes - done);
    if (n < 0) return -1;
    if (n == 0) break;
    done += static_cast<std::size_t>(n);
  }
  return static_cast<long>(done);
}

bool write_file(int handle, const void* buf, std::size_t bytes) {
  return ::write(handle, buf, bytes) == static_cast<ssize_t>(bytes);
}

void close(int handle) { ::close(handle); }

double seconds() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

bool instructions_available() { return false; }
std::uint64_t instructions() { return 0; }

std::size_t stack_size() { return g_stack_bottom == nullptr ? 0 : kStackBytes; }

// The lowest word that lost its paint marks the deepest the stack ever went.
std::size_t stack_high_water() {
  if (g_stack_bottom == nullptr) return 0;
  const std::uint32_t* word = g_stack_bottom;
  while (word < g_stack_top && *word == kStackPaint) ++word;
  return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(g_stack_top) -
                                  reinterpret_cast<std::uintptr_t>(word));
}

std::size_t repaint_stack() {
  if (g_stack_bottom == nullptr) return 0;
  std::uint32_t* const here = static_cast<std::uint32_t*>(__builtin_frame_address(0)) - 32;
  for (std::uint32_t* word = g_stack_bottom; word < here;) *word++ = kStackPaint;
  return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(g_stack_top) -
                                  reinterpret_cast<std::uintptr_t>(here));
}

}  // namespace incontact::target
