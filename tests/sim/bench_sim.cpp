// Real-time factor of the button scene: 1 kHz physics, the arm under the emulated impedance
// controller, commands at 100 Hz (a press-and-retreat cycle). Prints figures, asserts nothing.
#include <benchmark/benchmark.h>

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
  double simulated = 0;
  for (auto _ : state) {
    if (sim->time() >= 6.0) {
      state.PauseTiming();
      sim = std::make_unique<Simulation>(cfg);
      state.ResumeTiming();
    }
    // 100 ms of simulated time per iteration: 10 commands, 100 physics steps.
    for (int c = 0; c < 10; ++c) {
      sim->set_command(cycle_command(cfg.scene, sim->time()));
      for (int i = 0; i < 10; ++i) sim->step();
    }
    simulated += 0.1;
    if (!sim->ok()) state.SkipWithError(sim->error().c_str());
  }
  // Simulated seconds per second of (CPU) time: the real-time factor.
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["us_per_physics_step"] =
      benchmark::Counter(simulated * 1000.0, benchmark::Counter::kIsRate | benchmark::Counter::kInvert,
                         benchmark::Counter::OneK::kIs1000);
}
BENCHMARK(BM_ButtonSceneImpedance)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
