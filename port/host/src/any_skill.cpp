#include "incontact/host/any_skill.hpp"

#include "any_skill_factories.inc"  // generated: make_skill_F_N declarations and kFactories
#include "incontact/host/model_io.hpp"

namespace incontact::host {

std::unique_ptr<AnySkill> load_skill_text(const std::string& name, const std::string& text,
                                          const SkillOptions& options, std::string& error) {
  ModelShape shape;
  if (!read_model_shape(name, text, shape, error)) return nullptr;
  if (shape.states < 1 || shape.states > kMaxStates || (shape.force_dim != 3 && shape.force_dim != 6)) {
    error = name + ": model has " + std::to_string(shape.states) + " states and force dimension " +
            std::to_string(shape.force_dim) + "; this build supports 1.." + std::to_string(kMaxStates) +
            " states and force dimension 3 or 6";
    return nullptr;
  }
  if (shape.t_max > duration_capacity(static_cast<int>(shape.states))) {
    error = name + ": t_max " + std::to_string(shape.t_max) + " exceeds this build's duration capacity " +
            std::to_string(duration_capacity(static_cast<int>(shape.states))) + " for " +
            std::to_string(shape.states) + " states";
    return nullptr;
  }
  const SkillFactory make = kFactories[shape.force_dim == 3 ? 0 : 1][shape.states - 1];
  if (make == nullptr) {
    error = name + ": model has " + std::to_string(shape.states) + " states and force dimension " +
            std::to_string(shape.force_dim) + "; this build has skills for " + kBuiltShapes +
            " (INCONTACT_SKILL_STATES, INCONTACT_SKILL_FORCE_DIMS)";
    return nullptr;
  }
  return make(name, text, options, error);
}

std::unique_ptr<AnySkill> load_skill(const std::string& path, const SkillOptions& options, std::string& error) {
  std::string text;
  if (!read_text_file(path, text, error)) return nullptr;
  return load_skill_text(path, text, options, error);
}

}  // namespace incontact::host
