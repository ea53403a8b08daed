// SMSC LAN9118 (datasheet register map): the direct registers, the MAC's indirect CSRs through
// MAC_CSR_CMD / MAC_CSR_DATA, TX command words A and B before the data, RX status then data.
#include "lan9118.hpp"

namespace incontact::target::lan9118 {

namespace {

// Where the boards map it (QEMU's mps2.c, as the FPGA images): AN500 at 0xA0000000, AN386 at
// 0x40200000.
#ifdef INCONTACT_MPS2_AN500
constexpr std::uintptr_t kBase = 0xA0000000;
#else
constexpr std::uintptr_t kBase = 0x40200000;
#endif
enum Register : std::uintptr_t {
  kRxData = 0x00, kTxData = 0x20, kRxStatus = 0x40, kTxStatus = 0x48, kIdRev = 0x50, kIntEn = 0x5C,
  kIrqCfg = 0x54, kIntSts = 0x58, kFifoInt = 0x68, kTxCfg = 0x70, kGptCfg = 0x8C, kHwCfg = 0x74, kRxDpCtrl = 0x78, kRxFifoInf = 0x7C, kTxFifoInf = 0x80, kPmtCtrl = 0x84,
  kMacCsrCmd = 0xA4, kMacCsrData = 0xA8,
};
enum MacCsr : std::uint32_t { kMacCr = 1, kAddrH = 2, kAddrL = 3 };
constexpr std::uint32_t kMacRxEn = 1u << 2, kMacTxEn = 1u << 3, kCsrBusy = 1u << 31, kCsrRead = 1u << 30;

// Its interrupt: line 13 of the NVIC on both boards (QEMU's mps2.c).
constexpr std::uint32_t kIrq = 13;
constexpr std::uintptr_t kNvicSetEnable = 0xE000E100, kNvicClearEnable = 0xE000E180, kNvicClearPending = 0xE000E280;
volatile std::uint32_t& nvic(std::uintptr_t address) { return *reinterpret_cast<volatile std::uint32_t*>(address); }

volatile std::uint32_t& reg(std::uintptr_t offset) { return *reinterpret_cast<volatile std::uint32_t*>(kBase + offset); }

// Reading a FIFO port pops it: the value is read and dropped.
void pop(std::uintptr_t offset) {
  const std::uint32_t dropped = reg(offset);
  static_cast<void>(dropped);
}

bool wait_clear(std::uintptr_t offset, std::uint32_t mask) {
  for (int i = 0; i < 100000; ++i)
    if ((reg(offset) & mask) == 0) return true;
  return false;
}

std::uint32_t mac_read(std::uint32_t index) {
  reg(kMacCsrCmd) = kCsrBusy | kCsrRead | index;
  wait_clear(kMacCsrCmd, kCsrBusy);
  return reg(kMacCsrData);
}

void mac_write(std::uint32_t index, std::uint32_t value) {
  reg(kMacCsrData) = value;
  reg(kMacCsrCmd) = kCsrBusy | index;
  wait_clear(kMacCsrCmd, kCsrBusy);
}

}  // namespace

bool open(std::uint8_t mac[6], std::uint32_t wake_us) {
  if ((reg(kIdRev) >> 16) != 0x0118) return false;
  reg(kHwCfg) = 1;  // soft reset
  if (!wait_clear(kHwCfg, 1)) return false;
  for (int i = 0; i < 100000 && (reg(kPmtCtrl) & 1) == 0; ++i) {  // READY
  }
  reg(kIrqCfg) = (1u << 8) | (1u << 4) | 1u;  // IRQ_EN, active high, push-pull
  reg(kFifoInt) = 0;                          // RX status level 0: a status waiting raises RSFL
  std::uint32_t ticks = wake_us / 100;        // the timer counts at 10 kHz
  if (ticks < 1) ticks = 1;
  if (ticks > 0xFFFF) ticks = 0xFFFF;
  reg(kGptCfg) = (1u << 29) | ticks;          // TIMER_EN, reload
  reg(kIntEn) = (1u << 3) | (1u << 19);       // RSFL, GPT_INT
  const std::uint32_t low = mac_read(kAddrL), high = mac_read(kAddrH);
  for (int i = 0; i < 4; ++i) mac[i] = static_cast<std::uint8_t>(low >> (8 * i));
  mac[4] = static_cast<std::uint8_t>(high);
  mac[5] = static_cast<std::uint8_t>(high >> 8);
  mac_write(kMacCr, mac_read(kMacCr) | kMacRxEn | kMacTxEn);
  reg(kTxCfg) = 1u << 1;  // TX_ON
  return true;
}

void wait() {
  constexpr std::uint32_t kLine = 1u << kIrq;
  __asm__ volatile("cpsid i" ::: "memory");
  reg(kIntSts) = 0xFFFFFFFFu;  // the level follows the FIFO: set again if a status waits
  nvic(kNvicSetEnable) = kLine;
  if (((reg(kRxFifoInf) >> 16) & 0xFF) == 0) __asm__ volatile("dsb\n\twfi" ::: "memory");
  nvic(kNvicClearEnable) = kLine;
  nvic(kNvicClearPending) = kLine;
  __asm__ volatile("cpsie i\n\tisb" ::: "memory");
}

std::size_t receive(std::uint8_t* buffer, std::size_t capacity) {
  if (((reg(kRxFifoInf) >> 16) & 0xFF) == 0) return 0;  // no status waiting
  const std::uint32_t status = reg(kRxStatus);
  const std::size_t length = (status >> 16) & 0x3FFF;  // with the 4-byte FCS
  const std::size_t words = (length + 3) / 4;
  if (length < 4 || length - 4 > capacity || (status & (1u << 15)) != 0) {  // too long, or the error summary
    if (words >= 4) {
      reg(kRxDpCtrl) = 1u << 31;  // fast-forward past the frame
      wait_clear(kRxDpCtrl, 1u << 31);
    } else {
      for (std::size_t i = 0; i < words; ++i) pop(kRxData);
    }
    return 0;
  }
  const std::size_t size = length - 4;
  for (std::size_t i = 0; i < words; ++i) {
    const std::uint32_t w = reg(kRxData);
    for (std::size_t b = 0; b < 4; ++b) {
      const std::size_t at = 4 * i + b;
      if (at < size) buffer[at] = static_cast<std::uint8_t>(w >> (8 * b));
    }
  }
  return size;
}

bool send(const std::uint8_t* frame, std::size_t size) {
  const std::size_t words = (size + 3) / 4;
  if (size == 0 || size > 1514 || (reg(kTxFifoInf) & 0xFFFF) < 4 * words + 8) return false;
  reg(kTxData) = (1u << 13) | (1u << 12) | static_cast<std::uint32_t>(size);  // A: first and last segment
  reg(kTxData) = static_cast<std::uint32_t>(size);                            // B: tag 0, packet length
  for (std::size_t i = 0; i < words; ++i) {
    std::uint32_t w = 0;
    for (std::size_t b = 0; b < 4; ++b) {
      const std::size_t at = 4 * i + b;
      if (at < size) w |= static_cast<std::uint32_t>(frame[at]) << (8 * b);
    }
    reg(kTxData) = w;
  }
  while (((reg(kTxFifoInf) >> 16) & 0xFF) != 0) pop(kTxStatus);  // drop the TX statuses
  return true;
}

}  // namespace incontact::target::lan9118
