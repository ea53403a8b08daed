// `incontact export` end to end: the headers the CLI wrote at build time (make-golden.sh,
// from the committed fixture models), compiled here, give a step bit-identical to loading the model file, for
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

// The golden input poses of a fixture (what the firmware replays).
template <typename Scalar>
std::vector<incontact::Pose<Scalar>> golden_inputs(const std::string& bin) {
  const std::string data = read_file(bin);
  std::vector<incontact::Pose<Scalar>> poses;
  if (data.size() < sizeof(golden::Header)) return poses;
  golden::Header h;
  std::memcpy(&h, data.data(), sizeof h);
  if (h.scalar_bytes != sizeof(Scalar)) return poses;
  const std::size_t record = golden::record_values(h) * sizeof(Scalar);
  for (std::uint32_t k = 0; k < h.steps; ++k) {
    Scalar in[golden::kInputValues];
    std::memcpy(in, data.data() + sizeof h + k * record, sizeof in);
    poses.push_back(golden::unpack_pose(in));
  }
  return poses;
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

// torque_steps: the steps whose feed-forward torque was not zero, so a 6-axis case shows that
// its torque rows were compared, not only zeros.
template <class Spec>
void expect_bit_identical(const char* model_name, const char* bin_name, void (*fill)(incontact::PreparedModel<Spec>&),
                          int* torque_steps = nullptr) {
  using Scalar = typename Spec::Scalar;
  const std::string text = read_file(std::string(INCONTACT_MODELS_DIR) + "/" + model_name);
  auto model = std::make_unique<incontact::Model<Spec>>();
  incontact::ModelFileError err;
  ASSERT_TRUE(incontact::load_model(text.data(), text.size(), *model, err)) << err.message;
  auto flash = std::make_unique<incontact::PreparedModel<Spec>>();
  fill(*flash);
  const auto poses = golden_inputs<Scalar>(std::string(INCONTACT_GENERATED_DIR) + "/" + bin_name);
  ASSERT_EQ(poses.size(), 300u);

  auto from_file = std::make_unique<incontact::SkillController<Spec>>();
  auto from_header = std::make_unique<incontact::SkillController<Spec>>();
  int combination = 0;
  int compared_steps = 0;
  for (const SkillOptions& options : every_option_combination()) {
    ASSERT_TRUE(from_file->load(*model, options).ok());
    from_header->load_prepared(*flash, options);
    ASSERT_TRUE(from_file->reset(poses[0]));
    ASSERT_TRUE(from_header->reset(poses[0]));
    for (std::size_t k = 0; k < poses.size(); ++k) {
      Scalar a[golden::output_values<Spec>()], b[golden::output_values<Spec>()];
      const incontact::SkillStep<Spec> step = from_file->step(poses[k]);
      golden::pack(step, a);
      golden::pack(from_header->step(poses[k]), b);
      ASSERT_EQ(std::memcmp(a, b, sizeof a), 0) << model_name << " options #" << combination << " step " << k;
      if (torque_steps != nullptr && !step.command.wrench.template tail<3>().isZero(0)) ++*torque_steps;
      ++compared_steps;
    }
    ++combination;
  }
  EXPECT_EQ(compared_steps, 16 * 300);
}

TEST(TargetExport, N10FloatHeaderStepsBitIdenticalToModelFile) {
  using Spec = incontact::exported::skill_n10_float::Spec;
  static_assert(std::is_same_v<Spec, incontact::SkillSpec<float, 10, golden::kFixtureTMax, 3>>);
  expect_bit_identical<Spec>("skill_n10.model", "skill_n10_float.bin", incontact::exported::skill_n10_float::fill);
}

TEST(TargetExport, N15FloatHeaderStepsBitIdenticalToModelFile) {
  using Spec = incontact::exported::skill_n15_float::Spec;
  expect_bit_identical<Spec>("skill_n15.model", "skill_n15_float.bin", incontact::exported::skill_n15_float::fill);
}

TEST(TargetExport, N15DoubleHeaderStepsBitIdenticalToModelFile) {
  using Spec = incontact::exported::skill_n15_double::Spec;
  static_assert(std::is_same_v<typename Spec::Scalar, double>);
  expect_bit_identical<Spec>("skill_n15.model", "skill_n15_double.bin", incontact::exported::skill_n15_double::fill);
}

// A 6-axis wrench model (force and torque, F = 6): the torque rows of every force member
// are exported too, and the steps' feed-forward torques agree bit for bit (and are not zero
// in most steps, so they are compared, not only zeros).
template <class Spec>
void expect_six_axis_bit_identical(const char* bin_name, void (*fill)(incontact::PreparedModel<Spec>&)) {
  static_assert(Spec::N == 8 && Spec::TMax == golden::kFixtureTMax && Spec::ForceDim == 6);
  int torque_steps = 0;
  expect_bit_identical<Spec>("skill_n8f6.model", bin_name, fill, &torque_steps);
  // The paper-form half sends its feed-forward torque in most steps (the defaults too: measured
  // contact is off by default; these inputs carry no wrench).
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
