// Host generator for the on-target golden tests:
//   target_golden models DIR           the fixture models skill_n10.model, skill_n15.model
//                                      and the 6-axis skill_n8f6.model (committed in
//                                      fixtures/golden/target/)
//   target_golden replay MODEL SCALAR OUT.bin [TRACE.csv]
//                                      the golden inputs and this build's Commands: the
//                                      fixture's random poses (a synthetic press in the
//                                      middle third: fixture_samples), or with TRACE
//                                      the measured pose and wrench of a recorded
//                                      reproduction (incontact experiment's traces: contact)
//   target_golden fri MODEL SCALAR OUT.fri [TRACE.csv]
//                                      the same inputs as FRI measurement datagrams and the
//                                      replies of this build's Session<SkillClient>
// toolchain/target/make-golden.sh runs the replays (and incontact export) for the firmware.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "fri_golden.hpp"
#include "golden_format.hpp"
#include "incontact/model_file.hpp"
#include "random_model.hpp"
#include "incontact/random.hpp"

namespace {

using incontact::SkillSpec;
namespace golden = incontact::target_golden;

constexpr int kSteps = 300;
constexpr std::uint64_t kModelSeed = 20261213;
constexpr std::uint64_t kPoseSeed = 7;
// The duration capacity of a trace's model on the host (any t_max up to it; the loops stop at
// each state's support, so the capacity does not change the step).
constexpr int kTraceCapacity = 256;

using Pose7 = incontact::Vec<double, incontact::kPoseDim>;
using Wrench6 = incontact::Vec<double, 6>;

// One step's input: the measured pose [x; q] and wrench [f; t] (base frame, tool on the
// environment).
struct Sample {
  Pose7 pose;
  Wrench6 wrench;
};

template <int N, int F = 3>
bool write_model(const std::string& path, std::uint64_t seed) {
  using Spec = SkillSpec<double, N, golden::kFixtureTMax, F>;
  incontact::Random rng(seed);
  const auto model = std::make_unique<incontact::Model<Spec>>(
      incontact::test::random_model<Spec>(rng, golden::kFixtureTMax));
  std::vector<char> text(incontact::model_file_capacity<Spec>());
  std::size_t size = 0;
  if (!incontact::save_model(*model, text.data(), text.size(), size)) return false;
  std::ofstream(path, std::ios::binary).write(text.data(), static_cast<std::streamsize>(size));
  std::printf("wrote %s (%d states, %d force axes, t_max %d)\n", path.c_str(), N, F, golden::kFixtureTMax);
  return true;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The fixture's inputs: the states' pose marginals visited in order (random_poses), plus one
// non-unit quaternion and one pose a metre away, so the bad-measurement and lost-track paths
// are replayed too. The wrench: none in the first and last thirds; in the middle third a
// press (up to 30 N along -z, with a few N across and a small torque), so the contact paths run
// while every state of the random model is reachable (the worst case of the step's cost).
template <int N, int F, int TMax>
std::vector<Sample> fixture_samples(const std::string& text) {
  using Spec = SkillSpec<double, N, TMax, F>;
  auto model = std::make_unique<incontact::Model<Spec>>();
  incontact::ModelFileError err;
  if (!incontact::load_model(text.data(), text.size(), *model, err)) return {};
  incontact::Random rng(kPoseSeed);
  auto poses = incontact::test::random_poses<Spec>(rng, *model, kSteps);
  for (auto& p : poses) p.template tail<4>().normalize();
  poses[kSteps / 2](3) *= 1.5;
  poses[2 * kSteps / 3](0) += 1.0;
  std::vector<Sample> samples;
  for (int k = 0; k < kSteps; ++k) {
    Wrench6 w = Wrench6::Zero();
    if (k >= kSteps / 3 && k < 2 * kSteps / 3) {
      const double phase = 3.0 * (k - kSteps / 3) / kSteps;  // 0..1 over the third
      const double press = std::sin(3.141592653589793 * phase);
      w << 3.0 * std::sin(0.7 * k), 2.0 * std::cos(0.5 * k), -30.0 * press, 0.2 * press, -0.1 * press, 0.05 * press;
    }
    samples.push_back({poses[k], w});
  }
  return samples;
}

// A recorded reproduction's inputs: per row of an `incontact experiment` trace (docs/
// experiments.md, the traces' columns) the measured x y z qw qx qy qz and fx fy fz tx ty tz.
// Empty, with the reason printed, when a column is missing or a value does not parse.
std::vector<Sample> trace_samples(const std::string& path) {
  static const char* const kColumns[13] = {"x", "y", "z", "qw", "qx", "qy", "qz",
                                           "fx", "fy", "fz", "tx", "ty", "tz"};
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) {
    std::fprintf(stderr, "%s: cannot read the trace\n", path.c_str());
    return {};
  }
  std::vector<std::string> header;
  std::stringstream names(line);
  for (std::string cell; std::getline(names, cell, ',');) header.push_back(cell);
  int column[13];
  for (int c = 0; c < 13; ++c) {
    column[c] = -1;
    for (std::size_t h = 0; h < header.size(); ++h) {
      if (header[h] == kColumns[c]) column[c] = static_cast<int>(h);
    }
    if (column[c] < 0) {
      std::fprintf(stderr, "%s:1: no column '%s'\n", path.c_str(), kColumns[c]);
      return {};
    }
  }
  std::vector<Sample> samples;
  for (int row = 2; std::getline(in, line); ++row) {
    std::vector<double> values;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) {
      char* end = nullptr;
      values.push_back(std::strtod(cell.c_str(), &end));
      if (end == cell.c_str() || *end != '\0' || !std::isfinite(values.back())) values.back() = std::nan("");
    }
    Sample s;
    for (int c = 0; c < 13; ++c) {
      const double v = column[c] < static_cast<int>(values.size()) ? values[column[c]] : std::nan("");
      if (!std::isfinite(v)) {
        std::fprintf(stderr, "%s:%d: column '%s': not a finite number\n", path.c_str(), row, kColumns[c]);
        return {};
      }
      (c < 7 ? s.pose(c) : s.wrench(c - 7)) = v;
    }
    samples.push_back(s);
  }
  if (samples.empty()) std::fprintf(stderr, "%s: no rows\n", path.c_str());
  return samples;
}

