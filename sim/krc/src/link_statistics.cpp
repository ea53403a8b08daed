#include "incontact/krc/link_statistics.hpp"

#include <cmath>

namespace incontact::krc {

using port::fri::Quality;

void LinkStatistics::reset() { *this = LinkStatistics{}; }

void LinkStatistics::record(bool answered, double latency) {
  answered_[static_cast<std::size_t>(next_)] = answered;
  latency_[static_cast<std::size_t>(next_)] = answered ? static_cast<float>(latency) : 0.0f;
  next_ = (next_ + 1) % kStatisticsWindow;
  if (count_ < kStatisticsWindow) ++count_;
  if (answered) {
    consecutive_misses_ = 0;
  } else {
    ++consecutive_misses_;
    ++total_misses_;
  }
}

port::fri::Statistics LinkStatistics::statistics() const {
  port::fri::Statistics s;
  s.miss_counter = total_misses_;
  if (count_ == 0) return s;
  int answered = 0;
  double sum = 0, sum_sq = 0;
  for (int i = 0; i < count_; ++i) {
    if (!answered_[static_cast<std::size_t>(i)]) continue;
    ++answered;
    const double l = static_cast<double>(latency_[static_cast<std::size_t>(i)]);
    sum += l;
    sum_sq += l * l;
  }
  s.answer_rate = static_cast<float>(answered) / static_cast<float>(count_);
  s.miss_rate = 1.0f - s.answer_rate;
  if (answered > 0) {
    const double mean = sum / answered;
    s.latency = static_cast<float>(mean);
    const double var = sum_sq / answered - mean * mean;
    s.jitter = static_cast<float>(std::sqrt(var > 0 ? var : 0));  // standard deviation
  }
  return s;
}

Quality LinkStatistics::quality() const {
  if (count_ == 0) return Quality::unacceptable;
  const float a = statistics().answer_rate;
  const int m = consecutive_misses_;
  const bool judged = count_ >= 10;  // fewer packets: at most BAD
  if (judged && a >= 0.98f && m == 0) return Quality::perfect;
  if (judged && a >= 0.90f && m <= 1) return Quality::ok;
  if (a >= 0.70f && m < kPersistentMisses) return Quality::bad;
  return Quality::unacceptable;
}

}  // namespace incontact::krc
