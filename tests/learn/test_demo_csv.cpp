// The demonstration CSV reader: a valid file, then every bad-input case, each asserting the
// message (file, line, column, what).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "incontact/learn/demo_csv.hpp"

namespace incontact::learn {
namespace {

using Set3 = DemoSet<3, 4, 64>;
using Set6 = DemoSet<6, 4, 64>;
using L3 = ObservationLayout<3>;

const char* kHeader = "t,x,y,z,qw,qx,qy,qz,fx,fy,fz\n";

// A valid file of n samples at 100 Hz moving along x, quaternion about z, pressing down.
std::string valid_csv(int n, double period = 0.01, bool flip_last = false) {
  std::string s = kHeader;
  char line[256];
  for (int k = 0; k < n; ++k) {
    const double a = 0.01 * k;
    double qw = std::cos(a / 2), qz = std::sin(a / 2);
    if (flip_last && k == n - 1) qw = -qw, qz = -qz;
    std::snprintf(line, sizeof line, "%.4f,%.6f,0.2,0.3,%.9f,0,0,%.9f,0.5,-0.25,%.3f\n", period * k, 0.001 * k, qw, qz,
                  -2.0 * k);
    s += line;
  }
  return s;
}

struct Read {
  DemoError error;
  std::string message;
};

template <class Set>
Read read_into(Set& set, const std::string& text, const char* name = "demo.csv") {
  DemoDiagnostic diag;
  const DemoError e = add_demo_csv(set, name, text.data(), text.size(), DemoReadOptions{}, diag);
  return {e, diag.message};
}

Read read(const std::string& text) {
  auto set = std::make_unique<Set3>();
  return read_into(*set, text);
}

TEST(DemoCsv, ReadsObservationsWithBackwardDifferenceVelocities) {
  auto set = std::make_unique<Set3>();
  const std::string text = valid_csv(10, 0.01, true);
  ASSERT_EQ(read_into(*set, text).error, DemoError::none);
  ASSERT_EQ(set->count, 1);
  EXPECT_EQ(set->length[0], 10);
  EXPECT_NEAR(set->period[0], 0.01, 1e-12);
  const auto* z = set->sequence(0);
  EXPECT_DOUBLE_EQ(z[3](L3::position + 0), 0.003);
  EXPECT_DOUBLE_EQ(z[3](L3::position + 2), 0.3);
  EXPECT_EQ(z[0].segment<3>(L3::velocity).norm(), 0.0);  // v_0 = 0
  EXPECT_NEAR(z[3](L3::velocity + 0), 0.1, 1e-9);          // (0.003 - 0.002) / 0.01
  EXPECT_NEAR(z[5](L3::force + 2), -10.0, 1e-12);
  EXPECT_NEAR(z[5](L3::force + 0), 0.5, 1e-12);
  // The last quaternion was written on the other hemisphere: flipped back, so qdot is the
  // rotation's (0.5 rad/s half-angle rate), not a jump of |2 q| / tau = 200.
  EXPECT_GT(z[9](L3::orientation), 0.0);
  EXPECT_NEAR(z[9].segment<4>(L3::orientation_rate).norm(), 0.5, 1e-3);
  EXPECT_NEAR(z[9].segment<4>(L3::orientation).norm(), 1.0, 1e-12);
}

TEST(DemoCsv, AcceptsCrlfAndTrailingEmptyLinesAndAWrench) {
  std::string text = valid_csv(5);
  std::string crlf;
  for (char c : text) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  EXPECT_EQ(read(crlf + "\n\n").error, DemoError::none);
  auto set = std::make_unique<Set6>();
  const std::string wrench = "t,x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz\n0,0,0,0,1,0,0,0,1,2,3,4,5,6\n0.01,0,0,0,1,0,0,0,1,2,3,4,5,6.5\n";
  ASSERT_EQ(read_into(*set, wrench).error, DemoError::none);
  EXPECT_EQ(set->sequence(0)[1](ObservationLayout<6>::force + 5), 6.5);
}

TEST(DemoCsv, MissingColumn) {
  const Read r = read("t,x,y,z,qw,qx,qy,qz,fx,fy\n0,0,0,0,1,0,0,0,0,0\n");
  EXPECT_EQ(r.error, DemoError::missing_column);
  EXPECT_EQ(r.message, "demo.csv:1:26: missing column 'fz'");
}

TEST(DemoCsv, ColumnOutOfOrderIsMissing) {
  const Read r = read("t,y,x,z,qw,qx,qy,qz,fx,fy,fz\n");
  EXPECT_EQ(r.error, DemoError::missing_column);
  EXPECT_EQ(r.message, "demo.csv:1:3: missing column 'x' (found 'y' in its place)");
}

TEST(DemoCsv, UnknownColumn) {
  const Read r = read("t,x,y,z,qw,qx,qy,qz,fx,fy,fz,speed\n");
  EXPECT_EQ(r.error, DemoError::unknown_column);
  EXPECT_EQ(r.message, "demo.csv:1:30: unknown column 'speed'");
  const Read w = read("t,x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz\n");
  EXPECT_EQ(w.error, DemoError::unknown_column);
  EXPECT_EQ(w.message, "demo.csv:1:30: unknown column 'tx' (a wrench demonstration: train with --wrench)");
}

TEST(DemoCsv, NotANumber) {
  const Read r = read(std::string(kHeader) + "0,0,0,0,1,0,0,0,0,0,0\n0.01,0,0.5x,0,1,0,0,0,0,0,0\n");
  EXPECT_EQ(r.error, DemoError::not_a_number);
  EXPECT_EQ(r.message, "demo.csv:3:8: column y: not a number '0.5x'");
}

TEST(DemoCsv, NaNAndInfinity) {
  Read r = read(std::string(kHeader) + "0,0,0,0,1,0,0,0,nan,0,0\n");
  EXPECT_EQ(r.error, DemoError::non_finite);
  EXPECT_EQ(r.message, "demo.csv:2:17: column fx: NaN or infinite value 'nan'");
  r = read(std::string(kHeader) + "0,0,0,0,1,0,0,0,0,0,-Inf\n");
  EXPECT_EQ(r.error, DemoError::non_finite);
  EXPECT_EQ(r.message, "demo.csv:2:21: column fz: NaN or infinite value '-Inf'");
  r = read(std::string(kHeader) + "0,1e999,0,0,1,0,0,0,0,0,0\n");
  EXPECT_EQ(r.error, DemoError::non_finite);
  EXPECT_EQ(r.message, "demo.csv:2:3: column x: NaN or infinite value '1e999'");
}

// Values beyond 1e12 and periods below 1 us are refused: derived velocities stay finite.
TEST(DemoCsv, OutOfRangeValuesAndPeriod) {
  Read r = read(std::string(kHeader) + "0,0,1e13,0,1,0,0,0,0,0,0\n");
  EXPECT_EQ(r.error, DemoError::out_of_range);
  EXPECT_EQ(r.message, "demo.csv:2:5: column y: value '1e13' out of range (|v| <= 1e+12)");
  r = read(std::string(kHeader) + "0,0,0,0,1,0,0,0,0,0,0\n1e-9,0,0,0,1,0,0,0,0,0,0\n");
  EXPECT_EQ(r.error, DemoError::period_irregular);
  EXPECT_EQ(r.message, "demo.csv:3:1: column t: period 1e-09 s below 1e-06 s");
}

TEST(DemoCsv, EmptyFieldAndWrongFieldCount) {
  Read r = read(std::string(kHeader) + "0,0,,0,1,0,0,0,0,0,0\n");
  EXPECT_EQ(r.error, DemoError::empty_field);
  EXPECT_EQ(r.message, "demo.csv:2:5: column y: empty field");
  r = read(std::string(kHeader) + "0,0,0,0,1,0,0,0,0,0\n");
  EXPECT_EQ(r.error, DemoError::field_count);
  EXPECT_EQ(r.message, "demo.csv:2:20: 10 fields, the header has 11");
  r = read(std::string(kHeader) + "0,0,0,0,1,0,0,0,0,0,0,7\n");
  EXPECT_EQ(r.error, DemoError::field_count);
  EXPECT_EQ(r.message, "demo.csv:2:23: 12 fields, the header has 11");
}

TEST(DemoCsv, NonUnitQuaternion) {
  const Read r = read(std::string(kHeader) + "0,0,0,0,1,0,0,0,0,0,0\n0.01,0,0,0,0.9,0,0,0,0,0,0\n");
  EXPECT_EQ(r.error, DemoError::quaternion_not_unit);
  EXPECT_EQ(r.message, "demo.csv:3:12: column qw: quaternion norm 0.9 is not 1 (tolerance 0.001)");
  // Within the tolerance: accepted and normalised.
  auto set = std::make_unique<Set3>();
  ASSERT_EQ(read_into(*set, std::string(kHeader) + "0,0,0,0,1.0005,0,0,0,0,0,0\n0.01,0,0,0,1,0,0,0,0,0,0\n").error,
            DemoError::none);
  EXPECT_DOUBLE_EQ(set->sequence(0)[0](L3::orientation), 1.0);
}

TEST(DemoCsv, TimeGoingBackwards) {
  const Read r = read(std::string(kHeader) + "0,0,0,0,1,0,0,0,0,0,0\n0.01,0,0,0,1,0,0,0,0,0,0\n0.005,0,0,0,1,0,0,0,0,0,0\n");
  EXPECT_EQ(r.error, DemoError::time_not_increasing);
  EXPECT_EQ(r.message, "demo.csv:4:1: column t: time 0.005 does not increase (previous 0.01)");
}

TEST(DemoCsv, TimeGap) {
  const Read r = read(std::string(kHeader) + "0,0,0,0,1,0,0,0,0,0,0\n0.01,0,0,0,1,0,0,0,0,0,0\n0.03,0,0,0,1,0,0,0,0,0,0\n");
  EXPECT_EQ(r.error, DemoError::time_gap);
  EXPECT_EQ(r.message, "demo.csv:4:1: column t: gap in time: interval 0.02 s, period 0.01 s");
}

TEST(DemoCsv, IrregularPeriod) {
  const Read r = read(std::string(kHeader) + "0,0,0,0,1,0,0,0,0,0,0\n0.01,0,0,0,1,0,0,0,0,0,0\n0.015,0,0,0,1,0,0,0,0,0,0\n");
  EXPECT_EQ(r.error, DemoError::period_irregular);
  EXPECT_EQ(r.message, "demo.csv:4:1: column t: irregular period: interval 0.005 s, period 0.01 s");
}

TEST(DemoCsv, TooFewSamplesInTheFileAndPerState) {
  Read r = read(std::string(kHeader) + "0,0,0,0,1,0,0,0,0,0,0\n");
  EXPECT_EQ(r.error, DemoError::too_few_samples);
  EXPECT_EQ(r.message, "demo.csv:2:1: 1 samples, at least 2 needed");
  auto set = std::make_unique<Set3>();
  ASSERT_EQ(read_into(*set, valid_csv(20), "long.csv").error, DemoError::none);
  ASSERT_EQ(read_into(*set, valid_csv(12), "short.csv").error, DemoError::none);
  DemoDiagnostic diag;
  EXPECT_EQ(check_demo_lengths(*set, 4, 3, diag), DemoError::none);
  EXPECT_EQ(check_demo_lengths(*set, 5, 3, diag), DemoError::too_few_samples);
  EXPECT_STREQ(diag.message, "short.csv:13:1: column t: demonstration has 12 samples, fewer than 3 per state for 5 states");
}

TEST(DemoCsv, PeriodsDifferBetweenDemonstrations) {
  auto set = std::make_unique<Set3>();
  ASSERT_EQ(read_into(*set, valid_csv(10, 0.01), "a.csv").error, DemoError::none);
  const Read r = read_into(*set, valid_csv(10, 0.02), "b.csv");
  EXPECT_EQ(r.error, DemoError::period_mismatch);
  EXPECT_EQ(r.message, "b.csv:3:1: column t: period 0.02 s differs from 0.01 s of the first demonstration");
  EXPECT_EQ(set->count, 1);
}

// 74 Hz with jitter onto 100 Hz: every output sample against a linear interpolation computed
// here from the written rows (and the quaternion's normalised lerp).
TEST(DemoCsv, ResampleBringsAnotherRateOntoThePeriod) {
  std::string text = kHeader;
  std::vector<std::array<double, 11>> rows;
  double t = 0;
  for (int k = 0; k < 40; ++k) {
    const double a = 0.02 * k;
    rows.push_back({t, 0.001 * k * k, 0.2, 0.3, std::cos(a / 2), 0, 0, std::sin(a / 2), 0.5, -0.25, -0.3 * k});
    t += (1.0 / 74) * (1 + 0.05 * std::sin(1.7 * k));
  }
  char line[400];
  for (const auto& r : rows) {
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", r[0],
                  r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8], r[9], r[10]);
    text += line;
  }
  DemoReadOptions plain;
  auto set = std::make_unique<Set3>();
  DemoDiagnostic diag;
  EXPECT_EQ(add_demo_csv(*set, "slow.csv", text.data(), text.size(), plain, diag), DemoError::time_gap);
  DemoReadOptions o;
  o.resample_period = 0.01;
  ASSERT_EQ(add_demo_csv(*set, "slow.csv", text.data(), text.size(), o, diag), DemoError::none) << diag.message;
  const int expected = static_cast<int>(std::floor(rows.back()[0] / 0.01 + 1e-9)) + 1;
  ASSERT_EQ(set->length[0], expected);
  EXPECT_DOUBLE_EQ(set->period[0], 0.01);
  EXPECT_EQ(set->source_samples[0], 40);
  EXPECT_NEAR(set->source_period[0], rows.back()[0] / 39, 1e-15);
  const auto* z = set->sequence(0);
  for (int k = 0; k < expected; ++k) {
    const double tk = 0.01 * k;
    std::size_t i = 0;
    while (i + 2 < rows.size() && rows[i + 1][0] <= tk) ++i;
    const double u = (tk - rows[i][0]) / (rows[i + 1][0] - rows[i][0]);
    const auto lerp = [&](int c) { return rows[i][c] + u * (rows[i + 1][c] - rows[i][c]); };
    EXPECT_NEAR(z[k](L3::position + 0), lerp(1), 1e-12) << k;
    EXPECT_NEAR(z[k](L3::force + 2), lerp(10), 1e-12) << k;
    Vec<double, 4> q(lerp(4), lerp(5), lerp(6), lerp(7));
    q.normalize();
    EXPECT_NEAR((z[k].segment<4>(L3::orientation) - q).norm(), 0, 1e-12) << k;
  }
}