// How far the wrench may move on a target because the values it is computed from may (docs/
// porting.md, Golden tests). Libm's exp and log differ by a few ULP between targets, so the
// belief h and with it the stiffness k and q* agree only within Tolerance; the wrench adds
// terms of those. Per axis a, first order in each:
//   f* = sum_i h_i F_i (eq. 11, F_i the state's regression at the step's input): the belief's
//        tolerance (rel h_i + abs) times |F_i,a|, and q*'s (rel + abs per component) through
//        the states' force gains on the orientation;
//   the injected damping 2 zeta sqrt(m) (sqrt(k_max) - sqrt(k)) (v - g xdot*): sqrt(k) moves
//        by sqrt(k + dk) - sqrt(k) where k moves by dk = rel k_max + abs (the stiffness's
//        own), and xdot* = sum_i h_i V_i as f* does (V_i the state's velocity regression).
// Computed in long double from the host's step; `input` is the regression's input [x; q or
// q*], `wrench` the measured one, `velocity` the damping's v (nullptr before a previous
// measurement exists).
template <class Spec>
std::array<typename Spec::Scalar, golden::kWrenchAllowanceValues> wrench_allowance(
    const incontact::SkillController<Spec>& controller, const incontact::SkillStep<Spec>& step,
    const incontact::Vec<typename Spec::Scalar, incontact::kPoseDim>& input,
    const incontact::Vec<typename Spec::Scalar, 6>& wrench, const incontact::Vec<typename Spec::Scalar, 3>* velocity) {
  using Scalar = typename Spec::Scalar;
  using Real = long double;
  constexpr int N = Spec::N;
  constexpr int F = Spec::ForceDim;
  const Real rel = golden::Tolerance<Scalar>::relative, abs = golden::Tolerance<Scalar>::absolute;
  const auto& model = controller.model();
  const incontact::SkillOptions& options = controller.options();
  std::array<Scalar, golden::kWrenchAllowanceValues> allowance{};
  if (step.status & (incontact::step_status::lost_track | incontact::step_status::bad_measurement)) {
    return allowance;  // a hold commands no wrench
  }
  // The step's own measured contact and regression inputs (SkillController::step).
  incontact::Vec<Scalar, F> g = incontact::Vec<Scalar, F>::Ones();
  if (incontact::reads_wrench(options)) {
    for (int a = 0; a < F; ++a) g(a) = incontact::touch_function(model.touch_scale(a), std::fabs(wrench(a)));
  }
  incontact::Mat<Scalar, F, N> pushed;
  for (int i = 0; i < N; ++i) pushed.col(i) = model.touch_expectation.col(i).cwiseProduct(g);
  const auto distances = incontact::pose_likelihood(model, input).mahalanobis_squared;
  const bool separate = options.conditioning == incontact::Conditioning::separate;
  std::array<Real, F> bound{};
  std::array<Real, 3> velocity_bound{};  // of the regressed velocity xdot*
  incontact::Vec<Scalar, 3> regressed_velocity = incontact::Vec<Scalar, 3>::Zero();
  for (int i = 0; i < N; ++i) {
    incontact::Vec<Scalar, N> one_hot = incontact::Vec<Scalar, N>::Zero();
    one_hot(i) = Scalar(1);
    const auto state = incontact::regress(model, one_hot, input, options.conditioning,
                                          static_cast<Scalar>(options.conditioning_radius), distances,
                                          options.mask_pushed_axes ? &pushed : nullptr,
                                          static_cast<Scalar>(options.force_gain));
    const Real h = step.belief(i);
    regressed_velocity += step.belief(i) * state.velocity;
    for (int a = 0; a < F; ++a) {
      Real gain_row = 0;  // sum_c |d f_a / d q_c| of state i
      for (int c = 0; c < 4; ++c) {
        gain_row += std::fabs(static_cast<Real>(separate ? model.gain_force_orientation[i](a, c)
                                                         : model.joint_gain_force[i](a, 3 + c)));
      }
      const Real gate = options.measured_contact ? static_cast<Real>(g(a)) : Real(1);
      bound[a] += gate * ((rel * h + abs) * std::fabs(static_cast<Real>(state.force(a))) + h * gain_row * (rel + abs));
    }
    for (int a = 0; a < 3; ++a) {
      Real gain_row = 0;  // sum_c |d xdot_a / d q_c| of state i (none when conditioned apart)
      for (int c = 0; c < 4 && !separate; ++c) gain_row += std::fabs(static_cast<Real>(model.joint_gain_velocity[i](a, 3 + c)));
      velocity_bound[a] += (rel * h + abs) * std::fabs(static_cast<Real>(state.velocity(a))) + h * gain_row * (rel + abs);
    }
  }
  if (velocity != nullptr && options.contact_damping_mass > 0) {
    for (int a = 0; a < 3 && a < F; ++a) {
      const Real k = step.command.stiffness(a);
      const Real dk = rel * static_cast<Real>(model.stiffness_max(a)) + abs;
      const Real d_sqrt_k = std::sqrt(k + dk) - std::sqrt(k);
      const Real damping = 2 * static_cast<Real>(model.damping(a)) * std::sqrt(static_cast<Real>(options.contact_damping_mass));
      const Real reference = options.damp_relative_to_regression ? static_cast<Real>(g(a) * regressed_velocity(a)) : 0;
      const Real reference_bound = options.damp_relative_to_regression ? static_cast<Real>(g(a)) * velocity_bound[a] : 0;
      const Real lost = std::sqrt(static_cast<Real>(model.stiffness_max(a))) - std::sqrt(k);
      bound[a] += damping * (d_sqrt_k * std::fabs(static_cast<Real>((*velocity)(a)) - reference) +
                             std::fabs(lost) * reference_bound);
    }
  }
  for (int a = 0; a < F; ++a) allowance[a] = static_cast<Scalar>(bound[a]);
  return allowance;
}

