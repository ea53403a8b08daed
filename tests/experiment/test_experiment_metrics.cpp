// The reproduction errors of docs/experiments.md on constructed traces with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "incontact/experiment/metrics.hpp"

namespace ex = incontact::experiment;
using incontact::sim::Vec3;

namespace {
constexpr double kPi = 3.14159265358979323846;

Eigen::Vector4d about_x(double angle) { return Eigen::Vector4d(std::cos(angle / 2), std::sin(angle / 2), 0, 0); }

ex::TraceRow row(const Vec3& p, const Eigen::Vector4d& q, const Vec3& f) {
  ex::TraceRow r;
  r.measured.position = p;
  r.measured.orientation = q;
  r.measured_wrench.head<3>() = f;
  return r;
}
}  // namespace

TEST(ExperimentMetrics, ConstantOffsetsGiveTheirNorms) {
  ex::DemoTrace demo;
  std::vector<ex::TraceRow> run;
  for (int k = 0; k < 50; ++k) {
    const Vec3 p(0.5, 0.01 * k, 0.2);
    demo.push_back({p, about_x(0.0), Vec3(0, 0, -10)});
    run.push_back(row(p + Vec3(0.003, 0, 0.004), about_x(10.0 * kPi / 180), Vec3(3, 0, -14)));
  }
  const ex::Errors e = ex::reproduction_errors(run, {demo});
  EXPECT_NEAR(e.position, 0.005, 1e-15);
  EXPECT_NEAR(e.orientation, 10.0, 1e-9);
  EXPECT_NEAR(e.force, 5.0, 1e-13);
}

TEST(ExperimentMetrics, CommonLengthPerDemonstrationThenMean) {
  // Demo A (3 samples) sees errors 1, 1, 1 mm over its 3 common samples; demo B (6 samples)
  // sees 1 mm for the first 4 run samples and nothing past the run's end (the run has 4).
  ex::DemoTrace a, b;
  std::vector<ex::TraceRow> run;
  for (int k = 0; k < 4; ++k) run.push_back(row(Vec3(0.001, 0, 0), about_x(0), Vec3::Zero()));
  for (int k = 0; k < 3; ++k) a.push_back({Vec3::Zero(), about_x(0), Vec3::Zero()});
  for (int k = 0; k < 6; ++k) b.push_back({Vec3(k < 2 ? 0.0 : 0.001, 0, 0), about_x(0), Vec3(k < 4 ? 0 : 100, 0, 0)});
  // A: 1 mm; B over 4 samples: sqrt((2 * 1e-6 + 0) / 4); force past the run's end is ignored.
  const ex::Errors e = ex::reproduction_errors(run, {a, b});
  EXPECT_NEAR(e.position, (0.001 + std::sqrt(2e-6 / 4)) / 2, 1e-15);
  EXPECT_EQ(e.force, 0.0);
}

TEST(ExperimentMetrics, QuaternionAngleIgnoresSign) {
  const Eigen::Vector4d q = about_x(0.3);
  EXPECT_NEAR(ex::quaternion_angle(q, -about_x(0.1)), 0.2, 1e-12);
  EXPECT_NEAR(ex::quaternion_angle(q, q), 0.0, 1e-7);
}

TEST(ExperimentMetrics, ReadsDemonstrationFiles) {
  ex::DemoTrace demo;
  std::string error;
  ASSERT_TRUE(ex::read_demo(std::string(SOURCE_DIR_FOR_DEMOS) + "/fixtures/demos/button/demo_01.csv", demo, error))
      << error;
  EXPECT_EQ(demo.size(), 960u);  // 961 lines with the header
  EXPECT_FALSE(ex::read_demo("/nonexistent.csv", demo, error));
}
