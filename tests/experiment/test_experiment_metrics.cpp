// The reproduction errors of docs/experiments.md and the scoring of a run, on constructed traces
// with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "incontact/experiment/campaign.hpp"
#include "incontact/experiment/fri_faults.hpp"
#include "incontact/experiment/metrics.hpp"
#include "incontact/experiment/paper_experiment.hpp"
#include "incontact/host/process.hpp"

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

// Scoring of one run (paper_experiment.hpp) on constructed traces.
TEST(ExperimentScore, ButtonSucceedsOnAClickAndMeasuresThePress) {
  std::vector<ex::TraceRow> rows(10);
  for (int k = 0; k < 10; ++k) {
    rows[k].measured_wrench[2] = k >= 4 && k < 7 ? -12.0 : -0.5;  // 3 periods on the cap
    rows[k].command.wrench[2] = -8.0 - k;
    rows[k].command.stiffness[2] = 1000.0 - 100.0 * k;
    rows[k].scene.button_travel = k == 5 ? 0.004 : 0.0;
  }
  ex::Result unclicked;
  ex::score_run(rows, true, 0.01, unclicked);
  EXPECT_FALSE(unclicked.success);
  EXPECT_DOUBLE_EQ(unclicked.peak_push, 12.0);
  EXPECT_DOUBLE_EQ(unclicked.extreme, 4.0);  // mm
  EXPECT_NEAR(unclicked.contact_time, 0.03, 1e-12);
  EXPECT_DOUBLE_EQ(unclicked.feedforward_push, 14.0);   // the largest downward f* while on the cap (k = 6)
  EXPECT_DOUBLE_EQ(unclicked.contact_stiffness, 400.0);  // the lowest k_z then
  rows[6].scene.click_count = 1;
  ex::Result clicked;
  ex::score_run(rows, true, 0.01, clicked);
  EXPECT_TRUE(clicked.success);
}

TEST(ExperimentScore, HandleSucceedsOnlyWhenTheLeverIsLetBack) {
  std::vector<ex::TraceRow> rows(5);
  for (int k = 0; k < 5; ++k) {
    rows[k].scene.lever_angle = k == 2 ? 40 * kPi / 180 : 0.0;
    rows[k].scene.reached_stop = k >= 2;
    rows[k].measured_wrench.head<3>() = Vec3(3, 4, 0) * (k == 2 ? 2.0 : 1.0);
  }
  ex::Result back;
  ex::score_run(rows, false, 0.01, back);
  EXPECT_TRUE(back.success);
  EXPECT_DOUBLE_EQ(back.peak_push, 10.0);
  EXPECT_NEAR(back.extreme, 40.0, 1e-12);  // deg
  rows.back().scene.lever_angle = 5 * kPi / 180;  // held down at the end
  ex::Result held;
  ex::score_run(rows, false, 0.01, held);
  EXPECT_FALSE(held.success);
}

// The fault campaign's verdicts: a peak above 1.5x the demonstrations' or a simulation error
// is unsafe whatever the task did; otherwise done or held.
TEST(FaultCampaign, VerdictsFromTheTaskTheSimulationAndThePeak) {
  EXPECT_EQ(ex::fault_verdict(true, false, 30.0, 20.0), ex::FaultVerdict::done);   // exactly 1.5x
  EXPECT_EQ(ex::fault_verdict(false, false, 10.0, 20.0), ex::FaultVerdict::held);
  EXPECT_EQ(ex::fault_verdict(true, false, 30.001, 20.0), ex::FaultVerdict::unsafe);
  EXPECT_EQ(ex::fault_verdict(false, true, 1.0, 20.0), ex::FaultVerdict::unsafe);
  EXPECT_EQ(ex::fault_verdict(true, false, std::nan(""), 20.0), ex::FaultVerdict::unsafe);
  std::vector<const ex::FaultProfile*> p;
  std::string error;
  ASSERT_TRUE(ex::select_fault_profiles("all", p, error));
  EXPECT_EQ(p.size(), ex::fault_profiles().size());
  EXPECT_STREQ(p.front()->name, "none");
  ASSERT_TRUE(ex::select_fault_profiles("stall-100,loss-1", p, error));
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0]->stall_ms, 100.0);
  EXPECT_FALSE(ex::select_fault_profiles("loss-2", p, error));
  EXPECT_NE(error.find("no profile 'loss-2'"), std::string::npos) << error;
}