// What the controller kept from earlier steps that the allowance needs (SkillController::step
// keeps the same): q* before the step and the last measured position a step used.
template <typename Scalar>
struct StepInputs {
  incontact::Quat<Scalar> commanded_q = incontact::Quat<Scalar>(1, 0, 0, 0);
  incontact::Vec<Scalar, 3> previous_x = incontact::Vec<Scalar, 3>::Zero();
  bool has_previous = false;

  template <class Spec>
  void seed(const incontact::SkillController<Spec>& controller, const incontact::Pose<Scalar>& pose) {
    commanded_q = incontact::on_hemisphere<Scalar>(pose.orientation.normalized(), controller.model().hemisphere);
    has_previous = false;
  }

  // The allowance of the step just taken from `pose`; then the step's own state is kept.
  template <class Spec>
  std::array<Scalar, golden::kWrenchAllowanceValues> allowance(const incontact::SkillController<Spec>& controller,
                                                               const incontact::SkillStep<Spec>& step,
                                                               const incontact::Pose<Scalar>& pose,
                                                               const incontact::Vec<Scalar, 6>& wrench) {
    incontact::Vec<Scalar, incontact::kPoseDim> input;
    input << pose.position,
        controller.options().regression_orientation == incontact::RegressionOrientation::commanded
            ? commanded_q
            : incontact::on_hemisphere<Scalar>(pose.orientation.normalized(), controller.model().hemisphere);
    const incontact::Vec<Scalar, 3> velocity = (pose.position - previous_x) / controller.model().period;
    const auto a = wrench_allowance(controller, step, input, wrench, has_previous ? &velocity : nullptr);
    if (!(step.status & (incontact::step_status::lost_track | incontact::step_status::bad_measurement))) {
      previous_x = pose.position;
      has_previous = true;
    }
    commanded_q = step.command.pose.orientation;
    return a;
  }
};

