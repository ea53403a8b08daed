// The MPS2 boards' Ethernet controller, an SMSC LAN9118 (0xA0000000 on the AN500, 0x40200000
// on the AN386; QEMU emulates it;
// `-nic user,...` connects it to the host): polled, no interrupts, one frame at a time through
// its FIFOs. Used by the FRI board firmware (tests/target/firmware/fri_board.cpp).
#pragma once

#include <cstddef>
#include <cstdint>

namespace incontact::target::lan9118 {

// Resets the controller, reads the MAC address QEMU gave it (-nic mac=...), enables receive
// and transmit, and starts its general-purpose timer (10 kHz) to interrupt every `wake_us`
// (at least 100 us): wait() returns at least that often. False if no LAN9118 answers (its ID
// register).
bool open(std::uint8_t mac[6], std::uint32_t wake_us);
// One received frame (without its FCS) copied into `buffer`: its size, 0 if none is waiting,
// or a frame larger than `capacity` dropped (also 0).
std::size_t receive(std::uint8_t* buffer, std::size_t capacity);
// Sleeps (wfi) until a frame is waiting, the timer's period has passed or another interrupt
// is pending (SysTick). The
// controller's interrupt line is enabled in the NVIC only while interrupts are masked, so it
// wakes the core without being taken (no vector for it).
void wait();
// Queues one frame for transmission (the controller appends the FCS).
bool send(const std::uint8_t* frame, std::size_t size);

}  // namespace incontact::target::lan9118
