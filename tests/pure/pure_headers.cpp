// Every header-only part that runs on a controller board or trains offline, instantiated in
// one translation unit compiled with -fno-exceptions -fno-rtti (CMakeLists.txt here): core
// (the skill step and everything it calls, model check, preparation, model file), core/learn
// (the trainer and its stages, demonstration parsing, to_model), port (codec use, wire map,
// limits, session, skill client, skill rate, remote loop). check_symbols.sh then requires the
// object to define and reference no heap, exception or RTTI symbol, and to hold the
// instantiations below.
#include "incontact/learn/contact_em.hpp"
#include "incontact/learn/demo_csv.hpp"
#include "incontact/learn/duration_fit.hpp"
#include "incontact/learn/hsmm_train.hpp"
#include "incontact/learn/velocity_filter.hpp"
#include "incontact/model_file.hpp"
#include "incontact/port/limits.hpp"
#include "incontact/port/remote_loop.hpp"
#include "incontact/port/session.hpp"
#include "incontact/port/skill_client.hpp"
#include "incontact/port/skill_rate.hpp"
#include "incontact/port/wire_map.hpp"
#include "incontact/skill_controller.hpp"

namespace incontact::pure {
using Float10 = SkillSpec<float, 10, 100, 3>;   // the paper's button, float (Cortex-M4F)
using Double15 = SkillSpec<double, 15, 200, 6>;  // the handle with a 6-axis wrench, double
using Client10 = port::SkillClient<SkillController<Float10>>;
using Rated10 = port::SkillRate<Client10>;
using Client15 = port::SkillClient<SkillController<Double15>>;
using Rated15 = port::SkillRate<Client15>;
using Trainer3 = learn::Trainer<3, 10, 100, 400, 4>;
using Trainer6 = learn::Trainer<6, 15, 100, 400, 4>;
}  // namespace incontact::pure

// Class templates: every member function.
template class incontact::SkillController<incontact::pure::Float10>;
template class incontact::SkillController<incontact::pure::Double15>;
template class incontact::ForwardFilter<incontact::pure::Float10>;
template class incontact::ForwardFilter<incontact::pure::Double15>;
template class incontact::port::Limits<float>;
template class incontact::port::Limits<double>;
template class incontact::port::SkillClient<incontact::SkillController<incontact::pure::Float10>>;
template class incontact::port::SkillClient<incontact::SkillController<incontact::pure::Double15>>;
template class incontact::port::SkillRate<incontact::pure::Client10>;
template class incontact::port::SkillRate<incontact::pure::Client15>;
template class incontact::port::Session<incontact::pure::Rated10>;
template class incontact::port::Session<incontact::pure::Rated15>;
template class incontact::port::Session<incontact::pure::Client10>;
template class incontact::learn::Trainer<3, 10, 100, 400, 4>;
template class incontact::learn::Trainer<6, 15, 100, 400, 4>;
template class incontact::learn::PoseDifferenceFilter<double>;

// Function templates, through functions with external linkage (their objects passed in: a
// function-local static would bring a guard).
namespace incontact::pure {

template <class Spec>
bool model_round_trip(const char* text, std::size_t size, Model<Spec>& model, PreparedModel<Spec>& prepared,
                      char* buffer, std::size_t capacity) {
  ModelFileError error;
  ModelShape shape;
  std::size_t written = 0;
  return peek_model_shape(text, size, shape, error) && load_model(text, size, model, error) &&
         check_model(model).ok() && prepare(model, prepared).ok() && save_model(model, buffer, capacity, written);
}

bool model_files(const char* text, std::size_t size, Model<Float10>& a, PreparedModel<Float10>& pa,
                 Model<Double15>& b, PreparedModel<Double15>& pb, char* buffer, std::size_t capacity) {
  return model_round_trip(text, size, a, pa, buffer, capacity) && model_round_trip(text, size, b, pb, buffer, capacity);
}

bool training(const char* name, const char* csv, std::size_t size, learn::DemoSet<3, 4, 400>& demos,
              Trainer3& trainer, Trainer3::Sequences& sequences, learn::TrainedSkill<3, 10>& skill,
              Model<Float10>& model) {
  learn::DemoDiagnostic diagnostic;
  if (learn::add_demo_csv(demos, name, csv, size, learn::DemoReadOptions{}, diagnostic) != learn::DemoError::none) {
    return false;
  }
  if (learn::check_demo_lengths(demos, 10, 2, diagnostic) != learn::DemoError::none) return false;
  learn::sequences_of(demos, sequences);
  if (!trainer.train(sequences, learn::TrainOptions{}, skill).ok()) return false;
  return learn::to_model(skill, demos.period[0], learn::ControllerRanges{}, model);
}

port::ReceiveStatus remote_cycles(port::Transport& transport, port::Session<Rated10>& a, port::Session<Rated15>& b,
                                  port::KrcPeer& peer, port::CycleBuffers& buffers, double (*clock)()) {
  const port::ReceiveStatus first = port::remote_cycle(transport, a, peer, buffers, clock);
  return first == port::ReceiveStatus::datagram ? port::remote_cycle(transport, b, peer, buffers, clock) : first;
}

ImpedanceCommand<float> wire_back(const port::fri::CommandData& c, const port::Mat3<float>& r) {
  return port::command_from_wire<float>(c, r);
}

}  // namespace incontact::pure