// The inputs of the golden file: the fixture's, or the trace's when one is given.
template <int N, int F, int TMax>
std::vector<Sample> golden_samples(const std::string& text, const std::string& trace) {
  return trace.empty() ? fixture_samples<N, F, TMax>(text) : trace_samples(trace);
}

template <typename Scalar>
void unpack_sample(const Sample& sample, Scalar* in) {
  for (int i = 0; i < incontact::kPoseDim; ++i) in[i] = static_cast<Scalar>(sample.pose(i));
  for (int i = 0; i < 6; ++i) in[incontact::kPoseDim + i] = static_cast<Scalar>(sample.wrench(i));
}

template <typename Scalar, int N, int F, int TMax>
int replay(const std::string& model_path, const std::string& out_path, const std::string& trace) {
  using Spec = SkillSpec<Scalar, N, TMax, F>;
  const std::string text = read_file(model_path);
  auto model = std::make_unique<incontact::Model<Spec>>();
  incontact::ModelFileError err;
  if (!incontact::load_model(text.data(), text.size(), *model, err)) {
    std::fprintf(stderr, "%s: %s\n", model_path.c_str(), err.message);
    return 1;
  }
  auto controller = std::make_unique<incontact::SkillController<Spec>>();
  if (!controller->load(*model).ok()) return 1;
  const std::vector<Sample> samples = golden_samples<N, F, TMax>(text, trace);
  if (samples.empty()) return 1;
  const int steps = static_cast<int>(samples.size());

  golden::Header h{};
  std::memcpy(h.magic, golden::kMagic, sizeof h.magic);
  h.scalar_bytes = sizeof(Scalar);
  h.states = N;
  h.force_dim = Spec::ForceDim;
  h.steps = static_cast<std::uint32_t>(steps);
  h.input_values = golden::kInputValues;
  h.output_values = golden::output_values<Spec>();
  std::ofstream out(out_path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(&h), sizeof h);

  Scalar in[golden::kInputValues];
  Scalar expected[golden::output_values<Spec>()];
  StepInputs<Scalar> inputs;
  int contact_steps = 0;  // steps with a measured force beyond the free-space spread
  for (int k = 0; k < steps; ++k) {
    unpack_sample(samples[k], in);
    const incontact::Pose<Scalar> pose = golden::unpack_pose(in);
    const incontact::Vec<Scalar, 6> wrench = golden::unpack_wrench(in);
    if (k == 0) {
      if (!controller->reset(pose)) return 1;
      inputs.seed(*controller, pose);
    }
    const incontact::SkillStep<Spec> step = controller->step(pose, wrench);
    golden::pack(step, expected);
    const auto allowance = inputs.allowance(*controller, step, pose, wrench);
    bool touching = false;
    for (int a = 0; a < F; ++a) {
      touching |= incontact::touch_function(controller->model().touch_scale(a), std::fabs(wrench(a))) > Scalar(0);
    }
    contact_steps += touching ? 1 : 0;
    out.write(reinterpret_cast<const char*>(in), sizeof in);
    out.write(reinterpret_cast<const char*>(expected), sizeof expected);
    out.write(reinterpret_cast<const char*>(allowance.data()), sizeof(Scalar) * allowance.size());
  }
  out.close();
  if (!out) return 1;
  std::printf("wrote %s (%s, %d states, %d steps, %d in contact)\n", out_path.c_str(),
              sizeof(Scalar) == 4 ? "float" : "double", N, steps, contact_steps);
  return 0;
}

