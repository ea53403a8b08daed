/* The platform's own stalls at 1 kHz, without the FRI programs (docs/fri-port.md, "1 kHz
 * benchmark"): one SCHED_FIFO thread per CPU, pinned, that either sleeps to absolute 1 ms
 * deadlines (`sleep`) or spins on the clock between them (`spin`: the thread never leaves the
 * CPU, so a late wake-up can only be the CPU itself taken away, by the kernel or the
 * hypervisor). Prints, per CPU, how late each deadline was seen, as a histogram.
 *
 *   cc -O2 -pthread -o build/stall-probe toolchain/stall-probe.c
 *   build/stall-probe sleep|spin SECONDS      (as root; spin wants RT throttling off:
 *                                              echo -1 > /proc/sys/kernel/sched_rt_runtime_us)
 */
#define _GNU_SOURCE
#include <pthread.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

enum { kBins = 6, kMaxCpus = 64 };
static const long kBinEdgeUs[kBins - 1] = {50, 200, 1000, 2000, 5000};
static int spin_mode;
static double run_seconds;

struct Probe {
  int cpu;
  int fifo_granted;
  long deadlines;
  long late_max_ns;
  long bins[kBins];
};

static long now_ns(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec * 1000000000L + t.tv_nsec;
}

static void* probe(void* arg) {
  struct Probe* p = arg;
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(p->cpu, &set);
  pthread_setaffinity_np(pthread_self(), sizeof set, &set);
  struct sched_param param = {.sched_priority = 80};
  p->fifo_granted = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param) == 0;
  const long period = 1000000L, start = now_ns(), end = start + (long)(run_seconds * 1e9);
  for (long next = start + period; next < end; next += period) {
    if (spin_mode) {
      while (now_ns() < next) {
      }
    } else {
      struct timespec t = {next / 1000000000L, next % 1000000000L};
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &t, NULL);
    }
    const long late = now_ns() - next;
    if (late > p->late_max_ns) p->late_max_ns = late;
    int b = 0;
    while (b < kBins - 1 && late >= kBinEdgeUs[b] * 1000L) ++b;
    ++p->bins[b];
    ++p->deadlines;
    while (next + period < now_ns()) next += period; /* a missed deadline is counted once */
  }
  return NULL;
}

int main(int argc, char** argv) {
  if (argc != 3 || (strcmp(argv[1], "sleep") != 0 && strcmp(argv[1], "spin") != 0) || atof(argv[2]) <= 0) {
    fprintf(stderr, "usage: stall-probe sleep|spin SECONDS\n");
    return 2;
  }
  spin_mode = strcmp(argv[1], "spin") == 0;
  run_seconds = atof(argv[2]);
  long cpus = sysconf(_SC_NPROCESSORS_ONLN);
  if (cpus > kMaxCpus) cpus = kMaxCpus;
  struct Probe probes[kMaxCpus];
  pthread_t threads[kMaxCpus];
  memset(probes, 0, sizeof probes);
  for (int i = 0; i < cpus; ++i) {
    probes[i].cpu = i;
    pthread_create(&threads[i], NULL, probe, &probes[i]);
  }
  for (int i = 0; i < cpus; ++i) pthread_join(threads[i], NULL);
  printf("stall-probe %s, %.0f s, 1 ms deadlines; lateness per CPU: <50us <200us <1ms <2ms <5ms >=5ms, max\n",
         argv[1], run_seconds);
  for (int i = 0; i < cpus; ++i) {
    const struct Probe* p = &probes[i];
    printf("  cpu %d (%s): %ld deadlines:", p->cpu, p->fifo_granted ? "SCHED_FIFO" : "FIFO refused", p->deadlines);
    for (int b = 0; b < kBins; ++b) printf(" %ld", p->bins[b]);
    printf(", max %.1f ms\n", p->late_max_ns * 1e-6);
  }
  return 0;
}
