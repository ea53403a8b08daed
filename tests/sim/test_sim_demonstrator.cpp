// The demonstrator's variability model (docs/simulator.md, "The demonstrator's variability"):
// every button demonstration succeeds, its held press lies within push_force +-20 %, its length
// within the tempo and phase bounds; variability 0 gives the same demonstration every time.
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

}  // namespace
}  // namespace incontact::sim