template <typename Scalar, int N, int F, int TMax>
int fri_replay(const std::string& model_path, const std::string& out_path, const std::string& trace) {
  using Spec = SkillSpec<Scalar, N, TMax, F>;
  const std::string text = read_file(model_path);
  auto model = std::make_unique<incontact::Model<Spec>>();
  incontact::ModelFileError err;
  if (!incontact::load_model(text.data(), text.size(), *model, err)) return 1;
  auto controller = std::make_unique<incontact::SkillController<Spec>>();
  if (!controller->load(*model).ok()) return 1;
  using Client = incontact::port::SkillClient<incontact::SkillController<Spec>>;
  const incontact::port::SessionConfig<Scalar> config{};
  Client client(*controller, config);
  auto session = std::make_unique<incontact::port::Session<Client>>(client, config);
  session->set_ready(true);
  const std::vector<Sample> samples = golden_samples<N, F, TMax>(text, trace);
  if (samples.empty()) return 1;
  const int steps = static_cast<int>(samples.size());

  golden::FriHeader h{};
  std::memcpy(h.magic, golden::kFriMagic, sizeof h.magic);
  h.steps = static_cast<std::uint32_t>(steps);
  h.msr_bytes = incontact::port::fri::kMsrSize;
  h.cmd_bytes = incontact::port::fri::kCmdSize;
  std::ofstream out(out_path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(&h), sizeof h);
  std::uint8_t msr[incontact::port::fri::kMsrSize];
  std::uint8_t cmd[incontact::port::fri::kCmdSize];
  StepInputs<Scalar> inputs;
  for (int k = 0; k < steps; ++k) {
    Scalar in[golden::kInputValues];
    unpack_sample(samples[k], in);
    const incontact::Pose<Scalar> pose = golden::unpack_pose(in);
    const auto m = golden::fri_measurement(static_cast<std::uint32_t>(k), pose, golden::unpack_wrench(in));
    if (incontact::port::fri::encode(m, msr, sizeof msr) != sizeof msr) return 1;
    std::memset(cmd, 0, sizeof cmd);
    const bool seeds = session->needs_seed();
    const std::uint32_t commanded_before = session->counters().cycles_commanded;
    const std::uint32_t size = static_cast<std::uint32_t>(
        session->step(msr, sizeof msr, golden::fri_time(static_cast<std::uint32_t>(k)), cmd, sizeof cmd));
    golden::WireAllowance wire{0.0f, 0.0f};
    if (session->counters().cycles_commanded != commanded_before) {  // the skill stepped
      if (seeds) inputs.seed(*controller, pose);
      // The wrench the session decoded from the wire (what the skill stepped on).
      const incontact::Vec<Scalar, 6> wrench = incontact::port::wrench_from_est_ext_tcp_ft<Scalar>(
          m.data.est_ext_tcp_ft, incontact::port::rotation_of<Scalar>(m.data.msr_cart_pos));
      const auto allowance = inputs.allowance(*controller, client.last_step(), pose, wrench);
      for (int a = 0; a < 3; ++a) wire.force += static_cast<float>(allowance[a]);
      for (int a = 3; a < 6; ++a) wire.torque += static_cast<float>(allowance[a]);
    }
    out.write(reinterpret_cast<const char*>(msr), sizeof msr);
    out.write(reinterpret_cast<const char*>(&size), sizeof size);
    out.write(reinterpret_cast<const char*>(cmd), sizeof cmd);
    out.write(reinterpret_cast<const char*>(&wire), sizeof wire);
  }
  out.close();
  if (!out) return 1;
  std::printf("wrote %s (%d datagrams, %u commanded)\n", out_path.c_str(), steps,
              session->counters().cycles_commanded);
  return 0;
}

