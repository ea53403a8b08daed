// POSIX UDP sockets for the FRI remote side (and the simulated KRC).
#include "incontact/port/udp_transport.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace incontact::port {

UdpTransport::~UdpTransport() { close(); }

bool UdpTransport::open(const UdpConfig& config) {
  close();
  fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd_ < 0) return false;
  int reuse = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &reuse, sizeof reuse);
  sockaddr_in addr;
  std::memset(&addr, 0, sizeof addr);
  addr.sin_family = AF_INET;
  addr.sin_port = htons(config.port);
  addr.sin_addr.s_addr = htonl(config.bind_address);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0 ||
      !set_receive_timeout(config.receive_timeout_us)) {
    const int saved = errno;
    close();
    errno = saved;
    return false;
  }
  socklen_t len = sizeof addr;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  local_port_ = ntohs(addr.sin_port);
  return true;
}

void UdpTransport::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  local_port_ = 0;
}

// The timeout is ppoll's (a high-resolution timer), not SO_RCVTIMEO's, which the kernel
// rounds up to its tick (4 to 10 ms): at 1 ms periods that would be several periods.
bool UdpTransport::set_receive_timeout(std::uint32_t timeout_us) {
  timeout_us_ = timeout_us;
  return true;
}

Received UdpTransport::receive(std::uint8_t* buffer, std::size_t capacity) {
  pollfd p{fd_, POLLIN, 0};
  timespec timeout{static_cast<time_t>(timeout_us_ / 1000000u), static_cast<long>(timeout_us_ % 1000000u) * 1000L};
  const int ready = ::ppoll(&p, 1, timeout_us_ == 0 ? nullptr : &timeout, nullptr);
  if (ready == 0) return Received{};  // timeout
  if (ready < 0) {
    Received r;
    r.status = errno == EINTR ? ReceiveStatus::timeout : ReceiveStatus::error;
    return r;
  }
  return poll(buffer, capacity);
}

Received UdpTransport::poll(std::uint8_t* buffer, std::size_t capacity) {
  Received r;
  sockaddr_in from;
  socklen_t len = sizeof from;
  // MSG_TRUNC: the true length, so an oversize datagram is seen as such, never cut to fit.
  const ssize_t n =
      ::recvfrom(fd_, buffer, capacity, MSG_TRUNC | MSG_DONTWAIT, reinterpret_cast<sockaddr*>(&from), &len);
  if (n < 0) {
    r.status = (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) ? ReceiveStatus::timeout
                                                                          : ReceiveStatus::error;
    return r;
  }
  r.from.address = ntohl(from.sin_addr.s_addr);
  r.from.port = ntohs(from.sin_port);
  if (static_cast<std::size_t>(n) > capacity) {
    r.status = ReceiveStatus::oversize;
    return r;
  }
  r.status = ReceiveStatus::datagram;
  r.size = static_cast<std::size_t>(n);
  return r;
}

bool UdpTransport::send(const std::uint8_t* data, std::size_t size, const Endpoint& to) {
  sockaddr_in addr;
  std::memset(&addr, 0, sizeof addr);
  addr.sin_family = AF_INET;
  addr.sin_port = htons(to.port);
  addr.sin_addr.s_addr = htonl(to.address);
  const ssize_t n = ::sendto(fd_, data, size, 0, reinterpret_cast<const sockaddr*>(&addr), sizeof addr);
  return n == static_cast<ssize_t>(size);
}

double monotonic_seconds() {
  timespec ts;
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

void sleep_until(double t) {
  timespec ts;
  ts.tv_sec = static_cast<time_t>(t);
  ts.tv_nsec = static_cast<long>((t - static_cast<double>(ts.tv_sec)) * 1e9);
  if (ts.tv_nsec >= 1000000000L) {
    ts.tv_sec += 1;
    ts.tv_nsec -= 1000000000L;
  }
  while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

bool request_realtime(int priority) {
  sched_param param{};
  param.sched_priority = priority;
  if (::sched_setscheduler(0, SCHED_FIFO, &param) != 0) return false;
  ::mlockall(MCL_CURRENT | MCL_FUTURE);  // no page faults in the loop; best effort
  return true;
}

}  // namespace incontact::port
