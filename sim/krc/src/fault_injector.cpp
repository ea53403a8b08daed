#include "incontact/krc/fault_injector.hpp"

#include <algorithm>

namespace incontact::krc {

double FaultInjector::uniform() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

void FaultInjector::send(const std::uint8_t* data, std::size_t size, double t) {
  // One draw per fault kind per datagram, always in this order: the sequence is reproducible.
  const double u_drop = uniform(), u_delay = uniform(), u_dup = uniform(), u_reorder = uniform();
  if (in_outage(t)) {
    ++counters_.outage;
    return;
  }
  if (u_drop < config_.drop) {
    ++counters_.dropped;
    return;
  }
  std::vector<std::uint8_t> bytes(data, data + size);
  if (!holding_ && u_reorder < config_.reorder) {
    ++counters_.reordered;
    held_ = std::move(bytes);
    holding_ = true;
    return;
  }
  const double release = u_delay < config_.delay ? t + config_.delay_s : t;
  if (release > t) ++counters_.delayed;
  queue_.push_back({release, bytes});
  if (u_dup < config_.duplicate) {
    ++counters_.duplicated;
    queue_.push_back({release, bytes});
  }
  if (holding_) {  // the held one goes after this one
    queue_.push_back({release, std::move(held_)});
    held_.clear();
    holding_ = false;
  }
}

std::vector<std::vector<std::uint8_t>> FaultInjector::due(double t) {
  std::vector<std::vector<std::uint8_t>> out;
  for (std::size_t i = 0; i < queue_.size();) {
    if (queue_[i].release <= t) {
      out.push_back(std::move(queue_[i].bytes));
      queue_.erase(queue_.begin() + static_cast<std::ptrdiff_t>(i));
    } else {
      ++i;
    }
  }
  return out;
}

double FaultInjector::next_release() const {
  double next = -1;
  for (const Datagram& d : queue_)
    if (next < 0 || d.release < next) next = d.release;
  return next;
}

bool FaultInjector::pass_answer(double t) {
  const double u = uniform();
  if (in_outage(t)) {
    ++counters_.outage;
    return false;
  }
  if (u < config_.drop_answers) {
    ++counters_.answers_dropped;
    return false;
  }
  return true;
}

}  // namespace incontact::krc
