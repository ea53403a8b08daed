// The KRC side's interface statistics over the last 100 packets and its quality rule
// (docs/fri-port.md, "Quality rule"). KUKA's thresholds are not public: these are ours.
#pragma once

#include <array>
#include <cstdint>

#include "incontact/port/fri_types.hpp"

namespace incontact::krc {

inline constexpr int kStatisticsWindow = 100;

// Quality from the window (n packets, a = on-time answers / n, m = current run of misses):
//   PERFECT       a >= 0.98, m == 0 and n >= 10
//   OK            a >= 0.90, m <= 1 and n >= 10
//   BAD           a >= 0.70 and m < kPersistentMisses
//   UNACCEPTABLE  otherwise (also: no packet yet)
inline constexpr int kPersistentMisses = 5;

class LinkStatistics {
 public:
  void reset();
  // One packet's outcome: answered within its cycle (latency in s) or missed.
  void record(bool answered, double latency);
  port::fri::Statistics statistics() const;
  port::fri::Quality quality() const;
  int consecutive_misses() const { return consecutive_misses_; }
  int count() const { return count_; }
  std::uint32_t total_misses() const { return total_misses_; }

 private:
  std::array<float, kStatisticsWindow> latency_{};
  std::array<bool, kStatisticsWindow> answered_{};
  int next_ = 0;
  int count_ = 0;
  int consecutive_misses_ = 0;
  std::uint32_t total_misses_ = 0;
};

}  // namespace incontact::krc