TEST(DemoCsv, ResampleStillRefusesAGap) {
  std::string text = kHeader;
  for (int k = 0; k < 10; ++k) {
    char line[128];
    std::snprintf(line, sizeof line, "%.4f,0,0,0,1,0,0,0,0,0,0\n", k < 5 ? 0.0135 * k : 0.0135 * k + 1.0);
    text += line;
  }
  DemoReadOptions o;
  o.resample_period = 0.01;
  auto set = std::make_unique<Set3>();
  DemoDiagnostic diag;
  EXPECT_EQ(add_demo_csv(*set, "gap.csv", text.data(), text.size(), o, diag), DemoError::time_gap);
  EXPECT_STREQ(diag.message, "gap.csv:7:1: column t: gap in time: interval 1.0135 s, more than 3 x 0.0135 s");
}

// valid_csv's force is (0.5, -0.25, -2 k): over the first 0.03 s (k = 0, 1, 2) its mean is
// (0.5, -0.25, -2); a 6-axis file's torques are tared the same way.
TEST(DemoCsv, TareSubtractsTheMeanOverTheFirstSeconds) {
  EXPECT_EQ(tare_samples(0.03, 0.01, 10), 3);
  EXPECT_EQ(tare_samples(0.025, 0.01, 10), 3);  // t = 0, 0.01, 0.02 lie within 0.025 s
  EXPECT_EQ(tare_samples(0.001, 0.01, 10), 1);  // at least the first sample
  EXPECT_EQ(tare_samples(5, 0.01, 10), 10);     // at most the demonstration
  DemoReadOptions o;
  o.tare_seconds = 0.03;
  auto set = std::make_unique<Set3>();
  DemoDiagnostic diag;
  const std::string text = valid_csv(10);
  ASSERT_EQ(add_demo_csv(*set, "offset.csv", text.data(), text.size(), o, diag), DemoError::none) << diag.message;
  EXPECT_EQ(set->tare[0], (Vec<double, 3>(0.5, -0.25, -2.0)));
  const auto* z = set->sequence(0);
  for (int k = 0; k < 10; ++k) {
    EXPECT_EQ(z[k].segment<3>(L3::force), (Vec<double, 3>(0, 0, -2.0 * k + 2.0))) << k;
  }
  EXPECT_EQ(z[4].segment<3>(L3::position), (Vec<double, 3>(0.004, 0.2, 0.3)));  // the pose is untouched
  auto six = std::make_unique<Set6>();
  const std::string wrench = "t,x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz\n0,0,0,0,1,0,0,0,1,2,3,4,5,6\n0.01,0,0,0,1,0,0,0,1,2,3,4,5,6.5\n";
  o.tare_seconds = 0.005;  // the first sample only
  ASSERT_EQ(add_demo_csv(*six, "six.csv", wrench.data(), wrench.size(), o, diag), DemoError::none);
  EXPECT_EQ(six->sequence(0)[0].segment<6>(ObservationLayout<6>::force), (Vec<double, 6>::Zero()));
  EXPECT_EQ(six->sequence(0)[1](ObservationLayout<6>::force + 5), 0.5);
}

