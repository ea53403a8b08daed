// libFuzzer: arbitrary bytes to the model file parser, prepare, and a few steps of the skill.
// Any crash, leak or UB fails; so does a command with a non-finite value from a model that
// loaded.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "incontact/model_file.hpp"
#include "incontact/skill_controller.hpp"

namespace {

template <class Spec>
void exercise(const char* text, std::size_t size) {
  using Scalar = typename Spec::Scalar;
  static incontact::Model<Spec> model;
  static incontact::SkillController<Spec> controller;
  incontact::ModelFileError err;
  if (!incontact::load_model(text, size, model, err)) {
    if (err.message[0] == '\0') std::abort();  // every refusal says why
    return;
  }
  if (!controller.load(model).ok()) std::abort();  // load_model validated it: prepare must agree
  incontact::Pose<Scalar> pose;
  pose.position = model.mean.col(0).template head<3>();
  pose.orientation = model.mean.col(0).template segment<4>(Spec::Layout::orientation).normalized();
  if (!controller.reset(pose)) return;
  for (int k = 0; k < 8; ++k) {
    const incontact::SkillStep<Spec> s = controller.step(pose);
    if (!incontact::all_finite(s.command) || !incontact::all_finite(s.belief)) std::abort();
    pose.position = s.command.pose.position;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const char* text = reinterpret_cast<const char*>(data);
  incontact::ModelShape shape;
  incontact::ModelFileError err;
  if (!incontact::peek_model_shape(text, size, shape, err)) return 0;
  if (shape.states == 2 && shape.force_dim == 3) exercise<incontact::SkillSpec<double, 2, 64, 3>>(text, size);
  if (shape.states == 2 && shape.force_dim == 6) exercise<incontact::SkillSpec<float, 2, 64, 6>>(text, size);
  if (shape.states == 3 && shape.force_dim == 3) exercise<incontact::SkillSpec<float, 3, 64, 3>>(text, size);
  return 0;
}
