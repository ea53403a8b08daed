// Whether the platform held a real-time run's period, for the tests that run the FRI path in
// real time (tests/port end to end, tests/experiment FRI): SCHED_FIFO granted, no CPU time
// stolen by the hypervisor, and a top-priority watcher never woken 2 periods late. A run whose
// platform did not hold is skipped with what the platform did, after its exit codes are checked.
#pragma once

#include <pthread.h>
#include <sched.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace incontact::test {

// CPU time the hypervisor reports it took from this VM (/proc/stat "steal", all CPUs), ms.
// Many hypervisors report none (this VM: 0 since boot under any load), so this alone proves
// nothing; StallMonitor measures the platform's latency itself.
inline double stolen_ms() {
  std::ifstream in("/proc/stat");
  std::string cpu;
  double v[8] = {};
  in >> cpu;
  for (double& x : v) in >> x;
  return cpu == "cpu" ? v[7] * 1000.0 / static_cast<double>(sysconf(_SC_CLK_TCK)) : 0.0;
}

// The yardstick of whether a run could hold its period: one thread per CPU, pinned, at
// SCHED_FIFO 90 (above the processes under test), waking on absolute deadlines every 500 us.
// Nothing in the guest outranks them, so how late they wake is the platform's own latency: a
// hypervisor descheduling the VM, or a kernel section that cannot be preempted (PREEMPT_NONE).
// On the shared 2-core VM under the other builds they wake 1-19 ms late hundreds of times a minute.
class StallMonitor {
 public:
  StallMonitor() {
    const long cpus = sysconf(_SC_NPROCESSORS_ONLN);
    for (long cpu = 0; cpu < cpus && cpu < 8; ++cpu) threads_.emplace_back([this, cpu] { watch(static_cast<int>(cpu)); });
  }
  ~StallMonitor() { stop(); }
  StallMonitor(const StallMonitor&) = delete;
  StallMonitor& operator=(const StallMonitor&) = delete;
  void stop() {
    running_ = false;
    for (std::thread& t : threads_)
      if (t.joinable()) t.join();
  }
  bool realtime() const { return realtime_; }
  double max_lateness_ms() const { return static_cast<double>(max_late_us_.load()) / 1000.0; }

 private:
  void watch(int cpu) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    sched_param param{};
    param.sched_priority = 90;
    if (pthread_setaffinity_np(pthread_self(), sizeof set, &set) != 0 ||
        pthread_setschedparam(pthread_self(), SCHED_FIFO, &param) != 0) {
      realtime_ = false;
    }
    timespec next{};
    clock_gettime(CLOCK_MONOTONIC, &next);
    while (running_) {
      next.tv_nsec += 500000;
      if (next.tv_nsec >= 1000000000) {
        next.tv_nsec -= 1000000000;
        ++next.tv_sec;
      }
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
      timespec now{};
      clock_gettime(CLOCK_MONOTONIC, &now);
      const long late_us = (now.tv_sec - next.tv_sec) * 1000000 + (now.tv_nsec - next.tv_nsec) / 1000;
      for (long seen = max_late_us_; late_us > seen && !max_late_us_.compare_exchange_weak(seen, late_us);) {
      }
    }
  }
  std::vector<std::thread> threads_;
  std::atomic<bool> running_{true};
  std::atomic<bool> realtime_{true};
  std::atomic<long> max_late_us_{0};
};

// What the platform did during one run: measure from construction to finish().
class PlatformRecord {
 public:
  PlatformRecord() : stolen_before_(stolen_ms()) {}
  void finish() {
    monitor_.stop();
    stolen_ms_ = stolen_ms() - stolen_before_;
    max_stall_ms_ = monitor_.max_lateness_ms();
  }
  // processes_realtime: every process of the run reported SCHED_FIFO granted.
  bool held(bool processes_realtime, double period_ms) const {
    return processes_realtime && monitor_.realtime() && stolen_ms_ == 0 && max_stall_ms_ < 2 * period_ms;
  }
  bool monitor_realtime() const { return monitor_.realtime(); }
  double stolen() const { return stolen_ms_; }
  double max_stall() const { return max_stall_ms_; }
  std::string describe(bool processes_realtime, double period_ms) const {
    std::ostringstream s;
    s << "the platform did not hold " << period_ms << " ms: SCHED_FIFO "
      << (processes_realtime && monitor_.realtime() ? "granted" : "refused") << ", " << stolen_ms_
      << " ms stolen, a top-priority thread woke up to " << max_stall_ms_ << " ms late (limit " << 2 * period_ms
      << " ms)";
    return s.str();
  }

 private:
  StallMonitor monitor_;
  double stolen_before_;
  double stolen_ms_ = 0;
  double max_stall_ms_ = 0;
};

}  // namespace incontact::test
