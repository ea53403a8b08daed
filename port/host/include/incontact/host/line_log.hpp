// Status lines out of a real-time loop (`incontact controller` and `robot`; threads and heap,
// so it lives in the host runtime, not in port/'s pure parts).
// The loop only queues a line; a writer thread under the normal scheduler does the write,
// which can block for milliseconds on a loaded machine (a file's writeback): at 1 kHz that
// would be several periods, enough to trip the remote's watchdog.
#pragma once

#include <pthread.h>
#include <sched.h>

#include <condition_variable>
#include <cstdio>
#include <deque>
#include <mutex>
#include <string>
#include <thread>

namespace incontact::host {

class LineLog {
 public:
  explicit LineLog(std::FILE* out) : out_(out), writer_([this] { run(); }) {}
  ~LineLog() { stop(); }
  LineLog(const LineLog&) = delete;
  LineLog& operator=(const LineLog&) = delete;

  // Queues one line (a newline is added).
  void write(std::string line) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      queue_.push_back(std::move(line));
    }
    wake_.notify_one();
  }

  // Writes everything queued and ends the writer; later lines are written at once.
  void stop() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (stopping_) return;
      stopping_ = true;
    }
    wake_.notify_one();
    writer_.join();
  }

 private:
  void run() {
    sched_param normal{};  // never inherit the loop's SCHED_FIFO
    pthread_setschedparam(pthread_self(), SCHED_OTHER, &normal);
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      std::deque<std::string> lines;
      lines.swap(queue_);
      const bool last = stopping_;
      lock.unlock();
      for (const std::string& l : lines) {
        std::fputs(l.c_str(), out_);
        std::fputc('\n', out_);
      }
      std::fflush(out_);
      lock.lock();
      if (last && queue_.empty()) return;
    }
  }

  std::FILE* out_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::string> queue_;
  bool stopping_ = false;
  std::thread writer_;  // last: starts once the members above exist
};

}  // namespace incontact::host
