// The project's own FRI remotes that behave as KUKA's sample applications do (written from
// the friComm.h layout and the samples' observable behaviour, not from their code), for the
// end-to-end runs against `incontact robot` (test_sample_remotes.cpp):
//   --mode joint         joint position: mirrors cmdJntPos + cmdJntPosFriOffset, in CMD adds a
//                        0.05 rad, 0.5 Hz sine on joint 1; flags 0x0001; ready 10
//   --mode cartesian     Cartesian pose + wrench: mirrors the applied setpoint (cmdCartPos and
//                        its FRI offset), in CMD pushes 2 N down; flags 0x0500 (the KRL's
//                        stiffness kept); ready 10
//   --mode wait-perfect  as cartesian, the ready flag raised only after a measurement in MON
//                        says quality PERFECT
// Each answers every measurement at once (to its sender) and ends when $FRI_TO_INT[1] == -1
// (exit 0), or after 10 s without a measurement (exit 2). Last line:
//   sample remote: measurements=N cmd=M ready_at=K stopped=1
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "incontact/port/codec.hpp"
#include "incontact/port/udp_transport.hpp"
#include "incontact/port/wire_map.hpp"

namespace {

using namespace incontact;
namespace fri = port::fri;

enum class Mode { joint, cartesian, wait_perfect };

int usage() {
  std::fprintf(stderr, "usage: sample_remote --mode joint|cartesian|wait-perfect --port P\n");
  return 64;
}

}  // namespace

int main(int argc, char** argv) {
  Mode mode = Mode::joint;
  long port_number = fri::kDefaultRemotePort;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--mode" && value == "joint") {
      mode = Mode::joint;
    } else if (key == "--mode" && value == "cartesian") {
      mode = Mode::cartesian;
    } else if (key == "--mode" && value == "wait-perfect") {
      mode = Mode::wait_perfect;
    } else if (key == "--port") {
      port_number = std::strtol(value.c_str(), nullptr, 10);
    } else {
      return usage();
    }
  }
  if (argc % 2 != 1 || port_number < 1 || port_number > 65535) return usage();
  port::UdpTransport link;
  port::UdpConfig udp;
  udp.port = static_cast<std::uint16_t>(port_number);
  if (!link.open(udp) || !link.set_receive_timeout(10000000)) {
    std::fprintf(stderr, "sample_remote: cannot open UDP port %ld\n", port_number);
    return 1;
  }
  std::uint8_t rx[2048];
  std::uint8_t tx[fri::kCmdSize];
  long measurements = 0, in_cmd = 0, ready_at = -1;
  bool seen_perfect = false, stopped = false;
  std::uint16_t seq = 0;
  fri::JointArray joints_at_start{};
  double cmd_time = 0;
  while (!stopped) {
    const port::Received r = link.receive(rx, sizeof rx);
    if (r.status == port::ReceiveStatus::timeout) break;
    fri::MsrDatagram m;
    if (r.status != port::ReceiveStatus::datagram || !fri::decode(rx, r.size, m).ok()) continue;
    ++measurements;
    if (m.krl.integer[0] == -1) stopped = true;  // $FRI_TO_INT[1]: the KRL asks us to stop
    const bool cmd = m.intf.state == fri::State::cmd;
    if (m.intf.state == fri::State::mon && m.intf.quality == fri::Quality::perfect) seen_perfect = true;
    const bool ready = mode != Mode::wait_perfect || seen_perfect;
    if (ready && ready_at < 0) ready_at = measurements;
    fri::CmdDatagram c;
    c.head.send_seq = ++seq;
    c.head.refl_seq = m.head.send_seq;
    c.krl.integer[0] = ready ? 10 : 0;
    for (std::size_t i = 0; i < fri::kJoints; ++i) c.cmd.jnt_pos[i] = m.data.cmd_jnt_pos[i] + m.data.cmd_jnt_pos_fri_offset[i];
    c.cmd.cart_pos = port::applied_setpoint(m.data);
    if (cmd) {
      if (in_cmd == 0) joints_at_start = c.cmd.jnt_pos;
      ++in_cmd;
      cmd_time += static_cast<double>(m.intf.desired_msr_sample_time);
    } else {
      cmd_time = 0;
    }
    if (mode == Mode::joint) {
      c.cmd.cmd_flags = fri::flags::joint_position;
      if (cmd) c.cmd.jnt_pos[0] = joints_at_start[0] + static_cast<float>(0.05 * std::sin(2 * M_PI * 0.5 * cmd_time));
    } else {
      c.cmd.cmd_flags = fri::flags::cart_position | fri::flags::tcp_wrench;
      if (cmd) c.cmd.add_tcp_ft[2] = 2.0f;  // the TCP's z: towards the button for the tool here
    }
    const std::size_t n = fri::encode(c, tx, sizeof tx);
    link.send(tx, n, r.from);
  }
  std::printf("sample remote: measurements=%ld cmd=%ld ready_at=%ld stopped=%d\n", measurements, in_cmd, ready_at,
              stopped ? 1 : 0);
  return stopped ? 0 : 2;
}
