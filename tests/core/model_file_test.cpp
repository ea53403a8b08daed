// The model file: bit-exact round trips and a table of malformed files, each refused with its
// message (docs/model-format.md).
#include "incontact/model_file.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "random_model.hpp"

namespace incontact {
namespace {

using D3 = SkillSpec<double, 3, 20>;
using F3 = SkillSpec<float, 3, 20>;
using W2 = SkillSpec<double, 2, 20, 6>;

template <class Spec>
std::string save(const Model<Spec>& m) {
  static char buffer[model_file_capacity<SkillSpec<double, 20, 20, 6>>()];
  std::size_t size = 0;
  EXPECT_TRUE(save_model(m, buffer, sizeof buffer, size));
  return std::string(buffer, size);
}

template <class Spec>
bool bitwise_equal(const Model<Spec>& a, const Model<Spec>& b) {
  bool same = a.t_max == b.t_max && std::memcmp(&a.period, &b.period, sizeof a.period) == 0;
  const auto eq = [&same](const auto& x, const auto& y) {
    same = same && std::memcmp(x.data(), y.data(), sizeof(x(0)) * static_cast<std::size_t>(x.size())) == 0;
  };
  eq(a.initial, b.initial);
  eq(a.transition, b.transition);
  eq(a.mean, b.mean);
  for (int i = 0; i < Spec::N; ++i) eq(a.covariance[i], b.covariance[i]);
  eq(a.duration_mean, b.duration_mean);
  eq(a.duration_variance, b.duration_variance);
  eq(a.contact_probability, b.contact_probability);
  eq(a.stiffness_min, b.stiffness_min);
  eq(a.stiffness_max, b.stiffness_max);
  eq(a.damping, b.damping);
  for (int j = 0; j < Spec::ForceDim; ++j) {
    same = same && std::memcmp(&a.contact[j], &b.contact[j], sizeof a.contact[j]) == 0;
  }
  return same;
}

template <class Spec>
void round_trip(std::uint64_t seed) {
  Random rng(seed);
  const Model<Spec> m = test::random_model<Spec>(rng, 20);
  const std::string text = save(m);
  Model<Spec> back;
  ModelFileError err;
  ASSERT_TRUE(load_model(text.data(), text.size(), back, err)) << err.message;
  EXPECT_TRUE(bitwise_equal(m, back));
  EXPECT_EQ(save(back), text);  // and saving again gives the same bytes
}

TEST(ModelFile, RoundTripIsBitExact) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    round_trip<D3>(seed);
    round_trip<F3>(seed);
    round_trip<W2>(seed);
  }
}

TEST(ModelFile, ReadsHexadecimalAndCommentsAndBlankLines) {
  Random rng(3);
  Model<D3> m = test::random_model<D3>(rng, 20);
  m.period = 0.01;
  std::string text = save(m);
  const std::string decimal = "period 0.01\n";
  const auto at = text.find(decimal);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, decimal.size(), "\n# the control period, s\nperiod   0x1.47ae147ae147bp-7   # 10 ms\n\n");
  Model<D3> back;
  ModelFileError err;
  ASSERT_TRUE(load_model(text.data(), text.size(), back, err)) << err.message;
  EXPECT_EQ(back.period, 0.01);
}

struct Malformed {
  const char* what;
  std::string (*edit)(std::string);
  const char* message;
};

std::string replace_line(std::string text, const std::string& starts_with, const std::string& by, int nth = 0) {
  std::size_t pos = 0;
  for (int k = 0; k <= nth; ++k) {
    pos = text.find("\n" + starts_with, k == 0 ? 0 : pos + 1);
    if (pos == std::string::npos) return text;
  }
  const std::size_t end = text.find('\n', pos + 1);
  return text.substr(0, pos + 1) + by + text.substr(end);
}

