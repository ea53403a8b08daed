// POSIX UDP implementation of Transport: the only part of port/ that touches sockets.
#pragma once

#include <cstdint>

#include "incontact/port/fri_types.hpp"
#include "incontact/port/transport.hpp"

namespace incontact::port {

struct UdpConfig {
  std::uint16_t port = fri::kDefaultRemotePort;  // 0: any free port (see local_port())
  std::uint32_t bind_address = 0;                // host order; 0 = INADDR_ANY
  std::uint32_t receive_timeout_us = 100000;     // 0 = block forever
};

class UdpTransport final : public Transport {
 public:
  UdpTransport() = default;
  ~UdpTransport() override;
  UdpTransport(const UdpTransport&) = delete;
  UdpTransport& operator=(const UdpTransport&) = delete;

  // Opens and binds; false (and errno set) on failure.
  bool open(const UdpConfig& config);
  void close();
  bool is_open() const { return fd_ >= 0; }
  std::uint16_t local_port() const { return local_port_; }
  bool set_receive_timeout(std::uint32_t timeout_us);

  Received receive(std::uint8_t* buffer, std::size_t capacity) override;
  // receive() without waiting: a datagram already queued, else timeout.
  Received poll(std::uint8_t* buffer, std::size_t capacity);
  bool send(const std::uint8_t* data, std::size_t size, const Endpoint& to) override;

 private:
  int fd_ = -1;
  std::uint32_t timeout_us_ = 0;
  std::uint16_t local_port_ = 0;
};

// CLOCK_MONOTONIC in seconds: the session's `now`.
double monotonic_seconds();
// Sleeps until CLOCK_MONOTONIC reaches t (seconds, absolute: clock_nanosleep TIMER_ABSTIME).
void sleep_until(double t);
// The calling process under SCHED_FIFO at `priority` (1..99) with its memory locked; false
// (errno set, nothing changed) when the system refuses (no CAP_SYS_NICE / RLIMIT_RTPRIO).
bool request_realtime(int priority);

}  // namespace incontact::port
