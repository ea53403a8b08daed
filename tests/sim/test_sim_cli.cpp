// The CLI end to end: `incontact teach` and `incontact simulate` run as separate processes
// give bit-identical files, the demonstration format is exact, bad input ends cleanly.
#include <cmath>
#include <cstdio>
#include <fstream>

#include "cli_helpers.hpp"

namespace {

using namespace sim_cli;

TEST(SimCli, TeachInTwoProcessesIsBitIdenticalAndInTheDemonstrationFormat) {
  const fs::path a = scratch("teach_a"), b = scratch("teach_b");
  ASSERT_EQ(run("teach --scene button --count 2 --seed 5 --out " + a.string(), a / "log"), 0) << read_file(a / "log");
  ASSERT_EQ(run("teach --scene button --count 2 --seed 5 --out " + b.string(), b / "log"), 0) << read_file(b / "log");
  const std::string log = read_file(a / "log");
  EXPECT_NE(log.find("demo_01.csv: clicked"), std::string::npos) << log;
  EXPECT_NE(log.find("demo_02.csv: clicked"), std::string::npos) << log;
  std::size_t lengths[2] = {0, 0};
  for (int d = 0; d < 2; ++d) {
    const std::string name = d == 0 ? "demo_01.csv" : "demo_02.csv";
    const std::string text = read_file(a / name);
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text, read_file(b / name)) << name << " differs between two processes";
    const auto ls = lines(text);
    ASSERT_GT(ls.size(), 300u);
    EXPECT_EQ(ls[0], "t,x,y,z,qw,qx,qy,qz,fx,fy,fz");
    double min_fz = 0;
    for (std::size_t k = 1; k < ls.size(); ++k) {
      const auto v = fields(ls[k]);
      ASSERT_EQ(v.size(), 11u);
      EXPECT_EQ(v[0], static_cast<double>(k - 1) * 0.01);  // exactly k * 0.01
      const double qn = std::sqrt(v[4] * v[4] + v[5] * v[5] + v[6] * v[6] + v[7] * v[7]);
      EXPECT_NEAR(qn, 1.0, 1e-12);
      EXPECT_GE(v[4], 0.0);
      min_fz = std::min(min_fz, v[10]);
    }
    EXPECT_LT(min_fz, -12.0);  // pressed down: the tool pushes the button with fz < 0
    lengths[d] = ls.size();
  }
  EXPECT_NE(lengths[0], lengths[1]);  // timing varies between demonstrations
}

TEST(SimCli, TeachWrenchAddsTorqueColumns) {
  const fs::path a = scratch("teach_wrench");
  ASSERT_EQ(run("teach --scene handle --count 1 --seed 2 --wrench --out " + a.string(), a / "log"), 0)
      << read_file(a / "log");
  const auto ls = lines(read_file(a / "demo_01.csv"));
  ASSERT_GT(ls.size(), 2u);
  EXPECT_EQ(ls[0], "t,x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz");
  EXPECT_EQ(fields(ls[1]).size(), 14u);
  EXPECT_NE(read_file(a / "log").find("reached the stop"), std::string::npos);
}

TEST(SimCli, BadArgumentsGiveUsageAndExitCode2) {
  const fs::path a = scratch("bad_args");
  EXPECT_EQ(run("teach --scene table --out " + a.string(), a / "log"), 2);
  EXPECT_NE(read_file(a / "log").find("usage: incontact teach"), std::string::npos);
  EXPECT_EQ(run("teach --scene button", a / "log"), 2);
  EXPECT_EQ(run("simulate --scene button --out " + a.string(), a / "log"), 2);
  EXPECT_EQ(run("teach --help", a / "log"), 0);
  EXPECT_EQ(run("simulate --help", a / "log"), 0);
}

