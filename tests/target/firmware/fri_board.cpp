// The FRI remote as a bare-metal firmware: the exported skill (incontact export, in flash),
// port::SkillRate, SkillClient and Session with the host controller's configuration
// (app::run_controller: the model's period, its demonstrated wrench envelope, the default
// limits), answering the KRC's datagrams over the board's Ethernet (LAN9118, polled) with the
// minimal UDP/IPv4 of port/ethernet_udp.hpp. No OS, no heap. Under QEMU the host reaches it
// through `-nic user,hostfwd=udp:...` (toolchain/target/board-remote.sh; docs/porting.md,
// "Hardware in the loop").
//   fri_board_<cfg> [port=49938] [idle_exit_ms=1000] [wait_ms=60000]
// Exits 0 when no datagram came for idle_exit_ms after the first, with a summary line:
// the session's counters, guest instructions per FRI cycle (frame in -> reply out; under
// -icount), over all answers and over those in CMD (the skill stepped), and the wall-clock
// time the board took to answer.
#include <cstdint>
#include <cstring>

#include "incontact/port/ethernet_udp.hpp"
#include "incontact/port/session.hpp"
#include "incontact/port/skill_client.hpp"
#include "incontact/port/skill_rate.hpp"
#include "incontact/skill_controller.hpp"
#include "lan9118.hpp"
#include "platform.hpp"
#include "tiny_format.hpp"
#include INCONTACT_EXPORTED_HEADER

namespace t = incontact::target;
namespace port = incontact::port;
namespace eth = incontact::port::ethernet;
namespace exported = incontact::exported::INCONTACT_EXPORTED_NAME;

namespace {

using Spec = exported::Spec;
using Scalar = Spec::Scalar;
using Controller = incontact::SkillController<Spec>;
using Client = port::SkillClient<Controller>;
using Rate = port::SkillRate<Client>;

Controller g_controller;
#define INCONTACT_STRINGIFY2(x) #x
#define INCONTACT_STRINGIFY(x) INCONTACT_STRINGIFY2(x)
constexpr const char* kConfig = INCONTACT_STRINGIFY(INCONTACT_EXPORTED_NAME);

// The address QEMU's user network gives its first guest; the host forwards to it.
constexpr std::uint32_t kAddress = 0x0A00020F;  // 10.0.2.15

[[gnu::noinline]] void load_from_flash() {
  incontact::PreparedModel<Spec> prepared;
  exported::fill(prepared);
  g_controller.load_prepared(prepared);
}

// As app::run_controller: the skill steps at its model's period, the limits keep the
// demonstrated wrench envelope with their default margins.
port::SessionConfig<Scalar> session_config() {
  port::SessionConfig<Scalar> config;
  config.default_period = static_cast<double>(g_controller.model().period);
  port::demonstrated_wrench_envelope(g_controller.model(), config.limits.wrench_min, config.limits.wrench_max);
  return config;
}

unsigned long option(const char* const* argv, int argc, const char* name, unsigned long fallback) {
  const std::size_t n = std::strlen(name);
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], name, n) == 0 && argv[i][n] == '=') {
      unsigned long v = 0;
      for (const char* s = argv[i] + n + 1; *s >= '0' && *s <= '9'; ++s) v = v * 10 + static_cast<unsigned long>(*s - '0');
      return v;
    }
  }
  return fallback;
}

struct Statistics {
  std::uint32_t frames = 0, arp = 0, bad_checksum = 0, datagrams = 0, replies = 0, send_failed = 0;
  std::uint64_t instructions_sum = 0, instructions_max = 0;  // per answered datagram
  std::uint64_t command_sum = 0, command_max = 0;            // per answer in CMD (the skill stepped)
  std::uint32_t commands = 0;
  double answer_sum = 0, answer_max = 0;                     // s, frame read -> reply queued
};

std::uint8_t g_rx[eth::kMaxFrame], g_tx[eth::kMaxFrame];


}  // namespace

