// The MPS2 boards under qemu-system-arm: console, exit code and host files over ARM
// semihosting (`bkpt 0xAB`, r0 = operation, r1 = argument block), instruction counting with
// SysTick under -icount (docs/porting.md, "Embedded recipes").
#include <cstdint>

#include "platform.hpp"

namespace {

enum Semihost : int {
  kOpen = 0x01, kClose = 0x02, kWrite0 = 0x04, kWrite = 0x05, kRead = 0x06,
  kGetCmdline = 0x15, kExitExtended = 0x20, kElapsed = 0x30, kTickFrequency = 0x31,
};

int semihost(int operation, const void* argument) {
  register int r0 __asm__("r0") = operation;
  register const void* r1 __asm__("r1") = argument;
  __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

std::uintptr_t word(const void* p) { return reinterpret_cast<std::uintptr_t>(p); }

std::size_t length(const char* s) {
  std::size_t n = 0;
  while (s[n] != '\0') ++n;
  return n;
}

int open_mode(const char* path, std::uintptr_t mode) {  // mode 0 = "r", 4 = "w" (binary: +1)
  const std::uintptr_t block[3] = {word(path), mode, length(path)};
  return semihost(kOpen, block);
}

inline volatile std::uint32_t& reg(std::uintptr_t address) {
  return *reinterpret_cast<volatile std::uint32_t*>(address);
}
constexpr std::uintptr_t kSysTickCtrl = 0xE000E010, kSysTickLoad = 0xE000E014,
                         kSysTickVal = 0xE000E018;
constexpr std::uint32_t kSysTickReload = 0x00FFFFFFu;

volatile std::uint32_t g_systick_wraps = 0;
std::uint64_t g_calibration_instructions = 0;  // known instruction count of the probe loop
std::uint64_t g_calibration_ticks = 0;         // SysTick ticks it took

std::uint64_t ticks() {
  std::uint32_t wraps, value;
  do {
    wraps = g_systick_wraps;
    value = reg(kSysTickVal);
  } while (wraps != g_systick_wraps);
  return (static_cast<std::uint64_t>(wraps) << 24) + (kSysTickReload - value);
}

// SysTick counts processor clocks; under -icount one instruction is a fixed slice of virtual
// time, so ticks are proportional to instructions. The ratio is measured on a loop whose
// instruction count is known: 1 + 2 * kLoops (subs + bne per iteration).
void calibrate() {
  reg(kSysTickLoad) = kSysTickReload;
  reg(kSysTickVal) = 0;
  reg(kSysTickCtrl) = 0x7;  // processor clock, interrupt on wrap, enabled
  // Writing VAL clears it to 0; the count starts from LOAD at the next tick.
  for (int i = 0; i < 100000 && reg(kSysTickVal) == 0; ++i) {
  }
  constexpr std::uint32_t kLoops = 1000000;
  const std::uint64_t start = ticks();
  std::uint32_t counter = kLoops;
  __asm__ volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(counter) : : "cc");
  g_calibration_ticks = ticks() - start;
  g_calibration_instructions = 1 + 2ull * kLoops;
}

}  // namespace

extern "C" void SysTick_Handler() { g_systick_wraps = g_systick_wraps + 1; }

namespace incontact::target {

void write(const char* text) { semihost(kWrite0, text); }

void exit(int code) {
  // ADP_Stopped_ApplicationExit with the status: QEMU exits with `code`.
  const std::uintptr_t block[2] = {0x20026, static_cast<std::uintptr_t>(code)};
  for (;;) semihost(kExitExtended, block);
}

int command_line(char* buf, int capacity) {
  std::uintptr_t block[2] = {word(buf), static_cast<std::uintptr_t>(capacity)};
  if (semihost(kGetCmdline, block) != 0) return -1;
  return static_cast<int>(block[1]);
}

int open_read(const char* path) { return open_mode(path, 1); }
int open_write(const char* path) { return open_mode(path, 5); }

long read(int handle, void* buf, std::size_t bytes) {
  const std::uintptr_t block[3] = {static_cast<std::uintptr_t>(handle), word(buf), bytes};
  const int not_read = semihost(kRead, block);  // the bytes *not* transferred
  if (not_read < 0 || static_cast<std::size_t>(not_read) > bytes) return -1;
  return static_cast<long>(bytes - static_cast<std::size_t>(not_read));
}

bool write_file(int handle, const void* buf, std::size_t bytes) {
  const std::uintptr_t block[3] = {static_cast<std::uintptr_t>(handle), word(buf), bytes};
  return semihost(kWrite, block) == 0;
}

void close(int handle) {
  const std::uintptr_t block[1] = {static_cast<std::uintptr_t>(handle)};
  semihost(kClose, block);
}

// The heap is not linked at all on the boards (target.cmake's --wrap guard): nothing to count.
bool heap_counted() { return false; }
std::uint64_t heap_calls() { return 0; }

double seconds() {
  static double tick = 0;  // s per tick of SYS_ELAPSED
  if (tick == 0) {
    const int frequency = semihost(kTickFrequency, nullptr);
    if (frequency <= 0) return -1;
    tick = 1.0 / frequency;
  }
  std::uint32_t block[2] = {0, 0};  // the 64-bit count, low word first
  if (semihost(kElapsed, block) != 0) return -1;
  return static_cast<double>((static_cast<std::uint64_t>(block[1]) << 32) | block[0]) * tick;
}

bool instructions_available() { return true; }

std::uint64_t instructions() {
  if (g_calibration_ticks == 0) calibrate();
  return ticks() * g_calibration_instructions / g_calibration_ticks;
}

}  // namespace incontact::target
