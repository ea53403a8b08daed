// End to end over loopback UDP, two real processes: `incontact robot` in each strategy and the
// project's KUKA-like remotes (sample_remote.cpp): joint position mirroring with flags 0x0001
// and the ready integer 10 (strategy 10 and 30), Cartesian pose + wrench with 0x0500 (20), and
// a remote that raises its flag only after PERFECT in MON (20). Each reaches CMD, runs the
// KRL's budget, and stops on $FRI_TO_INT[1] = -1; the robot ends with friStop, friClose.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "incontact/host/process.hpp"

namespace {

using incontact::host::read_all;
using incontact::host::spawn;
using incontact::host::summary;
using incontact::host::wait_for;

struct Pair {
  std::map<std::string, double> robot, remote;
  std::string robot_out, remote_out;
  int robot_exit = -1, remote_exit = -1;
};

Pair run(const std::string& strategy, const std::string& mode, int port) {
  const std::string dir = ::testing::TempDir();
  const std::string robot_log = dir + "sample_robot_" + mode + strategy + ".txt";
  const std::string remote_log = dir + "sample_remote_" + mode + strategy + ".txt";
  const auto remote = spawn({INCONTACT_SAMPLE_REMOTE, "--mode", mode, "--port", std::to_string(port)}, remote_log);
  const auto robot = spawn({INCONTACT_CLI, "robot", "--strategy", strategy, "--run-time", "1.5", "--ready-timeout", "5",
                            "--port", std::to_string(port), "--status-period", "0"},
                           robot_log);
  Pair p;
  p.robot_exit = wait_for(robot);
  p.remote_exit = wait_for(remote);
  p.robot_out = read_all(robot_log);
  p.remote_out = read_all(remote_log);
  p.robot = summary(p.robot_out, "robot summary:");
  p.remote = summary(p.remote_out, "sample remote:");
  return p;
}

void expect_ran_and_stopped(const Pair& p) {
  EXPECT_EQ(p.robot_exit, 0) << p.robot_out;
  EXPECT_EQ(p.remote_exit, 0) << p.remote_out;
  EXPECT_EQ(p.robot.at("completed"), 1) << p.robot_out;
  EXPECT_GE(p.robot.at("fri_starts"), 1) << p.robot_out;
  EXPECT_EQ(p.robot.at("refused"), 0) << p.robot_out;
  EXPECT_EQ(p.remote.at("stopped"), 1) << p.remote_out;
  EXPECT_GE(p.remote.at("cmd"), 140) << p.remote_out;  // 1.5 s of CMD at 10 ms, a fallback aside
  // friStop, then the stop request, then friClose (docs/fri-port.md, "Handshake").
  const auto stop = p.robot_out.rfind("friStop()"), request = p.robot_out.rfind("$FRI_TO_INT[1] = -1"),
             close = p.robot_out.rfind("friClose()");
  ASSERT_NE(stop, std::string::npos) << p.robot_out;
  EXPECT_LT(stop, request);
  EXPECT_LT(request, close);
}

TEST(SampleRemotes, JointPositionMirroringWithReadyTenInStrategy10) {
  const Pair p = run("10", "joint", 49961);
  expect_ran_and_stopped(p);
}

TEST(SampleRemotes, JointPositionMirroringInStrategy30) { expect_ran_and_stopped(run("30", "joint", 49962)); }

TEST(SampleRemotes, CartesianPoseAndWrenchWith0x0500InStrategy20) { expect_ran_and_stopped(run("20", "cartesian", 49963)); }

TEST(SampleRemotes, ARemoteWaitingForPerfectInMonitorModeStarts) {
  const Pair p = run("20", "wait-perfect", 49964);
  expect_ran_and_stopped(p);
  EXPECT_GE(p.remote.at("ready_at"), 11) << p.remote_out;  // PERFECT from the 10th answer on
}

}  // namespace
