// `incontact export` end to end: the headers the CLI wrote at build time (make-golden.sh,
// from the committed fixture models and the handle experiment's), compiled here, give a step bit-identical to loading the model file, for
// every option combination (each reads different members of PreparedModel).
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "golden_format.hpp"
#include "incontact/model_file.hpp"
#include "skill_handle_double.hpp"
#include "skill_handle_float.hpp"
#include "skill_n10_float.hpp"
#include "skill_n15_double.hpp"
#include "skill_n15_float.hpp"
#include "skill_n8f6_double.hpp"
#include "skill_n8f6_float.hpp"

namespace {

namespace golden = incontact::target_golden;
using incontact::SkillOptions;

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The golden inputs of a fixture, measured pose and wrench (what the firmware replays).
template <typename Scalar>
struct GoldenInput {
  incontact::Pose<Scalar> pose;
  incontact::Vec<Scalar, 6> wrench;
};

template <typename Scalar>
std::vector<GoldenInput<Scalar>> golden_inputs(const std::string& bin) {
  const std::string data = read_file(bin);
  std::vector<GoldenInput<Scalar>> inputs;
  if (data.size() < sizeof(golden::Header)) return inputs;
  golden::Header h;
  std::memcpy(&h, data.data(), sizeof h);
  if (h.scalar_bytes != sizeof(Scalar)) return inputs;
  const std::size_t record = golden::record_values(h) * sizeof(Scalar);
  for (std::uint32_t k = 0; k < h.steps; ++k) {
    Scalar in[golden::kInputValues];
    std::memcpy(in, data.data() + sizeof h + k * record, sizeof in);
    inputs.push_back({golden::unpack_pose(in), golden::unpack_wrench(in)});
  }
  return inputs;
}

std::vector<SkillOptions> every_option_combination() {
  std::vector<SkillOptions> all;
  for (auto belief : {incontact::BeliefKind::segment_end, incontact::BeliefKind::occupancy})
    for (auto cond : {incontact::Conditioning::separate, incontact::Conditioning::joint})
      for (auto init : {incontact::InitialSegment::standard, incontact::InitialSegment::printed})
        for (auto law : {incontact::StiffnessLaw::compliant_in_contact, incontact::StiffnessLaw::printed}) {
          // Half in the paper's form, half from the defaults (contact evidence, bounded GMR, ...).
          SkillOptions o = init == incontact::InitialSegment::printed ? incontact::paper_options() : SkillOptions{};
          o.belief = belief;
          o.conditioning = cond;
          o.initial_segment = init;
          o.stiffness_law = law;
          all.push_back(o);
        }
  return all;
}

// model_path: the model file the header was exported from. torque_steps: the steps whose
// feed-forward torque was not zero, so a 6-axis case shows that its torque rows were compared,
// not only zeros. steps: the golden file's (0: a recorded trace's, whatever its length).
template <class Spec>
void expect_bit_identical(const std::string& model_path, const char* bin_name,
                          void (*fill)(incontact::PreparedModel<Spec>&), int* torque_steps = nullptr,
                          std::size_t steps = 300) {
  using Scalar = typename Spec::Scalar;
  const std::string text = read_file(model_path);
  const std::string model_name = model_path.substr(model_path.rfind('/') + 1);
  auto model = std::make_unique<incontact::Model<Spec>>();
  incontact::ModelFileError err;
  ASSERT_TRUE(incontact::load_model(text.data(), text.size(), *model, err)) << err.message;
  auto flash = std::make_unique<incontact::PreparedModel<Spec>>();
  fill(*flash);
  const auto inputs = golden_inputs<Scalar>(std::string(INCONTACT_GENERATED_DIR) + "/" + bin_name);
  if (steps > 0) {
    ASSERT_EQ(inputs.size(), steps);
  }
  ASSERT_FALSE(inputs.empty());

  auto from_file = std::make_unique<incontact::SkillController<Spec>>();
  auto from_header = std::make_unique<incontact::SkillController<Spec>>();
  int combination = 0;
  int compared_steps = 0;
  for (const SkillOptions& options : every_option_combination()) {
    ASSERT_TRUE(from_file->load(*model, options).ok());
    from_header->load_prepared(*flash, options);
    ASSERT_TRUE(from_file->reset(inputs[0].pose));
    ASSERT_TRUE(from_header->reset(inputs[0].pose));
    for (std::size_t k = 0; k < inputs.size(); ++k) {
      Scalar a[golden::output_values<Spec>()], b[golden::output_values<Spec>()];
      const incontact::SkillStep<Spec> step = from_file->step(inputs[k].pose, inputs[k].wrench);
      golden::pack(step, a);
      golden::pack(from_header->step(inputs[k].pose, inputs[k].wrench), b);
      ASSERT_EQ(std::memcmp(a, b, sizeof a), 0) << model_name << " options #" << combination << " step " << k;
      if (torque_steps != nullptr && !step.command.wrench.template tail<3>().isZero(0)) ++*torque_steps;
      ++compared_steps;
    }
    ++combination;
  }
  EXPECT_EQ(compared_steps, 16 * static_cast<int>(inputs.size()));
}

// A fixture model's header (fixtures/golden/target/).
template <class Spec>
void expect_fixture_bit_identical(const char* model_name, const char* bin_name,
                                  void (*fill)(incontact::PreparedModel<Spec>&), int* torque_steps = nullptr) {
  expect_bit_identical<Spec>(std::string(INCONTACT_MODELS_DIR) + "/" + model_name, bin_name, fill, torque_steps);
}

// The handle's skill (the golden experiment's, N = 15, t_max 126) on its recorded pull, the
// measured wrench through contact.
TEST(TargetExport, HandleHeadersStepBitIdenticalToModelFileThroughContact) {
  const std::string model = std::string(INCONTACT_GENERATED_DIR) + "/skill_handle.model";
  using Float = incontact::exported::skill_handle_float::Spec;
  using Double = incontact::exported::skill_handle_double::Spec;
  static_assert(Float::N == 15 && Double::N == 15);
  expect_bit_identical<Float>(model, "skill_handle_float.bin", incontact::exported::skill_handle_float::fill, nullptr, 0);
  expect_bit_identical<Double>(model, "skill_handle_double.bin", incontact::exported::skill_handle_double::fill, nullptr,
                               0);
}

TEST(TargetExport, N10FloatHeaderStepsBitIdenticalToModelFile) {
  using Spec = incontact::exported::skill_n10_float::Spec;
  static_assert(std::is_same_v<Spec, incontact::SkillSpec<float, 10, golden::kFixtureTMax, 3>>);
  expect_fixture_bit_identical<Spec>("skill_n10.model", "skill_n10_float.bin", incontact::exported::skill_n10_float::fill);
}

TEST(TargetExport, N15FloatHeaderStepsBitIdenticalToModelFile) {
  using Spec = incontact::exported::skill_n15_float::Spec;
  expect_fixture_bit_identical<Spec>("skill_n15.model", "skill_n15_float.bin", incontact::exported::skill_n15_float::fill);
}

TEST(TargetExport, N15DoubleHeaderStepsBitIdenticalToModelFile) {
  using Spec = incontact::exported::skill_n15_double::Spec;
  static_assert(std::is_same_v<typename Spec::Scalar, double>);
  expect_fixture_bit_identical<Spec>("skill_n15.model", "skill_n15_double.bin", incontact::exported::skill_n15_double::fill);
}

// A 6-axis wrench model (force and torque, F = 6): the torque rows of every force member
// are exported too, and the steps' feed-forward torques agree bit for bit (and are not zero
// in most steps, so they are compared, not only zeros).
template <class Spec>
void expect_six_axis_bit_identical(const char* bin_name, void (*fill)(incontact::PreparedModel<Spec>&)) {
  static_assert(Spec::N == 8 && Spec::TMax == golden::kFixtureTMax && Spec::ForceDim == 6);
  int torque_steps = 0;
  expect_fixture_bit_identical<Spec>("skill_n8f6.model", bin_name, fill, &torque_steps);
  // The paper-form half sends its feed-forward torque in most steps (the defaults too: measured
  // contact, which would gate it to the measured torque, is off by default).
  EXPECT_GT(torque_steps, 8 * 300 / 2);
}

TEST(TargetExport, N8SixAxisFloatHeaderStepsBitIdenticalToModelFile) {
  using Spec = incontact::exported::skill_n8f6_float::Spec;
  static_assert(std::is_same_v<typename Spec::Scalar, float>);
  expect_six_axis_bit_identical<Spec>("skill_n8f6_float.bin", incontact::exported::skill_n8f6_float::fill);
}

TEST(TargetExport, N8SixAxisDoubleHeaderStepsBitIdenticalToModelFile) {
  using Spec = incontact::exported::skill_n8f6_double::Spec;
  static_assert(std::is_same_v<typename Spec::Scalar, double>);
  expect_six_axis_bit_identical<Spec>("skill_n8f6_double.bin", incontact::exported::skill_n8f6_double::fill);
}

// The header holds the prepared values exactly: member by member equal to prepare().
TEST(TargetExport, FilledPreparedModelEqualsPrepareOfTheFile) {
  using Spec = incontact::exported::skill_n15_float::Spec;
  const std::string text = read_file(std::string(INCONTACT_MODELS_DIR) + "/skill_n15.model");
  auto model = std::make_unique<incontact::Model<Spec>>();
  incontact::ModelFileError err;
  ASSERT_TRUE(incontact::load_model(text.data(), text.size(), *model, err)) << err.message;
  auto prepared = std::make_unique<incontact::PreparedModel<Spec>>();
  ASSERT_TRUE(incontact::prepare(*model, *prepared).ok());
  auto flash = std::make_unique<incontact::PreparedModel<Spec>>();
  incontact::exported::skill_n15_float::fill(*flash);
  EXPECT_EQ(flash->t_max, prepared->t_max);
  EXPECT_EQ(flash->period, prepared->period);
  EXPECT_TRUE((flash->transition.array() == prepared->transition.array()).all());
  EXPECT_TRUE((flash->duration_pmf.array() == prepared->duration_pmf.array()).all());
  EXPECT_TRUE((flash->duration_expected.array() == prepared->duration_expected.array()).all());
  for (int i = 0; i < Spec::N; ++i) {
    EXPECT_TRUE((flash->pose_cholesky[i].array() == prepared->pose_cholesky[i].array()).all()) << i;
    EXPECT_TRUE((flash->joint_gain_force[i].array() == prepared->joint_gain_force[i].array()).all()) << i;
    EXPECT_TRUE((flash->touch_pose_cholesky[i].array() == prepared->touch_pose_cholesky[i].array()).all()) << i;
    EXPECT_EQ(flash->touch_push_mask[i], prepared->touch_push_mask[i]) << i;
  }
  EXPECT_EQ(flash->pushed_axes, prepared->pushed_axes);
  EXPECT_TRUE((flash->touch_expectation.array() == prepared->touch_expectation.array()).all());
  EXPECT_TRUE((flash->hemisphere.array() == prepared->hemisphere.array()).all());
}

}  // namespace