TEST(SimCli, TeachRefusesRealSetOptionsOutOfRange) {
  const fs::path a = scratch("bad_real_set_options");
  const std::pair<const char*, const char*> cases[] = {
      {"--tempo-spread 0.6", "--tempo-spread must be 0..0.5"},
      {"--force-spread -0.1", "--force-spread must be 0..0.5"},
      {"--ft-offset 25", "--ft-offset must be 0..20 N"},
      {"--ft-drift 11", "--ft-drift must be 0..10 N"},
      {"--ft-drift-time 0.1", "--ft-drift-time must be 0.5..1000 s"}};
  for (const auto& [option, message] : cases) {
    EXPECT_EQ(run(std::string("teach --scene button ") + option + " --out " + a.string(), a / "log"), 2) << option;
    EXPECT_NE(read_file(a / "log").find(message), std::string::npos) << read_file(a / "log");
  }
}

std::string command_file(double kz, bool extra_columns) {
  std::string s = "t,x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz,kx,ky,kz,krx,kry,krz,dx,dy,dz,drx,dry,drz";
  if (extra_columns) s += ",h_1,status";
  s += "\n";
  for (int k = 0; k < 400; ++k) {
    const double z = 0.255 - 0.06 * std::min(1.0, k / 200.0);
    const double fz = k > 200 ? -20.0 : 0.0;
    std::ostringstream row;
    row.precision(17);
    row << k * 0.01 << ",0.55,0," << z << ",1,0,0,0,0,0," << fz << ",0,0,0,2000,2000," << kz
        << ",200,200,200,0.7,0.7,0.7,0.7,0.7,0.7";
    if (extra_columns) row << ",0.5,0";
    s += row.str() + "\n";
  }
  return s;
}

TEST(SimCli, SimulatePlaysCommandsAndIsBitIdenticalAcrossProcesses) {
  const fs::path a = scratch("simulate_a"), b = scratch("simulate_b");
  std::ofstream(a / "commands.csv") << command_file(300, true);
  ASSERT_EQ(run("simulate --scene button --commands " + (a / "commands.csv").string() + " --out " + a.string(),
                a / "log"),
            0)
      << read_file(a / "log");
  ASSERT_EQ(run("simulate --scene button --commands " + (a / "commands.csv").string() + " --out " + b.string(),
                b / "log"),
            0);
  const std::string text = read_file(a / "simulation.csv");
  EXPECT_EQ(text, read_file(b / "simulation.csv"));
  const auto ls = lines(text);
  ASSERT_EQ(ls.size(), 401u);
  EXPECT_EQ(ls[0], "t,x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz,button_travel,clicked,click_count,lever_angle,at_stop");
  const auto last = fields(ls.back());
  EXPECT_EQ(last[16], 1.0);  // clicked once: 20 N feed-forward with low z stiffness
  EXPECT_NE(read_file(a / "log").find("button clicks: 1"), std::string::npos);
}

TEST(SimCli, SimulateReportsBadCommandsCleanly) {
  const fs::path a = scratch("simulate_bad");
  std::ofstream(a / "stiff.csv") << command_file(9000, false);
  EXPECT_EQ(run("simulate --scene button --commands " + (a / "stiff.csv").string() + " --out " + a.string(),
                a / "log"),
            1);
  EXPECT_NE(read_file(a / "log").find("bad command: stiffness"), std::string::npos) << read_file(a / "log");
  std::ofstream(a / "missing.csv") << "t,x,y,z\n0,0.5,0,0.3\n";
  EXPECT_EQ(run("simulate --scene button --commands " + (a / "missing.csv").string() + " --out " + a.string(),
                a / "log"),
            1);
  EXPECT_NE(read_file(a / "log").find("missing column 'qw'"), std::string::npos);
  std::ofstream(a / "nan.csv") << "t,x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz,kx,ky,kz,krx,kry,krz,dx,dy,dz,drx,dry,drz\n"
                                  "0,nan,0,0.3,1,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n";
  EXPECT_EQ(run("simulate --scene button --commands " + (a / "nan.csv").string() + " --out " + a.string(),
                a / "log"),
            1);
  EXPECT_NE(read_file(a / "log").find("not a finite number"), std::string::npos);
}

}  // namespace