// Line numbers follow from save(): header comment 1, version 2, states 3, force_dim 4,
// t_max 5, period 6, initial 7, transition 8-10, duration_mean 11, duration_variance 12,
// state 0 at 13, its mean 14, covariance 15-31, state 1 at 32 ...
const Malformed kMalformed[] = {
    {"wrong version", [](std::string t) { return replace_line(t, "incontact-model", "incontact-model 2"); },
     "line 2: field 'incontact-model': unsupported format version (this build reads version 1)"},
    {"not a model file", [](std::string) { return std::string("hello 1\n"); },
     "line 1: expected field 'incontact-model', found 'hello'"},
    {"empty file", [](std::string) { return std::string("# nothing\n"); },
     "line 1: unexpected end of file, expected field 'incontact-model'"},
    {"wrong state count", [](std::string t) { return replace_line(t, "states", "states 4"); },
     "line 3: field 'states': 4 but this build expects 3"},
    {"t_max above capacity", [](std::string t) { return replace_line(t, "t_max", "t_max 21"); },
     "line 5: field 't_max': 21 outside 1..20 (this build's duration capacity)"},
    {"missing field", [](std::string t) { return replace_line(t, "period", "# period removed"); },
     "line 7: expected field 'period', found 'initial'"},
    {"extra field", [](std::string t) { return replace_line(t, "period", "period 0.01\ngain 3"); },
     "line 7: expected field 'initial', found 'gain'"},
    {"too few values", [](std::string t) { return replace_line(t, "initial", "initial 0.5 0.5"); },
     "line 7: field 'initial': expected 3 values, found 2"},
    {"too many values", [](std::string t) { return replace_line(t, "transition", "transition 0 0.5 0.5 0.1", 1); },
     "line 9: field 'transition': expected 3 values, found 4"},
    {"not a number", [](std::string t) { return replace_line(t, "duration_mean", "duration_mean 4 five 6"); },
     "line 11: field 'duration_mean': value 2 'five' is not a number"},
    {"NaN", [](std::string t) { return replace_line(t, "duration_variance", "duration_variance 4 5 nan"); },
     "line 12: field 'duration_variance': value 3 'nan' is not finite"},
    {"overflowing number", [](std::string t) { return replace_line(t, "period", "period 1e999"); },
     "line 6: field 'period': value 1 '1e999' is not finite"},
    {"state out of order", [](std::string t) { return replace_line(t, "state 0", "state 2"); },
     "line 13: field 'state': 2 but expected state 0"},
    {"content after end", [](std::string t) { return t + "initial 1 0 0\n"; },
     "unexpected content after 'end'"},
    {"truncated", [](std::string t) { return t.substr(0, t.find("\nstate 1")); },
     "unexpected end of file, expected field 'state'"},
    {"self-loop", [](std::string t) { return replace_line(t, "transition", "transition 0.5 0.5 0", 1); },
     "line 9: field 'transition': invalid model: transition has a self-loop (diagonal must be 0) (index 1)"},
    {"row not stochastic", [](std::string t) { return replace_line(t, "transition", "transition 0 0.3 0.3"); },
     "line 8: field 'transition': invalid model: transition row does not sum to 1 (index 0)"},
    {"initial not a distribution", [](std::string t) { return replace_line(t, "initial", "initial 0.5 0.6 0"); },
     "line 7: field 'initial': invalid model: initial probabilities are not a distribution"},
    {"period not positive", [](std::string t) { return replace_line(t, "period", "period -0.01"); },
     "line 6: field 'period': invalid model: period is not positive"},
    {"covariance not SPD",
     [](std::string t) {  // the first diagonal entry of state 1 made negative: symmetric, not SPD
       std::size_t pos = 0;
       for (int k = 0; k < 18; ++k) pos = t.find("\ncovariance ", pos + 1);
       const std::size_t value = pos + 12, end = t.find(' ', value);
       return t.substr(0, value) + "-1" + t.substr(end);
     },
     "line 34: field 'covariance': invalid model: covariance is not positive definite (index 1)"},
    {"duration variance zero", [](std::string t) { return replace_line(t, "duration_variance", "duration_variance 4 0 6"); },
     "line 12: field 'duration_variance': invalid model: duration variance is not positive (index 1)"},
    {"eta above one", [](std::string t) { return replace_line(t, "contact_probability", "contact_probability 0 1.5 0", 2); },
     "field 'contact_probability': invalid model: contact probability outside [0, 1] (index 2)"},
    {"stiffness range inverted",
     [](std::string t) { return replace_line(t, "stiffness_min", "stiffness_min 3000 0 0 0 0 0"); },
     "field 'stiffness_min': invalid model: stiffness range invalid (need 0 <= k_min <= k_max) (index 0)"},
    {"contact mixture invalid", [](std::string t) { return replace_line(t, "contact ", "contact 1.5 1 1 1"); },
     "field 'contact': invalid model: contact mixture is invalid (index 0)"},
};

