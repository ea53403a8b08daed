#include "incontact/krc/fault_injector.hpp"

#include <algorithm>

namespace incontact::krc {

void FaultInjector::send(const std::uint8_t* data, std::size_t size, double t) {
  // One draw per fault kind per datagram, always in this order: the sequence is reproducible.
  const double u_drop = random_.uniform(), u_delay = random_.uniform();
  const double u_dup = random_.uniform(), u_reorder = random_.uniform();
  if (t < origin_) {  // no fault before the origin
    queue_.push_back({t, std::vector<std::uint8_t>(data, data + size)});
    return;
  }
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
  const double u = random_.uniform();
  if (t < origin_) return true;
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
