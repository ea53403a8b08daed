// The train driver's last step: a trained skill as a model file's text (docs/model-format.md).
// One Model instantiation per state count; they are compiled in their own units
// (train_model_file.cpp.in), next to the rest of the build rather than after it.
#pragma once

#include <string>

#include "incontact/host/train.hpp"

namespace incontact::host {

// States 1..kTrainMaxStates; false with a message.
bool model_file_text(int states, const learn::TrainedSkill<3, kTrainMaxStates>& skill, double period,
                     const learn::ControllerRanges& ranges, std::string& text, std::string& error);
bool model_file_text(int states, const learn::TrainedSkill<6, kTrainMaxStates>& skill, double period,
                     const learn::ControllerRanges& ranges, std::string& text, std::string& error);

}  // namespace incontact::host
