// The "application" role: one cycle of the remote side, Sunrise-client style: receive (with
// the transport's timeout), step the session, answer the KRC at once. The remote belongs to
// one KRC (KrcPeer): a datagram from anyone else is dropped, counted and never answered.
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

// The KRC this remote answers. FRI has no authentication, so "the KRC" is an address and port:
// the one given (a zero address or port: any, until pinned), pinned to the first sender of a
// valid measurement that matches, for the rest of the session (docs/fri-port.md, "The KRC peer").
class KrcPeer {
 public:
  KrcPeer() = default;
  explicit KrcPeer(const Endpoint& expected) : endpoint_(expected), pinned_(expected.address != 0 && expected.port != 0) {}

  // Whether a datagram from `from` may reach the session; counts it as foreign when not.
  bool admits(const Endpoint& from) {
    const bool ok = pinned_ ? from == endpoint_
                            : (endpoint_.address == 0 || endpoint_.address == from.address) &&
                                  (endpoint_.port == 0 || endpoint_.port == from.port);
    if (!ok) ++foreign_;
    return ok;
  }
  // `from` sent a valid measurement: it is the KRC from now on.
  void pin(const Endpoint& from) {
    if (pinned_) return;
    endpoint_ = from;
    pinned_ = true;
  }
  bool pinned() const { return pinned_; }
  const Endpoint& endpoint() const { return endpoint_; }
  std::uint32_t foreign() const { return foreign_; }  // datagrams dropped: not from the KRC

 private:
  Endpoint endpoint_{};
  bool pinned_ = false;
  std::uint32_t foreign_ = 0;
};

// Returns what the receive saw (ReceiveStatus::foreign: a datagram dropped by `peer`); a reply
// (if any) has been sent to the KRC. A foreign datagram runs only the watchdog, as a timeout does.
template <class Skill>
ReceiveStatus remote_cycle(Transport& transport, Session<Skill>& session, KrcPeer& peer, CycleBuffers& buffers,
                           double (*clock)()) {
  const Received r = transport.receive(buffers.rx, sizeof buffers.rx);
  const double now = clock();
  const bool datagram = r.status == ReceiveStatus::datagram;
  if (!datagram || !peer.admits(r.from)) {
    session.step(nullptr, 0, now, buffers.tx, sizeof buffers.tx);  // watchdog only
    return datagram ? ReceiveStatus::foreign : r.status;
  }
  const std::uint32_t accepted = session.counters().accepted;
  const std::size_t n = session.step(buffers.rx, r.size, now, buffers.tx, sizeof buffers.tx);
  if (session.counters().accepted != accepted) peer.pin(r.from);
  if (n > 0) transport.send(buffers.tx, n, r.from);
  return r.status;
}

}  // namespace incontact::port
