// `incontact train`'s last step: a trained skill into a model file (docs/model-format.md). One
// Model instantiation per state count; they are compiled in their own units
// (train_model_file.cpp.in), next to the rest of the build rather than after it.
#pragma once

#include <string>

#include "incontact/learn/hsmm_train.hpp"

namespace incontact::cli {

inline constexpr int kTrainMaxStates = 20;
inline constexpr int kTrainMaxDuration = 12000;  // t_max capacity: eq. 3 with gamma <= 2, 6000 samples

// States 1..kTrainMaxStates; false with a message on stderr.
bool write_trained_model(int states, const learn::TrainedSkill<3, kTrainMaxStates>& skill, double period,
                         const learn::ControllerRanges& ranges, const std::string& out);
bool write_trained_model(int states, const learn::TrainedSkill<6, kTrainMaxStates>& skill, double period,
                         const learn::ControllerRanges& ranges, const std::string& out);

}  // namespace incontact::cli
