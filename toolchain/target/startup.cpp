// Reset and fault handling for the MPS2 boards (Cortex-M4F / M7) under QEMU
// (docs/porting.md, "Embedded recipes"): FPU on before any float instruction, .data copied,
// .bss zeroed, the program stack painted and guarded by the MPU, static constructors run,
// firmware_main() on the program stack (PSP), exit through semihosting. Exceptions use the
// handler stack (MSP), so a program-stack overflow still reaches its fault handler, which
// prints the status registers and exits non-zero like every fault.
#include <cstdint>

#include "platform.hpp"
#include "tiny_format.hpp"

extern "C" {
extern std::uint32_t __data_load[], __data_start[], __data_end[];
extern std::uint32_t __bss_start[], __bss_end[];
extern std::uint32_t __stack_bottom[], __stack_top[], __handler_stack_top[];
void __libc_init_array();
void Reset_Handler();
void NMI_Handler();
void HardFault_Handler();
void MemManage_Handler();
void BusFault_Handler();
void UsageFault_Handler();
void Unexpected_Handler();
void SysTick_Handler();
void _init() {}  // __libc_init_array calls it; nothing to do without crti.o
void _fini() {}
}

namespace {

inline volatile std::uint32_t& reg(std::uintptr_t address) {
  return *reinterpret_cast<volatile std::uint32_t*>(address);
}

constexpr std::uint32_t kStackPaint = 0xC0FFEE55u;
constexpr std::uint32_t kStackGuardBytes = 32;  // the MPU's smallest region

// PMSAv7 MPU: no access to the 1 MiB below RAM nor to the bottom 32 bytes of the program
// stack; everything else keeps the default memory map (PRIVDEFENA).
void guard_stack() {
  constexpr std::uintptr_t kMpuCtrl = 0xE000ED94, kMpuRnr = 0xE000ED98, kMpuRbar = 0xE000ED9C,
                           kMpuRasr = 0xE000EDA0;
  auto region = [](std::uint32_t number, std::uintptr_t base, std::uint32_t log2_size) {
    reg(kMpuRnr) = number;
    reg(kMpuRbar) = static_cast<std::uint32_t>(base);
    // XN, AP = 000 (no access), SIZE = log2 - 1, enabled.
    reg(kMpuRasr) = (1u << 28) | ((log2_size - 1) << 1) | 1u;
  };
  region(0, 0x1FF00000u, 20);
  region(1, reinterpret_cast<std::uintptr_t>(__stack_bottom), 5);
  static_assert(kStackGuardBytes == 1u << 5, "guard region size");
  reg(kMpuCtrl) = (1u << 2) | 1u;  // PRIVDEFENA | ENABLE
  __asm__ volatile("dsb\n\tisb" ::: "memory");
}

// Runs the firmware on the program stack: PSP = top of .stack, CONTROL.SPSEL = 1.
[[noreturn, gnu::noinline]] void run_on_program_stack() {
  __asm__ volatile(
      "msr psp, %0\n\t"
      "mrs r0, control\n\t"
      "orr r0, r0, #2\n\t"
      "msr control, r0\n\t"
      "isb"
      :
      : "r"(__stack_top)
      : "r0", "memory");
  incontact::target::exit(incontact::target::firmware_main());
}

[[noreturn]] void fault(const char* name, int code) {
  incontact::target::Line line;
  line.str("FAULT ").str(name)
      .str(" CFSR=").hex(reg(0xE000ED28)).str(" HFSR=").hex(reg(0xE000ED2C))
      .str(" MMFAR=").hex(reg(0xE000ED34)).str(" BFAR=").hex(reg(0xE000ED38)).endl();
  incontact::target::exit(code);
}

}  // namespace

namespace incontact::target {

std::size_t stack_size() {
  return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(__stack_top) -
                                  reinterpret_cast<std::uintptr_t>(__stack_bottom));
}

// The lowest word that lost its paint marks the deepest the stack ever went.
std::size_t stack_high_water() {
  const std::uint32_t* word = __stack_bottom + kStackGuardBytes / sizeof(std::uint32_t);
  while (word < __stack_top && *word == kStackPaint) ++word;
  return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(__stack_top) -
                                  reinterpret_cast<std::uintptr_t>(word));
}

std::size_t repaint_stack() {
  std::uint32_t* const here = static_cast<std::uint32_t*>(__builtin_frame_address(0)) - 32;
  for (std::uint32_t* word = __stack_bottom + kStackGuardBytes / sizeof(std::uint32_t); word < here;) {
    *word++ = kStackPaint;
  }
  return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(__stack_top) -
                                  reinterpret_cast<std::uintptr_t>(here));
}

}  // namespace incontact::target

extern "C" void Reset_Handler() {
  // CPACR: full access to CP10 and CP11 (the FPU), then let the write take effect.
  reg(0xE000ED88) |= 0xFu << 20;
  __asm__ volatile("dsb\n\tisb" ::: "memory");
  // Usage, bus and memory-management faults get their own handlers; divide by zero traps.
  reg(0xE000ED24) |= (1u << 16) | (1u << 17) | (1u << 18);
  reg(0xE000ED14) |= 1u << 4;

  const std::uint32_t* src = __data_load;
  for (std::uint32_t* dst = __data_start; dst < __data_end;) *dst++ = *src++;
  for (std::uint32_t* dst = __bss_start; dst < __bss_end;) *dst++ = 0;
  // Reset runs on the handler stack: the whole program stack is free to paint.
  for (std::uint32_t* word = __stack_bottom; word < __stack_top;) *word++ = kStackPaint;
  guard_stack();

  __libc_init_array();
  run_on_program_stack();
}

extern "C" void NMI_Handler() { fault("NMI", 120); }
extern "C" void HardFault_Handler() { fault("HardFault", 121); }
extern "C" void MemManage_Handler() { fault("MemManage", 122); }
extern "C" void BusFault_Handler() { fault("BusFault", 123); }
extern "C" void UsageFault_Handler() { fault("UsageFault", 124); }
extern "C" void Unexpected_Handler() { fault("unexpected interrupt", 125); }

// newlib's assert() ends here; its own version prints through fiprintf, which allocates.
extern "C" [[noreturn]] void __assert_func(const char* file, int line_number, const char* function,
                                           const char* expression) {
  incontact::target::Line line;
  line.str("ASSERT ").str(file).str(":").num(line_number).str(" ").str(function ? function : "")
      .str(": ").str(expression).endl();
  incontact::target::exit(126);
}

using Handler = void (*)();
// Initial stack pointer, then the Cortex-M system exceptions. No peripheral interrupts used.
extern "C" __attribute__((section(".isr_vector"), used)) const Handler g_vector_table[16] = {
    reinterpret_cast<Handler>(__handler_stack_top),
    Reset_Handler,
    NMI_Handler,
    HardFault_Handler,
    MemManage_Handler,
    BusFault_Handler,
    UsageFault_Handler,
    nullptr, nullptr, nullptr, nullptr,
    Unexpected_Handler,  // SVCall
    Unexpected_Handler,  // debug monitor
    nullptr,
    Unexpected_Handler,  // PendSV
    SysTick_Handler,
};
