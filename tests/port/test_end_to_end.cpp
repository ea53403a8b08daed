// End to end over loopback UDP, two real processes: `incontact robot` (the simulated KRC and
// arm, button scene) and `incontact controller` (the remote side with a fixture skill).
// Asserts the FRI story read from both processes' summary lines: handshake, commanding,
// bridging of losses, fallback + re-seed + restart after an outage (re-entering CMD with the
// FRI offset the first run left), drives switched off in CMD, no setpoint step beyond the
// remote's step limit, the frames of every wrench and gain with the TCP turned about the
// tool's axis, and, with eq. 12 integrated from the commanded x*, that the skill presses the
// button at 10 ms and at 1 ms. Both processes ask for SCHED_FIFO (--rt-priority);
// docs/fri-port.md.
#include <gtest/gtest.h>

#include <unistd.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "end_to_end_run.hpp"
#include "incontact/host/csv.hpp"
#include "incontact/model_file.hpp"
#include "incontact/port/limits.hpp"

namespace {

using incontact::test::RunOptions;
using incontact::test::RunResult;
using incontact::test::run;
using incontact::test::value;

RunOptions pressing(std::vector<std::string> robot = {}) {
  RunOptions o;
  o.robot = std::move(robot);
  o.integrate = "commanded";
  o.model = INCONTACT_BROAD_MODEL;
  return o;
}

// The applied setpoint moves from one command to the next by at most the remote's step limit
// per cycle between them (the controller's LimitsConfig::linear_speed_max x T, 0.25 mm at
// 1 ms; the robot reports the largest such step, KrcEvents::max_command_step), plus the
// float32 rounding of the wire (1e-3 mm covers it many times). A hold by the KRC itself
// (fallback, drives off) is not a command.
void expect_no_jump(const RunResult& r, int period_ms) {
  const double step_limit_mm = incontact::port::LimitsConfig<double>{}.linear_speed_max * period_ms;  // m/s x ms
  ASSERT_TRUE(r.robot.count("max_setpoint_step_mm")) << r.robot_log;
  EXPECT_LE(r.robot.at("max_setpoint_step_mm"), step_limit_mm + 1e-3) << r.robot_log;
  EXPECT_GT(r.robot.at("max_setpoint_step_mm"), 0.0) << r.robot_log;
  EXPECT_LT(r.robot.at("max_tcp_speed"), 0.5) << r.robot_log;
}

void expect_commanded_to_the_end(const RunResult& r) {
  ASSERT_EQ(r.robot_exit, 0) << r.robot_log;
  ASSERT_EQ(r.controller_exit, 0) << r.controller_log;
  ASSERT_TRUE(r.robot.count("completed")) << r.robot_log;
  ASSERT_TRUE(r.controller.count("commanded")) << r.controller_log;
  EXPECT_EQ(r.robot.at("completed"), 1) << r.robot_log;
  EXPECT_GT(r.robot.at("cmd_time"), 5.0) << r.robot_log;
  EXPECT_GT(r.controller.at("commanded"), 0) << r.controller_log;
  EXPECT_EQ(r.controller.at("rejected_size") + r.controller.at("rejected_id"), 0) << r.controller_log;
}

// No fault injected: one friStart, no fallback, the controller's watchdog trips once, after
// the robot's friClose (the remote then hears nothing), and the skill is seeded once.
void expect_link_held(const RunResult& r) {
  EXPECT_EQ(r.robot.at("fri_starts"), 1) << r.robot_log;
  EXPECT_EQ(r.robot.at("fallbacks"), 0) << r.robot_log;
  EXPECT_EQ(r.robot.at("refused"), 0) << r.robot_log;
  EXPECT_EQ(r.controller.at("link_losses"), 1) << r.controller_log << r.robot_log;
  EXPECT_EQ(r.controller.at("seeds"), 1) << r.controller_log;
}

// The button is pressed, with eq. 12 from the commanded x* (SkillOptions::position_integration)
// and the skill with broader states (fixtures/models/button_broad.model): the stiffness falls to
// its minimum on the cap, the belief moves through the press states by their durations, and
// their feed-forward force clicks the button, as in the paper (docs/fri-port.md, "Status").
// With button.model's narrow states that press is marginal: at 1 ms it stops at 2.46 mm.
TEST(EndToEnd, HandshakeThenCommandModeAt10msPressesTheButton) {
  const RunResult r = run("e2e_10ms", 10, pressing());
  SKIP_UNLESS_THE_PLATFORM_HELD(r);
  expect_commanded_to_the_end(r);
  expect_link_held(r);
  EXPECT_EQ(r.robot.at("clicks"), 1) << r.robot_log;
  EXPECT_GT(r.robot.at("max_travel_mm"), 3.0) << r.robot_log;
  expect_no_jump(r, 10);
}

// 1 kHz: the robot's loop holds its absolute deadlines and the link holds, the 10 ms model
// stepping on every 10th measurement (port/skill_rate.hpp).
TEST(EndToEnd, HandshakeThenCommandModeAt1msPressesTheButton) {
  const RunResult r = run("e2e_1ms", 1, pressing());
  SKIP_UNLESS_THE_PLATFORM_HELD(r);
  expect_commanded_to_the_end(r);
  expect_link_held(r);
  ASSERT_TRUE(r.timing.count("skipped")) << r.robot_log;
  EXPECT_EQ(r.robot.at("clicks"), 1) << r.robot_log;
  EXPECT_GT(r.robot.at("max_travel_mm"), 3.0) << r.robot_log;
  // one skill step per 10 commanded cycles (the first of each ten steps the skill)
  const double commanded = r.controller.at("commanded");
  EXPECT_GE(r.controller.at("skill_steps") * 10, commanded) << r.controller_log;
  EXPECT_LE(r.controller.at("skill_steps"), commanded / 10 + r.controller.at("seeds") + 1) << r.controller_log;
  expect_no_jump(r, 1);
}

// The press of HandshakeThenCommandModeAt10msPressesTheButton with 5 % of the measurements lost.
TEST(EndToEnd, FivePercentLossIsBridged) {
  const RunResult r = run("e2e_loss", 10, pressing({"--drop", "0.05", "--seed", "3"}));
  SKIP_UNLESS_THE_PLATFORM_HELD(r);
  expect_commanded_to_the_end(r);
  EXPECT_GT(r.robot.at("dropped"), 0) << r.robot_log;
  EXPECT_EQ(r.robot.at("fallbacks"), 0) << r.robot_log;  // single losses are bridged by the KRC
  EXPECT_EQ(r.robot.at("fri_starts"), 1) << r.robot_log;
  EXPECT_EQ(r.robot.at("clicks"), 1) << r.robot_log;
  // (the controller's watchdog may trip when two or three losses in a row meet: a re-seed)
  expect_no_jump(r, 10);
}

// Fault injection: 200 ms without any datagram in CMD. The KRC falls back to MON and holds
// where the arm is; the KRL setpoint has not moved, so the FRI offset (where the skill took
// the arm) is still active when KRL calls friStart again. The remote mirrors the applied
// setpoint (cmdCartPos composed with the offset), friStart accepts it, the skill is re-seeded
// there and the first command moves no more than the step limit.
TEST(EndToEnd, OutageOf200msFallsBackHoldsAndRecoversWithTheFriOffset) {
  const RunResult r = run("e2e_outage", 10, pressing({"--outage-at", "3.0", "--outage-ms", "200"}));
  SKIP_UNLESS_THE_PLATFORM_HELD(r);
  EXPECT_GE(r.robot.at("fallbacks"), 1) << r.robot_log;             // persistent misses -> MON
  EXPECT_GE(r.controller.at("link_losses"), 1) << r.controller_log;  // watchdog tripped
  EXPECT_GE(r.robot.at("fri_starts"), 2) << r.robot_log;            // the KRL restarted
  EXPECT_EQ(r.robot.at("refused"), 0) << r.robot_log;               // the mirror was the applied setpoint
  EXPECT_GE(r.controller.at("seeds"), 2) << r.controller_log;       // re-seeded, no stale target
  EXPECT_GT(r.robot.at("outage"), 0) << r.robot_log;
  // The arm is on the cap, 40-50 mm below the KRL setpoint: a mirror of cmdCartPos alone
  // would have been refused (friStart's tolerance is 5 mm).
  EXPECT_GT(r.robot.at("max_start_offset_mm"), 20.0) << r.robot_log;
  expect_no_jump(r, 10);
}

// Every drive off for 300 ms in CMD (the brakes hold the arm): the remote mirrors, the KRC
// applies nothing and stays in CMD; with the power back the skill is re-seeded and goes on.
TEST(EndToEnd, DrivesOffInCommandModeMirrorThenResume) {
  const RunResult r = run("e2e_drives", 10, pressing({"--drives-off-at", "3.0", "--drives-off-ms", "300"}));
  SKIP_UNLESS_THE_PLATFORM_HELD(r);
  expect_commanded_to_the_end(r);
  EXPECT_EQ(r.robot.at("fallbacks"), 0) << r.robot_log;
  EXPECT_EQ(r.robot.at("fri_starts"), 1) << r.robot_log;
  EXPECT_NEAR(r.controller.at("drives_off"), 30, 2) << r.controller_log;
  EXPECT_EQ(r.controller.at("seeds"), 2) << r.controller_log;
  expect_no_jump(r, 10);
}

// A third party on the network (this test process, its own port) sends forged measurements,
// state CMD and a pose 5 cm from the arm's, every 10 ms from 1.5 s (the KRC has spoken) to the
// end of the run. The
// controller belongs to the KRC that spoke first: each forged datagram is dropped, counted and
// never answered, and the run is the run without it: the skill steps once per KRC cycle, the
// limits clip no setpoint step, and the arm moves no faster (the press without an intruder:
// 0.064 m/s, steps up to 0.63 mm; answering the intruder: 912 steps clipped, 2.5 mm steps,
// 0.17 m/s, no click).
TEST(EndToEnd, ForgedMeasurementsFromAnotherSenderAreDroppedAndNeverAnswered) {
  RunOptions o = pressing();
  o.forge_period_ms = 10;
  const RunResult r = run("e2e_forged", 10, o);
  SKIP_UNLESS_THE_PLATFORM_HELD(r);
  expect_commanded_to_the_end(r);
  expect_link_held(r);
  EXPECT_GT(r.forged_sent, 250);
  EXPECT_EQ(value(r.controller, "foreign"), r.forged_sent) << r.controller_log;
  EXPECT_LE(r.controller.at("accepted"), r.robot.at("sent")) << r.controller_log << r.robot_log;
  EXPECT_EQ(r.controller.at("skill_steps"), r.controller.at("commanded")) << r.controller_log;
  EXPECT_EQ(r.controller.at("limit_step"), 0) << r.controller_log;
  EXPECT_EQ(r.robot.at("clicks"), 1) << r.robot_log;
  EXPECT_LT(r.robot.at("max_setpoint_step_mm"), 1.0) << r.robot_log;
  EXPECT_LT(r.robot.at("max_tcp_speed"), 0.1) << r.robot_log;
}

// A link loss the KRC rides through: 40 ms with nothing through at 3.0 s (on the cap), 4
// measurements lost, fewer than the KRC's 5 in a row, so it stays in CMD while the
// controller's watchdog trips (3 missed periods). The skill goes on from its belief (resumed,
// not re-seeded: one seed in the run) and presses the button as without the loss (measured:
// 15.009 mm travel, 0.0638 m/s; without the loss 15.008 mm, 0.0638 m/s). Re-seeded, as before
// the resume, its belief restarted on the cap and the button was not pressed (3.54 mm).
TEST(EndToEnd, ALinkLossTheKrcRodeThroughResumesTheSkill) {
  const RunResult r = run("e2e_ride", 10, pressing({"--outage-at", "3.0", "--outage-ms", "40"}));
  SKIP_UNLESS_THE_PLATFORM_HELD(r);
  expect_commanded_to_the_end(r);
  EXPECT_EQ(r.robot.at("outage"), 4) << r.robot_log;
  EXPECT_EQ(r.robot.at("fallbacks"), 0) << r.robot_log;
  EXPECT_EQ(r.robot.at("fri_starts"), 1) << r.robot_log;
  EXPECT_EQ(r.controller.at("link_losses"), 2) << r.controller_log;  // the outage, and friClose
  EXPECT_EQ(value(r.controller, "resumes"), 1) << r.controller_log;
  EXPECT_EQ(r.controller.at("seeds"), 1) << r.controller_log;
  EXPECT_EQ(r.robot.at("clicks"), 1) << r.robot_log;
  EXPECT_GT(r.robot.at("max_travel_mm"), 3.0) << r.robot_log;
  expect_no_jump(r, 10);
}

// The controller stopped (SIGSTOP) for 100 ms, 3.0 s after the robot started: 9 answers
// missed, the KRC falls back to MON (5 misses in a row) and the KRL starts FRI again. Woken,
// the controller reads the queued measurements: the first, sent while the KRC was still in
// CMD, resumes the skill (answered late, applied by nobody), the MON ones after it make it
// re-seed at the second friStart (the KRC left CMD). Nothing jumps; the button is pressed.
TEST(EndToEnd, AStallOfTheRemoteOf100msTheKrcFellBackFromReseedsTheSkill) {
  RunOptions o = pressing();
  o.stall_at = 3.0;
  o.stall_ms = 100;
  const RunResult r = run("e2e_stall", 10, o);
  SKIP_UNLESS_THE_PLATFORM_HELD(r);
  EXPECT_EQ(r.robot.at("fallbacks"), 1) << r.robot_log;
  EXPECT_EQ(r.robot.at("fri_starts"), 2) << r.robot_log;
  EXPECT_EQ(r.robot.at("refused"), 0) << r.robot_log;
  EXPECT_EQ(r.robot.at("completed"), 1) << r.robot_log;
  EXPECT_EQ(value(r.controller, "resumes"), 1) << r.controller_log;
  EXPECT_EQ(r.controller.at("seeds"), 2) << r.controller_log;
  EXPECT_EQ(r.robot.at("clicks"), 1) << r.robot_log;
  expect_no_jump(r, 10);
}

// --- Frames end to end: the TCP turned 30 deg about the tool's axis -------------------------

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;

// The button skill for a TCP turned by `yaw` about its own z axis: q' = q p (p the turn), the
// same for the quaternion rate; positions, velocities, forces and gains are base-frame and stay.
// The mean and covariance's orientation blocks go through the (orthogonal) matrix of q -> q p.
bool turned_model(const std::string& from, const std::string& to, double yaw, std::string& error) {
  using Spec = incontact::SkillSpec<double, 10, 256, 3>;
  const std::string text = incontact::host::read_all(from);
  auto model = std::make_unique<incontact::Model<Spec>>();
  incontact::ModelFileError err;
  if (!incontact::load_model(text.data(), text.size(), *model, err)) {
    error = "cannot load " + from;
    return false;
  }
  const double c = std::cos(yaw / 2), s = std::sin(yaw / 2);
  Eigen::Matrix4d right;  // [w x y z] -> [w x y z] of q (x) (c, 0, 0, s)
  right << c, 0, 0, -s,  //
      0, c, s, 0,        //
      0, -s, c, 0,       //
      s, 0, 0, c;
  Eigen::Matrix<double, Spec::ObsDim, Spec::ObsDim> t = Eigen::Matrix<double, Spec::ObsDim, Spec::ObsDim>::Identity();
  t.block<4, 4>(Spec::Layout::orientation, Spec::Layout::orientation) = right;
  t.block<4, 4>(Spec::Layout::orientation_rate, Spec::Layout::orientation_rate) = right;
  for (int i = 0; i < Spec::N; ++i) {
    model->mean.col(i) = t * model->mean.col(i);
    model->covariance[static_cast<std::size_t>(i)] = t * model->covariance[static_cast<std::size_t>(i)] * t.transpose();
  }
  std::vector<char> buffer(incontact::model_file_capacity<Spec>());
  std::size_t size = 0;
  if (!incontact::save_model(*model, buffer.data(), buffer.size(), size)) {
    error = "model too large to save";
    return false;
  }
  std::ofstream out(to, std::ios::binary);
  out.write(buffer.data(), static_cast<std::streamsize>(size));
  return static_cast<bool>(out);
}

// A trace row's columns by name.
struct Row {
  const incontact::host::CsvTable* table;
  const std::vector<double>* values;
  double operator[](const char* name) const {
    const int c = table->column(name);
    EXPECT_GE(c, 0) << "no column " << name;
    return c < 0 ? 0.0 : (*values)[static_cast<std::size_t>(c)];
  }
  Vec6 six(const char* a, const char* b, const char* c, const char* d, const char* e, const char* f) const {
    Vec6 v;
    v << (*this)[a], (*this)[b], (*this)[c], (*this)[d], (*this)[e], (*this)[f];
    return v;
  }
};

// Wire order (Fx Fy Fz Tz Ty Tx, X Y Z RZ RY RX) of a project-order vector.
Vec6 wire_order(const Vec6& v) {
  Vec6 w;
  w << v(0), v(1), v(2), v(5), v(4), v(3);
  return w;
}

Vec6 rotated(const Mat3& m, const Vec6& v) {
  Vec6 out;
  out << m * v.head<3>(), m * v.tail<3>();
  return out;
}

// Diagonal gains through the TCP frame: the remote sends diag(R^T K R), the KRC applies
// diag(R diag(k_tcp) R^T); with R a turn about z and kx = ky both are exact.
Vec6 gains_to_tcp(const Mat3& r, const Vec6& k) {
  const Mat3 w = r.cwiseProduct(r).transpose();  // w(j, i) = R_ij^2
  return rotated(w, k);
}
Vec6 gains_to_base(const Mat3& r, const Vec6& k_tcp) { return rotated(r.cwiseProduct(r), k_tcp); }

// The wire's float32 (6e-8 relative) through a rotation given in float32 on one side and in
// double on the other: 1e-6 of the largest component, and 1e-5 absolute.
double tolerance(const Vec6& v) { return 1e-5 + 1e-6 * v.cwiseAbs().maxCoeff(); }

// Both processes' traces checked against each other and against this test's own rotation
// algebra (Eigen, not port/wire_map.hpp): estExtTcpFT and addTcpFT are the base-frame wrenches
// in the TCP frame (wire order), the gains diag(R^T K R), and each side's base-frame values
// equal the other's. The TCP is turned 30 deg about its axis, so R is not symmetric and mixes
// x and y (the pen is round about that axis: the press is the same).
TEST(EndToEnd, FramesOfEveryWrenchAndGainWithTheToolTurnedAboutItsAxis) {
  const std::string dir = ::testing::TempDir();
  const std::string model = dir + "incontact_" + std::to_string(getpid()) + "_e2e_frames_turned.model";
  const std::string prefix = dir + "incontact_" + std::to_string(getpid()) + "_e2e_frames_";
  const std::string robot_trace = prefix + "robot.csv", controller_trace = prefix + "controller.csv";
  const double yaw = 30.0 * M_PI / 180.0;
  std::string error;
  ASSERT_TRUE(turned_model(INCONTACT_BROAD_MODEL, model, yaw, error)) << error;
  RunOptions o = pressing({"--tool-yaw", "30", "--trace", robot_trace});
  o.model = model;
  o.controller = {"--trace", controller_trace};
  const RunResult r = run("e2e_frames", 10, o);
  ASSERT_EQ(r.robot_exit, 0) << r.robot_log;
  ASSERT_EQ(r.controller_exit, 0) << r.controller_log;
  EXPECT_GT(r.robot.at("max_travel_mm"), 1.0) << r.robot_log;  // pressing, as without the turn

  incontact::host::CsvTable robot, controller;
  ASSERT_TRUE(incontact::host::read_numeric_csv(robot_trace, robot, error)) << error;
  ASSERT_TRUE(incontact::host::read_numeric_csv(controller_trace, controller, error)) << error;
  std::map<int, std::size_t> robot_at_seq;
  for (std::size_t i = 0; i < robot.rows.size(); ++i) robot_at_seq[static_cast<int>(Row{&robot, &robot.rows[i]}["seq"])] = i;

  const Mat3 turn(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
  int joined = 0, applied = 0;
  double largest_lateral_measured = 0, largest_lateral_commanded = 0;
  for (const std::vector<double>& values : controller.rows) {
    const Row c{&controller, &values};
    const auto found = robot_at_seq.find(static_cast<int>(c["seq"]));
    ASSERT_NE(found, robot_at_seq.end()) << "no robot row for seq " << c["seq"];
    const Row k{&robot, &robot.rows[found->second]};
    ++joined;
    Mat3 rot;
    rot << k["r00"], k["r01"], k["r02"], k["r10"], k["r11"], k["r12"], k["r20"], k["r21"], k["r22"];
    ASSERT_LT(Eigen::AngleAxisd(turn.transpose() * rot).angle(), 0.02) << "the TCP is turned 30 deg about z";

    // Measured: the arm's base-frame wrench -> estExtTcpFT (environment on the tool, TCP frame)
    // -> the controller's base-frame wrench (tool on the environment).
    const Vec6 arm = k.six("fx", "fy", "fz", "tx", "ty", "tz");
    const Vec6 wire = k.six("est_fx", "est_fy", "est_fz", "est_tz", "est_ty", "est_tx");
    EXPECT_LT((wire - wire_order(rotated(rot.transpose(), -arm))).cwiseAbs().maxCoeff(), tolerance(arm)) << c["seq"];
    const Vec6 measured = c.six("fx", "fy", "fz", "tx", "ty", "tz");
    EXPECT_LT((measured - arm).cwiseAbs().maxCoeff(), tolerance(arm)) << c["seq"];
    largest_lateral_measured = std::max(largest_lateral_measured, arm.head<2>().norm());

    if (k["applied"] != 1) continue;  // the answer missed its window: nothing applied
    ++applied;
    // Commanded: the controller's base-frame command -> addTcpFT and cartStiffness (TCP frame)
    // -> the simulator's base-frame eq. 14 inputs.
    const Vec6 sent = c.six("cmd_fx", "cmd_fy", "cmd_fz", "cmd_tx", "cmd_ty", "cmd_tz");
    const Vec6 add = k.six("add_fx", "add_fy", "add_fz", "add_tz", "add_ty", "add_tx");
    EXPECT_LT((add - wire_order(rotated(rot.transpose(), sent))).cwiseAbs().maxCoeff(), tolerance(sent)) << c["seq"];
    EXPECT_LT((k.six("cmd_fx", "cmd_fy", "cmd_fz", "cmd_tx", "cmd_ty", "cmd_tz") - sent).cwiseAbs().maxCoeff(),
              tolerance(sent)) << c["seq"];
    largest_lateral_commanded = std::max(largest_lateral_commanded, sent.head<2>().norm());
    const Vec6 gains = c.six("cmd_kx", "cmd_ky", "cmd_kz", "cmd_krx", "cmd_kry", "cmd_krz");
    const Vec6 k_wire = k.six("k_x", "k_y", "k_z", "k_rx", "k_ry", "k_rz");
    EXPECT_LT((k_wire - gains_to_tcp(rot, gains)).cwiseAbs().maxCoeff(), tolerance(gains)) << c["seq"];
    const Vec6 k_applied = k.six("cmd_kx", "cmd_ky", "cmd_kz", "cmd_krx", "cmd_kry", "cmd_krz");
    EXPECT_LT((k_applied - gains_to_base(rot, k_wire)).cwiseAbs().maxCoeff(), tolerance(gains)) << c["seq"];
  }
  EXPECT_GT(joined, 400);
  EXPECT_GT(applied, 400);
  // The checks have teeth: lateral forces that the turn would send elsewhere, well above the
  // tolerances (an R for R^T would be off by |f_xy| sin 60 deg).
  EXPECT_GT(largest_lateral_measured, 0.05);
  EXPECT_GT(largest_lateral_commanded, 0.05);
}

}  // namespace
