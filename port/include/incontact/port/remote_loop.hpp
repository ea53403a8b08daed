// The "application" role: one cycle of the remote side, Sunrise-client style: receive (with
// the transport's timeout), step the session, answer the sender at once.
#pragma once

#include <cstddef>
#include <cstdint>

#include "incontact/port/session.hpp"
#include "incontact/port/transport.hpp"

namespace incontact::port {

struct CycleBuffers {
  std::uint8_t rx[2048];
  std::uint8_t tx[fri::kCmdSize];
};

// Returns what the receive saw; a reply (if any) has been sent to the datagram's source.
template <class Skill>
ReceiveStatus remote_cycle(Transport& transport, Session<Skill>& session, CycleBuffers& buffers, double (*clock)()) {
  const Received r = transport.receive(buffers.rx, sizeof buffers.rx);
  const double now = clock();
  if (r.status != ReceiveStatus::datagram) {
    session.step(nullptr, 0, now, buffers.tx, sizeof buffers.tx);  // watchdog only
    return r.status;
  }
  const std::size_t n = session.step(buffers.rx, r.size, now, buffers.tx, sizeof buffers.tx);
  if (n > 0) transport.send(buffers.tx, n, r.from);
  return r.status;
}

}  // namespace incontact::port