TEST(ModelFile, RefusesEveryMalformedFileWithItsMessage) {
  Random rng(7);
  Model<D3> m = test::random_model<D3>(rng, 20);
  const std::string good = save(m);
  for (const auto& c : kMalformed) {
    const std::string text = c.edit(good);
    ASSERT_NE(text, good) << c.what << ": the edit did not apply";
    Model<D3> out;
    ModelFileError err;
    EXPECT_FALSE(load_model(text.data(), text.size(), out, err)) << c.what;
    EXPECT_NE(std::string(err.message).find(c.message), std::string::npos)
        << c.what << "\n  got:      " << err.message << "\n  expected: " << c.message;
  }
}

// A value too small for the scalar reads as zero (exporting a double-trained model to float:
// the button model's 4.5e-61 contact probability); a value too large is refused.
TEST(ModelFile, AValueBelowTheScalarsRangeReadsAsZeroAndOneAboveItIsRefused) {
  Random rng(5);
  const std::string good = save(test::random_model<D3>(rng, 20));
  const std::string tiny = replace_line(good, "contact_probability", "contact_probability 4.5e-61 0x1p-200 0.0000000000000000000000000000000000000000000000000000001", 0);
  ASSERT_NE(tiny, good);
  Model<F3> single;
  ModelFileError err;
  ASSERT_TRUE(load_model(tiny.data(), tiny.size(), single, err)) << err.message;
  // 1e-51 written with 60 zeros after the point and a positive exponent: tiny, not huge.
  const std::string zeros = replace_line(good, "contact_probability",
                                         "contact_probability 0." + std::string(60, '0') + "1e10 0 0", 0);
  Model<F3> single_zeros;
  ASSERT_TRUE(load_model(zeros.data(), zeros.size(), single_zeros, err)) << err.message;
  EXPECT_EQ(single_zeros.contact_probability(0, 0), 0.0f);
  EXPECT_EQ(single.contact_probability(0, 0), 0.0f);
  EXPECT_EQ(single.contact_probability(1, 0), 0.0f);
  EXPECT_EQ(single.contact_probability(2, 0), 0.0f);
  Model<D3> wide;
  ASSERT_TRUE(load_model(tiny.data(), tiny.size(), wide, err)) << err.message;
  EXPECT_EQ(wide.contact_probability(0, 0), 4.5e-61);
  EXPECT_EQ(wide.contact_probability(1, 0), 0x1p-200);

  const std::string below_double = replace_line(good, "period", "period 1e-999");
  ASSERT_FALSE(load_model(below_double.data(), below_double.size(), wide, err));  // zero: not a valid period
  EXPECT_NE(std::string(err.message).find("period is not positive"), std::string::npos) << err.message;

  for (const char* huge : {"period 1e39", "period 0x1p200", "period 10000000000000000000000000000000000000000.5e-1"}) {
    const std::string text = replace_line(good, "period", huge);
    ASSERT_FALSE(load_model(text.data(), text.size(), single, err)) << huge;
    EXPECT_NE(std::string(err.message).find("is not finite"), std::string::npos) << huge << ": " << err.message;
  }
}

TEST(ModelFile, SaveReportsATooSmallBuffer) {
  Random rng(1);
  const Model<D3> m = test::random_model<D3>(rng, 20);
  char small[256];
  std::size_t size = 0;
  EXPECT_FALSE(save_model(m, small, sizeof small, size));
}

}  // namespace
}  // namespace incontact
