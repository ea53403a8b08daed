// The demonstrator's variability model (docs/simulator.md, "The demonstrator's variability"):
// every button demonstration succeeds, its held press lies within push_force +-20 %, its length
// within the tempo and phase bounds; variability 0 gives the same demonstration every time; the
// options for a real set's properties (duration spread, F/T offset and drift, force spread) each
// change what they name by the amount set.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "incontact/sim/demonstrator.hpp"

namespace incontact::sim {
namespace {

// The median of |f| over the samples pushing harder than half the nominal press: the held press.
double held_press(const Demonstration& d, double push) {
  std::vector<double> f;
  for (const DemoSample& s : d.samples) {
    const double n = s.wrench.head<3>().norm();
    if (n > 0.5 * push) f.push_back(n);
  }
  if (f.empty()) return 0;
  std::sort(f.begin(), f.end());
  return f[f.size() / 2];
}

double seconds(const Demonstration& d, const TeachOptions& o) { return static_cast<double>(d.samples.size()) * o.sample_period; }

TEST(Demonstrator, ButtonVariationsStayWithinTheirBounds) {
  const SceneConfig scene = SceneConfig::button_scene();
  const TeachOptions o;
  double shortest = 1e9, longest = 0, weakest = 1e9, strongest = 0;
  for (std::uint64_t seed : {3u, 17u}) {
    for (int i = 0; i < 4; ++i) {
      const Demonstration d = demonstrate(scene, seed, i, o);
      ASSERT_TRUE(d.error.empty()) << d.error;
      EXPECT_TRUE(d.success) << d.summary;
      const double press = held_press(d, o.push_force);
      EXPECT_GE(press, 0.8 * o.push_force - 1.0) << d.summary;  // +-20 %, plus the sensor's noise and drift
      EXPECT_LE(press, 1.2 * o.push_force + 1.0) << d.summary;
      shortest = std::min(shortest, seconds(d, o));
      longest = std::max(longest, seconds(d, o));
      weakest = std::min(weakest, press);
      strongest = std::max(strongest, press);
    }
  }
  // Phases sum to 8.2 s plus the descent; tempo and phase factors within 0.85..1.15 each.
  EXPECT_GE(shortest, 8.2 * 0.85 * 0.85);
  EXPECT_LE(longest, 8.2 * 1.15 * 1.15 + 2.0);
  EXPECT_GT(longest - shortest, 0.5);    // they do vary, as a person's do
  EXPECT_GT(strongest - weakest, 1.0);
}

TEST(Demonstrator, VariabilityZeroRepeatsTheSameDemonstration) {
  const SceneConfig scene = SceneConfig::button_scene();
  TeachOptions o;
  o.variability = 0;
  o.sensor = SensorSettings{};  // no noise: the paths alone
  const Demonstration a = demonstrate(scene, 5, 0, o), b = demonstrate(scene, 5, 3, o);
  ASSERT_TRUE(a.success && b.success);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  double largest = 0;
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    largest = std::max(largest, (a.samples[k].pose.position - b.samples[k].pose.position).norm());
  }
  EXPECT_EQ(largest, 0.0);
}

// The options that give the demonstrations a real set's properties (docs/simulator.md): each
// changes only what it names; the same seed and index otherwise give the same demonstration.

TEST(Demonstrator, TempoSpreadStretchesTheWholeDemonstration) {
  const SceneConfig scene = SceneConfig::button_scene();
  TeachOptions plain, stretched;
  stretched.tempo_spread = 0.3;
  double least = 1e9, most = 0;
  for (int i = 0; i < 5; ++i) {
    const Demonstration a = demonstrate(scene, 3, i, plain), b = demonstrate(scene, 3, i, stretched);
    ASSERT_TRUE(a.success && b.success) << a.summary << " / " << b.summary;
    const double ratio = seconds(b, stretched) / seconds(a, plain);
    EXPECT_GE(ratio, 0.7 - 0.02) << b.summary;  // the stretch, within a descent step or two
    EXPECT_LE(ratio, 1.3 + 0.02) << b.summary;
    least = std::min(least, ratio);
    most = std::max(most, ratio);
  }
  EXPECT_GT(most - least, 0.3);  // drawn per demonstration: 0.80 to 1.15 with this seed
}

TEST(Demonstrator, FtOffsetShiftsTheForceByOneConstantPerDemonstration) {
  const SceneConfig scene = SceneConfig::button_scene();
  TeachOptions plain, offset;
  offset.ft_offset = 5.0;
  double previous = -1;
  for (int i = 0; i < 2; ++i) {
    const Demonstration a = demonstrate(scene, 3, i, plain), b = demonstrate(scene, 3, i, offset);
    ASSERT_EQ(a.samples.size(), b.samples.size());
    double lo = 1e9, hi = 0, moved = 0;
    for (std::size_t k = 0; k < a.samples.size(); ++k) {
      moved = std::max(moved, (a.samples[k].pose.position - b.samples[k].pose.position).norm());
      // The offset is in the sensor frame: the tool's rotation turns it, keeping its length.
      const double n = (b.samples[k].wrench.head<3>() - a.samples[k].wrench.head<3>()).norm();
      lo = std::min(lo, n);
      hi = std::max(hi, n);
    }
    EXPECT_EQ(moved, 0.0);  // the sensor does not move the hand
    EXPECT_LT(hi - lo, 1e-9);
    EXPECT_GT(lo, 1.0);
    EXPECT_LE(hi, 5.0 * std::sqrt(3.0));
    EXPECT_NE(lo, previous);  // drawn per demonstration
    previous = lo;
  }
}

TEST(Demonstrator, FtDriftWandersSlowlyByItsSetting) {
  const SceneConfig scene = SceneConfig::button_scene();
  TeachOptions plain, drifting;
  drifting.sensor.force_drift = 3.0;
  const Demonstration a = demonstrate(scene, 3, 0, plain), b = demonstrate(scene, 3, 0, drifting);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  double largest = 0, step_squares = 0;
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    const Vec3 d = b.samples[k].wrench.head<3>() - a.samples[k].wrench.head<3>();
    largest = std::max(largest, d.norm());
    if (k > 0) {
      const Vec3 before = b.samples[k - 1].wrench.head<3>() - a.samples[k - 1].wrench.head<3>();
      step_squares += (d - before).squaredNorm();
    }
  }
  const double step_rms = std::sqrt(step_squares / static_cast<double>(a.samples.size() - 1));
  const Vec3 first = b.samples[0].wrench.head<3>() - a.samples[0].wrench.head<3>();
  EXPECT_LT(first.norm(), 0.5);  // a tared sensor at the start
  EXPECT_GT(largest, 1.0);       // a few N over the demonstration
  EXPECT_LT(largest, 15.0);
  EXPECT_LT(step_rms, 0.15 * largest);  // from one 10 ms sample to the next: a drift, not noise
}

TEST(Demonstrator, ForceSpreadReachesTwentyToFortyNewtons) {
  const SceneConfig scene = SceneConfig::button_scene();
  TeachOptions o;
  o.push_force = 30;
  o.force_spread = 1.0 / 3.0;
  double weakest = 1e9, strongest = 0;
  for (int i = 0; i < 4; ++i) {
    const Demonstration d = demonstrate(scene, 17, i, o);
    ASSERT_TRUE(d.error.empty()) << d.error;
    EXPECT_TRUE(d.success) << d.summary;
    const double press = held_press(d, o.push_force);
    EXPECT_GE(press, 20.0 - 1.0) << d.summary;  // plus the sensor's noise and drift
    EXPECT_LE(press, 40.0 + 1.0) << d.summary;
    weakest = std::min(weakest, press);
    strongest = std::max(strongest, press);
  }
  EXPECT_GT(strongest - weakest, 5.0);
}

}  // namespace
}  // namespace incontact::sim