int incontact::target::firmware_main() {
  const char* argv[8];
  const int argc = t::arguments(argv, 8);
  eth::Interface self;
  self.address = kAddress;
  self.port = static_cast<std::uint16_t>(option(argv, argc, "port", port::fri::kDefaultRemotePort));
  const double idle_exit = static_cast<double>(option(argv, argc, "idle_exit_ms", 1000)) * 1e-3;
  const double wait = static_cast<double>(option(argv, argc, "wait_ms", 60000)) * 1e-3;
  if (t::seconds() < 0) {
    t::write("fri_board: no wall clock (semihosting SYS_ELAPSED)\n");
    return 3;
  }
  load_from_flash();
  const port::SessionConfig<Scalar> config = session_config();
  // wait() returns at least every quarter period: without datagrams the session's watchdog
  // looks four times per period (as app::run_controller's receive timeout).
  if (!t::lan9118::open(self.mac.bytes, static_cast<std::uint32_t>(config.default_period * 1e6 / 4))) {
    t::write("fri_board: no LAN9118 answers\n");
    return 3;
  }
  t::instructions();  // SysTick runs from here on (calibrated once)
  static Client client(g_controller, config);
  static Rate rate(client, config.default_period);
  static port::Session<Rate> session(rate, config);

  eth::Peer everyone;
  std::memset(everyone.mac.bytes, 0xFF, 6);
  t::lan9118::send(g_tx, eth::arp(self, everyone, 1, g_tx));  // announce the address
  t::Line()
      .str("fri_board: ")
      .str(kConfig)
      .str(" answers FRI on 10.0.2.15, UDP port ")
      .unum(self.port)
      .endl();

  Statistics s;
  const double start = t::seconds();
  double last = -1, last_step = start;
  std::uint16_t ip_id = 0;
  for (;;) {
    const std::size_t n = t::lan9118::receive(g_rx, sizeof g_rx);
    double now = t::seconds();
    if (n == 0) {
      t::lan9118::wait();
      if (now - last_step >= session.period() / 4) {  // the watchdog looks four times per period
        session.step(nullptr, 0, now, g_tx + eth::kUdpOffset, port::fri::kCmdSize);
        last_step = now;
      }
      if (last >= 0 ? now - last >= idle_exit : now - start >= wait) break;
      continue;
    }
    const std::uint64_t begin = t::instructions();
    ++s.frames;
    const eth::Frame f = eth::parse(self, g_rx, n);
    if (f.kind == eth::Kind::arp_request) {
      ++s.arp;
      t::lan9118::send(g_tx, eth::arp(self, f.from, 2, g_tx));
      continue;
    }
    if (f.kind == eth::Kind::bad_checksum) ++s.bad_checksum;
    if (f.kind != eth::Kind::datagram) continue;
    ++s.datagrams;
    last = last_step = now;
    const std::uint32_t commanded = session.counters().cycles_commanded;
    const std::size_t reply = session.step(f.payload, f.size, now, g_tx + eth::kUdpOffset, port::fri::kCmdSize);
    if (reply == 0) continue;
    const std::size_t size = eth::udp(self, f.from, reply, ip_id++, g_tx);
    if (size == 0 || !t::lan9118::send(g_tx, size)) {
      ++s.send_failed;
      continue;
    }
    ++s.replies;
    const std::uint64_t spent = t::instructions() - begin;
    s.instructions_sum += spent;
    if (spent > s.instructions_max) s.instructions_max = spent;
    if (session.counters().cycles_commanded != commanded) {
      ++s.commands;
      s.command_sum += spent;
      if (spent > s.command_max) s.command_max = spent;
    }
    const double answer = t::seconds() - now;
    s.answer_sum += answer;
    if (answer > s.answer_max) s.answer_max = answer;
  }
  const port::SessionCounters& c = session.counters();
  const std::uint32_t answered = s.replies > 0 ? s.replies : 1;
  t::Line()
      .str("fri_board summary: accepted=")
      .unum(c.accepted)
      .str(" replies=")
      .unum(s.replies)
      .str(" commanded=")
      .unum(c.cycles_commanded)
      .str(" skill_steps=")
      .unum(rate.skill_steps())
      .str(" seeds=")
      .unum(c.seeds)
      .str(" link_losses=")
      .unum(c.link_losses)
      .str(" frames=")
      .unum(s.frames)
      .str(" arp=")
      .unum(s.arp)
      .str(" bad_checksum=")
      .unum(s.bad_checksum)
      .str(" send_failed=")
      .unum(s.send_failed)
      .str(" cycle_instructions_mean=")
      .unum(s.instructions_sum / answered)
      .str(" cycle_instructions_max=")
      .unum(s.instructions_max)
      .str(" command_instructions_mean=")
      .unum(s.command_sum / (s.commands > 0 ? s.commands : 1))
      .str(" command_instructions_max=")
      .unum(s.command_max)
      .str(" answer_mean_us=")
      .unum(static_cast<unsigned long long>(s.answer_sum / answered * 1e6))
      .str(" answer_max_us=")
      .unum(static_cast<unsigned long long>(s.answer_max * 1e6))
      .endl();
  return s.replies > 0 ? 0 : 1;
}