TEST(DemoCsv, EmptyFileEmptyLineAndCapacity) {
  Read r = read("");
  EXPECT_EQ(r.error, DemoError::empty_file);
  EXPECT_EQ(r.message, "demo.csv: empty file (expected a header row)");
  r = read(std::string(kHeader) + "0,0,0,0,1,0,0,0,0,0,0\n\n0.01,0,0,0,1,0,0,0,0,0,0\n");
  EXPECT_EQ(r.error, DemoError::empty_line);
  EXPECT_EQ(r.message, "demo.csv:3:1: empty line");
  r = read(valid_csv(65));
  EXPECT_EQ(r.error, DemoError::too_many_samples);
  EXPECT_EQ(r.message, "demo.csv:66:1: more than 64 samples (the capacity of this build)");
  auto set = std::make_unique<Set3>();
  for (int d = 0; d < 4; ++d) ASSERT_EQ(read_into(*set, valid_csv(5)).error, DemoError::none);
  r = read_into(*set, valid_csv(5), "fifth.csv");
  EXPECT_EQ(r.error, DemoError::too_many_demos);
  EXPECT_EQ(r.message, "fifth.csv: more demonstrations than the capacity of this build");
}

TEST(DemoCsv, BufferNeedNotBeNulTerminated) {
  std::string text = valid_csv(4);
  text += "0.04,0,0,0,1,0,0,0,0,0,0";  // no final newline
  auto set = std::make_unique<Set3>();
  DemoDiagnostic diag;
  // Pass all but the last two characters: the last row loses its field ",0".
  ASSERT_EQ(add_demo_csv(*set, "x.csv", text.data(), text.size() - 2, DemoReadOptions{}, diag), DemoError::field_count)
      << diag.message;
  EXPECT_STREQ(diag.message, "x.csv:6:23: 10 fields, the header has 11");
}

}  // namespace
}  // namespace incontact::learn
