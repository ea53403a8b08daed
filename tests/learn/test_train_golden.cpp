// Determinism: reading and training the same demonstrations twice gives bit-identical model
// files (golden preset: -ffp-contract=off, no vectorisation), in both duration modes.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "demo_text.hpp"
#include "incontact/learn/demo_csv.hpp"
#include "incontact/learn/hsmm_train.hpp"
#include "incontact/model_file.hpp"
#include "incontact/prepared_model.hpp"

namespace incontact::learn {
namespace {

constexpr int kStates = 6;
using Set = DemoSet<3, 4, 400>;
using TrainerT = Trainer<3, 8, 256, 400, 4>;
using Skill = TrainedSkill<3, 8>;
using Spec = SkillSpec<double, kStates, 256, 3>;

std::string train_to_file(DurationMode mode) {
  auto set = std::make_unique<Set>();
  for (int d = 0; d < 4; ++d) {
    const std::string text = test::press_demo_csv(100 + d, 250 + 30 * d);
    DemoDiagnostic diag;
    EXPECT_EQ(add_demo_csv(*set, "demo.csv", text.data(), text.size(), DemoReadOptions{}, diag), DemoError::none)
        << diag.message;
  }
  SequenceList<Set::ObsDim, 4> seqs;
  sequences_of(*set, seqs);
  auto trainer = std::make_unique<TrainerT>();
  auto skill = std::make_unique<Skill>();
  TrainOptions o;
  o.states = kStates;
  o.durations = mode;
  const TrainSummary s = trainer->train(seqs, o, *skill);
  EXPECT_TRUE(s.ok()) << to_string(s.error);
  auto model = std::make_unique<Model<Spec>>();
  EXPECT_TRUE((to_model<Spec>(*skill, set->period[0], ControllerRanges{}, *model)));
  const ModelCheck check = check_model(*model);
  EXPECT_TRUE(check.ok()) << to_string(check.error) << " " << check.index;
  std::vector<char> buffer(model_file_capacity<Spec>());
  std::size_t size = 0;
  EXPECT_TRUE(save_model(*model, buffer.data(), buffer.size(), size));
  // The file loads back into the same model.
  auto loaded = std::make_unique<Model<Spec>>();
  ModelFileError err;
  EXPECT_TRUE(load_model(buffer.data(), size, *loaded, err)) << err.message;
  EXPECT_EQ(loaded->duration_mean, model->duration_mean);
  // The press axis (z) is in contact in the states of the press, x never.
  EXPECT_FALSE(skill->contact_fit[2].no_contact);
  EXPECT_NEAR(skill->contact[2].mean, 15.0, 0.3);
  EXPECT_LT(skill->contact[0].phi, 1e-3);
  EXPECT_LT(model->contact_probability.row(0).maxCoeff(), 1e-3);
  EXPECT_GT(model->contact_probability.row(2).maxCoeff(), 0.99);
  EXPECT_LT(model->contact_probability.row(2).minCoeff(), 0.01);
  return std::string(buffer.data(), size);
}

TEST(TrainGolden, TrainingTwiceGivesBitIdenticalModelFiles) {
  for (DurationMode mode : {DurationMode::em, DurationMode::counted}) {
    const std::string a = train_to_file(mode);
    const std::string b = train_to_file(mode);
    ASSERT_GT(a.size(), 1000u);
    EXPECT_TRUE(a == b) << "mode " << static_cast<int>(mode);
  }
}

}  // namespace
}  // namespace incontact::learn
