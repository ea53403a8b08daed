// What a test firmware needs from the board it runs on: a console, an exit code, host files
// (golden data), an instruction counter and the stack high-water mark. Implemented for the
// MPS2 boards over semihosting (platform_mps2.cpp) and for Linux (platform_linux.cpp).
// No heap, no stdio, no exceptions anywhere below this interface.
#pragma once

#include <cstddef>
#include <cstdint>

namespace incontact::target {

void write(const char* text);                 // console (stdout of QEMU)
[[noreturn]] void exit(int code);             // becomes QEMU's exit status
int command_line(char* buf, int capacity);    // length, or -1; NUL-terminated

// Host files. open() returns a handle >= 0 or -1; read() returns the bytes read, -1 on error.
int open_read(const char* path);
int open_write(const char* path);
long read(int handle, void* buf, std::size_t bytes);
bool write_file(int handle, const void* buf, std::size_t bytes);
void close(int handle);

// Guest instructions since an arbitrary origin; meaningful under QEMU -icount only
// (instructions_available() says whether the platform counts at all).
bool instructions_available();
std::uint64_t instructions();

// Wall-clock seconds since an arbitrary origin, for a firmware that keeps time with a real
// peer (the FRI watchdog): semihosting SYS_ELAPSED / SYS_TICKFREQ on the boards (QEMU answers
// with the host's clock, whatever -icount does to virtual time), CLOCK_MONOTONIC on Linux;
// negative where there is no such clock.
double seconds();

// Bytes of stack ever used since reset (painted stack), 0 where not measured, and the
// stack's size (the boards' .stack; on Linux the mapped stack firmware_main runs on).
std::size_t stack_high_water();
std::size_t stack_size();
// Paints the free stack below the caller again, so that a later stack_high_water() minus
// the returned depth (bytes in use at the call) is what the code run in between used.
std::size_t repaint_stack();

// Calls into the heap (malloc, free, operator new/delete, ...) since start, where the heap
// exists and is counted (heap_counted(): Linux, whose static glibc brings malloc; the link
// wraps every entry point with a counter, heap_guard_linux.cpp). On the boards the heap is
// not linked at all (target.cmake's guard): heap_counted() is false there.
bool heap_counted();
std::uint64_t heap_calls();

// The command line split at spaces into a static buffer: argv[0] is the program.
// Returns argc (at most `max`).
int arguments(const char** argv, int max);

// Defined by each firmware or program: its entry point, called by the platform's startup
// (Reset_Handler on the boards, main() on Linux); the return value is the exit code.
int firmware_main();

}  // namespace incontact::target
