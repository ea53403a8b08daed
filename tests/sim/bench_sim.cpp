// Real-time factor of the button scene: 1 kHz physics, the arm under the emulated impedance
// controller, commands at 100 Hz (a press-and-retreat cycle). Prints figures, asserts nothing.
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <memory>

#include "incontact/sim/simulation.hpp"

namespace {

using namespace incontact::sim;

// One 6 s cycle: descend onto the cap, press with feed-forward force, retreat.
Command cycle_command(const SceneConfig& scene, double t) {
  Command c;
  const double top = scene.button.top().z() + scene.pen.tip_radius;
  const double start = scene.start_tcp().z();
  double z = start;
  double fz = 0;
  if (t < 2.0) {
    z = start + (top - 0.002 - start) * t / 2.0;
  } else if (t < 4.0) {
    z = top - 0.002;
    fz = -20.0 * std::min(1.0, t - 2.0);
  } else {
    z = top - 0.002 + (start - top + 0.002) * std::min(1.0, (t - 4.0) / 1.5);
  }
  c.pose.position = scene.start_tcp();
  c.pose.position.z() = z;
  c.wrench[2] = fz;
  c.stiffness << 2000, 2000, t < 2.0 || t > 4.0 ? 2000 : 300, 200, 200, 200;
  c.damping = Vec6::Constant(0.7);
  return c;
}

void BM_ButtonSceneImpedance(benchmark::State& state) {
  SimulationConfig cfg;
  auto sim = std::make_unique<Simulation>(cfg);
  double simulated = 0, wall = 0, cpu = 0;
  for (auto _ : state) {
    if (sim->time() >= 6.0) {
      state.PauseTiming();
      sim = std::make_unique<Simulation>(cfg);
      state.ResumeTiming();
    }
    // 100 ms of simulated time per iteration: 10 commands, 100 physics steps.
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    for (int c = 0; c < 10; ++c) {
      sim->set_command(cycle_command(cfg.scene, sim->time()));
      for (int i = 0; i < 10; ++i) sim->step();
    }
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    simulated += 0.1;
    if (!sim->ok()) state.SkipWithError(sim->error().c_str());
  }
  // Simulated seconds per second of stepping: the real-time factor, by wall clock and by the
  // process's CPU time (what one core delivers when the machine is shared).
  state.counters["real_time_factor"] = simulated / wall;
  state.counters["cpu_real_time_factor"] = simulated / cpu;
  state.counters["cpu_us_per_physics_step"] = 1e6 * cpu / (simulated * 1000.0);
}
BENCHMARK(BM_ButtonSceneImpedance)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