template <typename Scalar, int N, int F, int TMax>
int replay_shape(const std::string& model, const std::string& out, bool fri, const std::string& trace) {
  return fri ? fri_replay<Scalar, N, F, TMax>(model, out, trace) : replay<Scalar, N, F, TMax>(model, out, trace);
}

// The fixture models' shapes (t_max kFixtureTMax); a trace's model: 10 or 15 states, 3 force
// axes, t_max up to kTraceCapacity.
template <typename Scalar>
int replay_states(long states, long force_dim, long t_max, const std::string& model, const std::string& out, bool fri,
                  const std::string& trace) {
  if (!trace.empty()) {
    if (t_max >= 1 && t_max <= kTraceCapacity && force_dim == 3) {
      if (states == 10) return replay_shape<Scalar, 10, 3, kTraceCapacity>(model, out, fri, trace);
      if (states == 15) return replay_shape<Scalar, 15, 3, kTraceCapacity>(model, out, fri, trace);
    }
    std::fprintf(stderr, "%s: a trace's model has 10 or 15 states, 3 force axes and t_max 1..%d, not %ld, %ld, %ld\n",
                 model.c_str(), kTraceCapacity, states, force_dim, t_max);
    return 1;
  }
  if (t_max == golden::kFixtureTMax) {
    if (states == 10 && force_dim == 3) return replay_shape<Scalar, 10, 3, golden::kFixtureTMax>(model, out, fri, trace);
    if (states == 15 && force_dim == 3) return replay_shape<Scalar, 15, 3, golden::kFixtureTMax>(model, out, fri, trace);
    if (states == 8 && force_dim == 6) return replay_shape<Scalar, 8, 6, golden::kFixtureTMax>(model, out, fri, trace);
  }
  std::fprintf(stderr, "%s: fixture models have 10 or 15 states (3 force axes) or 8 (6) and t_max %d, not %ld (%ld), %ld\n",
               model.c_str(), golden::kFixtureTMax, states, force_dim, t_max);
  return 1;
}

// The value of the model file's header line "KEY value" (docs/model-format.md), -1 if none.
long header_value(const std::string& text, const std::string& key) {
  const std::size_t at = text.find("\n" + key + " ");
  return at == std::string::npos ? -1 : std::strtol(text.c_str() + at + key.size() + 2, nullptr, 10);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && !std::strcmp(argv[1], "models")) {
    const std::string dir = argv[2];
    return write_model<10>(dir + "/skill_n10.model", kModelSeed) &&
                   write_model<15>(dir + "/skill_n15.model", kModelSeed + 1) &&
                   write_model<8, 6>(dir + "/skill_n8f6.model", kModelSeed + 2)
               ? 0
               : 1;
  }
  if ((argc == 5 || argc == 6) && (!std::strcmp(argv[1], "replay") || !std::strcmp(argv[1], "fri"))) {
    const bool fri = !std::strcmp(argv[1], "fri");
    const std::string text = read_file(argv[2]);
    const long states = header_value(text, "states"), force_dim = header_value(text, "force_dim");
    const long t_max = header_value(text, "t_max");
    const std::string trace = argc == 6 ? argv[5] : "";
    if (!std::strcmp(argv[3], "float")) return replay_states<float>(states, force_dim, t_max, argv[2], argv[4], fri, trace);
    if (!std::strcmp(argv[3], "double")) {
      return replay_states<double>(states, force_dim, t_max, argv[2], argv[4], fri, trace);
    }
  }
  std::fprintf(stderr, "usage: target_golden models DIR | replay|fri MODEL float|double OUT [TRACE.csv]\n");
  return 2;
}
