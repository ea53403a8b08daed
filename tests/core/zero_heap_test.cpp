// Zero heap over model load, prepare, reset and 10,000 steps (counting interposer).
#include <gtest/gtest.h>

#include <cstdlib>

#include "heap_counter.hpp"
#include "incontact/model_file.hpp"
#include "incontact/skill_controller.hpp"
#include "random_model.hpp"

namespace incontact {
namespace {

template <class Spec>
void no_allocation_in_the_skill() {
  using Scalar = typename Spec::Scalar;
  static char text[model_file_capacity<Spec>()];
  std::size_t size = 0;
  Random rng(1);
  {
    const Model<Spec> m = test::random_model<Spec>(rng, Spec::TMax);
    ASSERT_TRUE(save_model(m, text, sizeof text, size));
  }
  static Model<Spec> model;
  static SkillController<Spec> controller;
  std::vector<Pose<Scalar>> poses;
  ModelFileError err;
  ASSERT_TRUE(load_model(text, size, model, err)) << err.message;
  for (const auto& z : test::random_poses<Spec>(rng, model, 10000)) {
    Pose<Scalar> p;
    p.position = z.template head<3>();
    p.orientation = z.template tail<4>().normalized();
    poses.push_back(p);
  }
  Scalar checksum = 0;
  test::HeapScope heap;
  ASSERT_TRUE(load_model(text, size, model, err)) << err.message;
  ASSERT_TRUE(controller.load(model).ok());
  ASSERT_TRUE(controller.reset(poses[0]));
  for (const auto& p : poses) checksum += controller.step(p).command.stiffness(2);
  EXPECT_EQ(heap.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(checksum));
}

TEST(ZeroHeap, SkillDoubleN10) { no_allocation_in_the_skill<SkillSpec<double, 10, 108>>(); }
TEST(ZeroHeap, SkillFloatN15Wrench) { no_allocation_in_the_skill<SkillSpec<float, 15, 108, 6>>(); }

TEST(ZeroHeap, TheCounterSeesAnAllocation) {
  void* (*volatile allocate)(std::size_t) = std::malloc;  // volatile: not elided
  test::HeapScope heap;
  void* p = allocate(64);
  std::free(p);
  EXPECT_EQ(heap.allocations(), 1u);
}

}  // namespace
}  // namespace incontact
