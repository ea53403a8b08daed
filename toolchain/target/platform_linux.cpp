// aarch64 Linux under qemu-aarch64: the same interface over POSIX system calls (no stdio, so
// no hidden buffers). Instructions and stack are not measured here (see platform.hpp).
#include <fcntl.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>

#include "platform.hpp"

namespace {
int g_argc = 0;
char** g_argv = nullptr;
}  // namespace

// command_line() re-joins argv the way semihosting hands it over.
int main(int argc, char** argv) {
  g_argc = argc;
  g_argv = argv;
  return incontact::target::firmware_main();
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

bool instructions_available() { return false; }
std::uint64_t instructions() { return 0; }
std::size_t stack_high_water() { return 0; }
std::size_t stack_size() { return 0; }
std::size_t repaint_stack() { return 0; }

}  // namespace incontact::target
