// Zero heap in the learning code: reading demonstrations from buffers, training (both duration
// modes, contact EM), exporting and saving the model, counted by the interposer.
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "demo_text.hpp"
#include "heap_counter.hpp"
#include "incontact/learn/demo_csv.hpp"
#include "incontact/learn/hsmm_train.hpp"
#include "incontact/model_file.hpp"

namespace incontact::learn {
namespace {

using Set = DemoSet<6, 3, 300>;
using TrainerT = Trainer<6, 5, 256, 300, 3>;
using Skill = TrainedSkill<6, 5>;
using Spec = SkillSpec<double, 5, 256, 6>;

// The counter sees an allocation (so the zero below is a measurement).
TEST(TrainHeap, CounterCountsAnAllocation) {
  incontact::test::HeapScope scope;
  void* volatile p = std::malloc(64);
  std::free(p);
  EXPECT_GE(scope.allocations(), 1u);
}

TEST(TrainHeap, ReadTrainExportSaveAllocateNothing) {
  std::vector<std::string> texts;
  for (int d = 0; d < 3; ++d) texts.push_back(test::press_demo_csv(7 + d, 200 + 20 * d, true));
  auto set = std::make_unique<Set>();
  auto trainer = std::make_unique<TrainerT>();
  auto skill = std::make_unique<Skill>();
  auto model = std::make_unique<Model<Spec>>();
  std::vector<char> buffer(model_file_capacity<Spec>());
  SequenceList<Set::ObsDim, 3> seqs;
  TrainSummary em, counted;
  std::size_t size = 0;
  bool saved = false;
  DemoError read_errors[3] = {};
  {
    incontact::test::HeapScope scope;
    DemoDiagnostic diag;
    for (int d = 0; d < 3; ++d) {
      read_errors[d] = add_demo_csv(*set, "demo.csv", texts[d].data(), texts[d].size(), DemoReadOptions{}, diag);
    }
    sequences_of(*set, seqs);
    TrainOptions o;
    o.states = 5;
    em = trainer->train(seqs, o, *skill);
    o.durations = DurationMode::counted;
    counted = trainer->train(seqs, o, *skill);
    to_model<Spec>(*skill, set->period[0], ControllerRanges{}, *model);
    saved = save_model(*model, buffer.data(), buffer.size(), size);
    EXPECT_EQ(scope.allocations(), 0u);
  }
  for (DemoError e : read_errors) EXPECT_EQ(e, DemoError::none);
  EXPECT_TRUE(em.ok());
  EXPECT_TRUE(counted.ok());
  EXPECT_GT(em.iterations, 2);
  EXPECT_TRUE(saved);
  EXPECT_GT(size, 1000u);
}

}  // namespace
}  // namespace incontact::learn