// A campaign directory with one seed's lockstep table and its fault runs: collected, counted
// per profile in CAMPAIGN.md, and an unsafe run fails the target.
TEST(FaultCampaign, CollectsTheFaultRunsAndChecksEveryOne) {
  namespace fs = std::filesystem;
  const std::string dir = ::testing::TempDir() + "fault_campaign";
  fs::remove_all(dir);
  fs::create_directories(dir + "/s7/exp");
  fs::create_directories(dir + "/s7/demos");
  std::ofstream(dir + "/s7/demos/demo_01.csv") << "t,x,y,z,qw,qx,qy,qz,fx,fy,fz\n0,0,0,0,1,0,0,0,0,0,-20\n";
  std::ofstream(dir + "/s7/exp/table.csv")
      << "condition,variant,position_m,orientation_deg,force_n,success,completed,peak_push_n,extreme,lost_track_ticks,"
         "paper_position_m,paper_orientation_deg,paper_force_n\n3,default,0.01,1,5,1,1,20,15,0,0.015,0.5,5\n";
  std::vector<ex::Result> results(1);
  const ex::Conditions button = ex::experiment_conditions(true);
  std::vector<ex::Variant const*> variants;
  std::string variant_error;
  ASSERT_TRUE(ex::select_variants("default", variants, variant_error)) << variant_error;
  results[0].condition = &button.data[2];
  results[0].variant = variants[0];
  const double peaks[3] = {22, 10, 31};
  const bool clicked[3] = {true, false, true};
  for (int k = 0; k < 3; ++k) {
    ex::FaultRun run;
    run.profile = &ex::fault_profiles()[static_cast<std::size_t>(k)];
    run.success = clicked[k];
    run.outcome.peak_force = peaks[k];
    run.outcome.clicks = clicked[k] ? 1 : 0;
    run.verdict = ex::fault_verdict(run.success, false, peaks[k], 20.0);
    results[0].fault_runs.push_back(run);
  }
  ex::write_faults_csv(dir + "/s7/exp/faults.csv", results, 20.0);
  ex::CampaignData data;
  std::string error;
  ASSERT_TRUE(ex::collect_campaign(dir, data, error)) << error;
  ASSERT_EQ(data.faults.size(), 3u);
  EXPECT_EQ(data.faults[0].profile, "none");
  EXPECT_EQ(data.faults[1].verdict, "held");
  EXPECT_EQ(data.faults[2].verdict, "unsafe");
  EXPECT_DOUBLE_EQ(data.faults[2].peak_force, 31.0);
  const std::vector<ex::TargetCheck> targets = ex::campaign_targets("button", data);
  bool checked = false;
  for (const ex::TargetCheck& t : targets) {
    if (t.what != "every fault run does the task or holds safely") continue;
    checked = true;
    EXPECT_FALSE(t.met) << t.measured;
    EXPECT_EQ(t.measured, "3 runs: 1 done, 1 held, 1 unsafe");
  }
  EXPECT_TRUE(checked);
  ASSERT_TRUE(ex::write_campaign_report(dir + "/CAMPAIGN.md", "button", "test", data, error)) << error;
  const std::string text = incontact::host::read_all(dir + "/CAMPAIGN.md");
  EXPECT_NE(text.find("| loss-10 | from friStart on, 10 % of measurements and of answers lost | 1 | 0/1 [0.00, 0.79] | 0/1 [0.00, 0.79] | 1 | 1.55 |"),
            std::string::npos)
      << text;
}
