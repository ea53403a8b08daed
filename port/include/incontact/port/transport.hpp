// Datagram transport seen by the remote side (the "connection" role): receive with a timeout,
// send to an endpoint. The session never sees sockets; tests and benchmarks may bring their own.
#pragma once

#include <cstddef>
#include <cstdint>

namespace incontact::port {

struct Endpoint {
  std::uint32_t address = 0;  // IPv4, host byte order
  std::uint16_t port = 0;
  bool operator==(const Endpoint& o) const { return address == o.address && port == o.port; }
};

inline constexpr std::uint32_t kLoopback = 0x7F000001u;  // 127.0.0.1

// foreign: only remote_cycle's (remote_loop.hpp), a datagram dropped as not from the KRC.
enum class ReceiveStatus : std::uint8_t { datagram, timeout, oversize, error, foreign };

struct Received {
  ReceiveStatus status = ReceiveStatus::timeout;
  std::size_t size = 0;  // bytes in the buffer when status == datagram
  Endpoint from{};
};

class Transport {
 public:
  virtual ~Transport() = default;
  // Waits at most the configured receive timeout for one datagram.
  virtual Received receive(std::uint8_t* buffer, std::size_t capacity) = 0;
  virtual bool send(const std::uint8_t* data, std::size_t size, const Endpoint& to) = 0;
};

}  // namespace incontact::port
