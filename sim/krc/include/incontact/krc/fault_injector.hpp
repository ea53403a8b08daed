// Seeded fault injection on the simulated link: drop, delay, duplicate or reorder datagrams,
// and a total outage window, to test the remote side's behaviour (docs/fri-port.md).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "incontact/random.hpp"

namespace incontact::krc {

struct FaultConfig {
  double drop = 0;       // probability per outgoing measurement
  double delay = 0;      // probability; a delayed one leaves delay_s later
  double duplicate = 0;  // probability; sent twice
  double reorder = 0;    // probability; held back and sent after the next one
  double delay_s = 0.005;
  double drop_answers = 0;  // probability per incoming command
  double outage_start = -1;     // s since the origin (friOpen by default; negative: none): nothing passes either way
  double outage_duration = 0;   // s
  std::uint64_t seed = 1;
};

struct FaultCounters {
  std::uint32_t dropped = 0, delayed = 0, duplicated = 0, reordered = 0, answers_dropped = 0, outage = 0;
};

class FaultInjector {
 public:
  struct Datagram {
    double release = 0;
    std::vector<std::uint8_t> bytes;
  };

  explicit FaultInjector(const FaultConfig& config) : config_(config), random_(config.seed) {}

  // An outgoing datagram at time t (since friOpen): queued for release now or later.
  void send(const std::uint8_t* data, std::size_t size, double t);
  // Datagrams due at time t, in order (removed from the queue).
  std::vector<std::vector<std::uint8_t>> due(double t);
  // Earliest pending release time, or a negative number when none is pending.
  double next_release() const;
  // Whether an incoming answer at time t passes.
  bool pass_answer(double t);
  bool in_outage(double t) const {
    const double start = origin_ + config_.outage_start;
    return config_.outage_start >= 0 && t >= start && t < start + config_.outage_duration;
  }
  // Every fault acts from `origin` s since friOpen on (default 0; infinity: not yet), and
  // outage_start counts from it.
  void set_origin(double origin) { origin_ = origin; }
  const FaultCounters& counters() const { return counters_; }

 private:
  FaultConfig config_;
  double origin_ = 0;
  Random random_;
  std::vector<Datagram> queue_;
  std::vector<std::uint8_t> held_;  // reordered: waits for the next send
  bool holding_ = false;
  FaultCounters counters_{};
};

}  // namespace incontact::krc
