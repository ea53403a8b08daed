// Host generator for the on-target golden tests:
//   target_golden models DIR           the fixture models skill_n10.model, skill_n15.model
//                                      and the 6-axis skill_n8f6.model (committed in
//                                      fixtures/golden/target/)
//   target_golden replay MODEL SCALAR OUT.bin
//                                      the golden pose sequence and this build's Commands
//   target_golden fri MODEL SCALAR OUT.fri
//                                      the same poses as FRI measurement datagrams and the
//                                      replies of this build's Session<SkillClient>
// toolchain/target/make-golden.sh runs the replays (and incontact export) for the firmware.
#include <array>
#include <cmath>
#include <cstdio>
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

// The pose sequence: the states' pose marginals visited in order (random_poses), plus one
// non-unit quaternion and one pose a metre away, so the bad-measurement and lost-track paths
// are replayed too.
template <int N, int F>
std::vector<incontact::Vec<double, incontact::kPoseDim>> golden_poses(const std::string& text) {
  using Spec = SkillSpec<double, N, golden::kFixtureTMax, F>;
  auto model = std::make_unique<incontact::Model<Spec>>();
  incontact::ModelFileError err;
  if (!incontact::load_model(text.data(), text.size(), *model, err)) return {};
  incontact::Random rng(kPoseSeed);
  auto poses = incontact::test::random_poses<Spec>(rng, *model, kSteps);
  for (auto& p : poses) p.template tail<4>().normalize();
  poses[kSteps / 2](3) *= 1.5;
  poses[2 * kSteps / 3](0) += 1.0;
  return poses;
}

// How far the wrench may move on a target because the values it is computed from may (docs/
// porting.md, Golden tests). Libm's exp and log differ by a few ULP between targets, so the
// belief h and with it the stiffness k and q* agree only within Tolerance; the wrench adds
// terms of those. Per axis a, first order in each:
//   f* = sum_i h_i F_i (eq. 11, F_i the state's regression at the step's input): the belief's
//        tolerance (rel h_i + abs) times |F_i,a|, and q*'s (rel + abs per component) through
//        the states' force gains on the orientation;
//   the injected damping 2 zeta sqrt(m) (sqrt(k_max) - sqrt(k)) v: sqrt(k) moves by
//        sqrt(k + dk) - sqrt(k) where k moves by dk = rel k_max + abs (the stiffness's own).
// Computed in long double from the host's step; `input` is the regression's input [x; q or
// q*], `velocity` the damping's v (nullptr before a previous measurement exists).
template <class Spec>
std::array<typename Spec::Scalar, golden::kWrenchAllowanceValues> wrench_allowance(
    const incontact::SkillController<Spec>& controller, const incontact::SkillStep<Spec>& step,
    const incontact::Vec<typename Spec::Scalar, incontact::kPoseDim>& input,
    const incontact::Vec<typename Spec::Scalar, 3>* velocity) {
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
  // The step's own regression inputs with zero measured wrench (the replay carries none).
  incontact::Vec<Scalar, F> g;
  for (int a = 0; a < F; ++a) g(a) = incontact::touch_function(model.touch_scale(a), Scalar(0));
  incontact::Mat<Scalar, F, N> pushed;
  for (int i = 0; i < N; ++i) pushed.col(i) = model.touch_expectation.col(i).cwiseProduct(g);
  const auto distances = incontact::pose_likelihood(model, input).mahalanobis_squared;
  std::array<Real, F> bound{};
  for (int i = 0; i < N; ++i) {
    incontact::Vec<Scalar, N> one_hot = incontact::Vec<Scalar, N>::Zero();
    one_hot(i) = Scalar(1);
    const auto state = incontact::regress(model, one_hot, input, options.conditioning,
                                          static_cast<Scalar>(options.conditioning_radius), distances,
                                          options.mask_pushed_axes ? &pushed : nullptr);
    const Real h = step.belief(i);
    for (int a = 0; a < F; ++a) {
      Real gain_row = 0;  // sum_c |d f_a / d q_c| of state i
      for (int c = 0; c < 4; ++c) {
        gain_row += std::fabs(static_cast<Real>(options.conditioning == incontact::Conditioning::separate
                                                    ? model.gain_force_orientation[i](a, c)
                                                    : model.joint_gain_force[i](a, 3 + c)));
      }
      const Real gate = options.measured_contact ? static_cast<Real>(g(a)) : Real(1);
      bound[a] += gate * ((rel * h + abs) * std::fabs(static_cast<Real>(state.force(a))) + h * gain_row * (rel + abs));
    }
  }
  if (velocity != nullptr && options.contact_damping_mass > 0) {
    for (int a = 0; a < 3 && a < F; ++a) {
      const Real k = step.command.stiffness(a);
      const Real dk = rel * static_cast<Real>(model.stiffness_max(a)) + abs;
      const Real d_sqrt_k = std::sqrt(k + dk) - std::sqrt(k);
      bound[a] += 2 * static_cast<Real>(model.damping(a)) * std::sqrt(static_cast<Real>(options.contact_damping_mass)) *
                  d_sqrt_k * std::fabs(static_cast<Real>((*velocity)(a)));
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
                                                               const incontact::Pose<Scalar>& pose) {
    incontact::Vec<Scalar, incontact::kPoseDim> input;
    input << pose.position,
        controller.options().regression_orientation == incontact::RegressionOrientation::commanded
            ? commanded_q
            : incontact::on_hemisphere<Scalar>(pose.orientation.normalized(), controller.model().hemisphere);
    const incontact::Vec<Scalar, 3> velocity = (pose.position - previous_x) / controller.model().period;
    const auto a = wrench_allowance(controller, step, input, has_previous ? &velocity : nullptr);
    if (!(step.status & (incontact::step_status::lost_track | incontact::step_status::bad_measurement))) {
      previous_x = pose.position;
      has_previous = true;
    }
    commanded_q = step.command.pose.orientation;
    return a;
  }
};

template <typename Scalar, int N, int F>
int replay(const std::string& model_path, const std::string& out_path) {
  using Spec = SkillSpec<Scalar, N, golden::kFixtureTMax, F>;
  const std::string text = read_file(model_path);
  auto model = std::make_unique<incontact::Model<Spec>>();
  incontact::ModelFileError err;
  if (!incontact::load_model(text.data(), text.size(), *model, err)) {
    std::fprintf(stderr, "%s: %s\n", model_path.c_str(), err.message);
    return 1;
  }
  auto controller = std::make_unique<incontact::SkillController<Spec>>();
  if (!controller->load(*model).ok()) return 1;
  const auto poses = golden_poses<N, F>(text);
  if (static_cast<int>(poses.size()) != kSteps) return 1;

  golden::Header h{};
  std::memcpy(h.magic, golden::kMagic, sizeof h.magic);
  h.scalar_bytes = sizeof(Scalar);
  h.states = N;
  h.force_dim = Spec::ForceDim;
  h.steps = kSteps;
  h.input_values = golden::kInputValues;
  h.output_values = golden::output_values<Spec>();
  std::ofstream out(out_path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(&h), sizeof h);

  Scalar in[golden::kInputValues];
  Scalar expected[golden::output_values<Spec>()];
  StepInputs<Scalar> inputs;
  for (int k = 0; k < kSteps; ++k) {
    for (int i = 0; i < golden::kInputValues; ++i) in[i] = static_cast<Scalar>(poses[k](i));
    const incontact::Pose<Scalar> pose = golden::unpack_pose(in);
    if (k == 0) {
      if (!controller->reset(pose)) return 1;
      inputs.seed(*controller, pose);
    }
    const incontact::SkillStep<Spec> step = controller->step(pose);
    golden::pack(step, expected);
    const auto allowance = inputs.allowance(*controller, step, pose);
    out.write(reinterpret_cast<const char*>(in), sizeof in);
    out.write(reinterpret_cast<const char*>(expected), sizeof expected);
    out.write(reinterpret_cast<const char*>(allowance.data()), sizeof(Scalar) * allowance.size());
  }
  out.close();
  if (!out) return 1;
  std::printf("wrote %s (%s, %d states, %d steps)\n", out_path.c_str(), sizeof(Scalar) == 4 ? "float" : "double",
              N, kSteps);
  return 0;
}

template <typename Scalar, int N, int F>
int fri_replay(const std::string& model_path, const std::string& out_path) {
  using Spec = SkillSpec<Scalar, N, golden::kFixtureTMax, F>;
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
  const auto poses = golden_poses<N, F>(text);

  golden::FriHeader h{};
  std::memcpy(h.magic, golden::kFriMagic, sizeof h.magic);
  h.steps = kSteps;
  h.msr_bytes = incontact::port::fri::kMsrSize;
  h.cmd_bytes = incontact::port::fri::kCmdSize;
  std::ofstream out(out_path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(&h), sizeof h);
  std::uint8_t msr[incontact::port::fri::kMsrSize];
  std::uint8_t cmd[incontact::port::fri::kCmdSize];
  StepInputs<Scalar> inputs;
  for (int k = 0; k < kSteps; ++k) {
    Scalar in[golden::kInputValues];
    for (int i = 0; i < golden::kInputValues; ++i) in[i] = static_cast<Scalar>(poses[k](i));
    const incontact::Pose<Scalar> pose = golden::unpack_pose(in);
    const auto m = golden::fri_measurement(static_cast<std::uint32_t>(k), pose);
    if (incontact::port::fri::encode(m, msr, sizeof msr) != sizeof msr) return 1;
    std::memset(cmd, 0, sizeof cmd);
    const bool seeds = session->needs_seed();
    const std::uint32_t commanded_before = session->counters().cycles_commanded;
    const std::uint32_t size = static_cast<std::uint32_t>(
        session->step(msr, sizeof msr, golden::fri_time(static_cast<std::uint32_t>(k)), cmd, sizeof cmd));
    golden::WireAllowance wire{0.0f, 0.0f};
    if (session->counters().cycles_commanded != commanded_before) {  // the skill stepped
      if (seeds) inputs.seed(*controller, pose);
      const auto allowance = inputs.allowance(*controller, client.last_step(), pose);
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
  std::printf("wrote %s (%d datagrams, %u commanded)\n", out_path.c_str(), kSteps,
              session->counters().cycles_commanded);
  return 0;
}

template <typename Scalar, int N, int F>
int replay_shape(const std::string& model, const std::string& out, bool fri) {
  return fri ? fri_replay<Scalar, N, F>(model, out) : replay<Scalar, N, F>(model, out);
}

template <typename Scalar>
int replay_states(long states, long force_dim, const std::string& model, const std::string& out, bool fri) {
  if (states == 10 && force_dim == 3) return replay_shape<Scalar, 10, 3>(model, out, fri);
  if (states == 15 && force_dim == 3) return replay_shape<Scalar, 15, 3>(model, out, fri);
  if (states == 8 && force_dim == 6) return replay_shape<Scalar, 8, 6>(model, out, fri);
  std::fprintf(stderr, "fixture models have 10 or 15 states (3 force axes) or 8 (6), not %ld (%ld)\n", states,
               force_dim);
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
  if (argc == 5 && (!std::strcmp(argv[1], "replay") || !std::strcmp(argv[1], "fri"))) {
    const bool fri = !std::strcmp(argv[1], "fri");
    const std::string text = read_file(argv[2]);
    const long states = header_value(text, "states"), force_dim = header_value(text, "force_dim");
    if (!std::strcmp(argv[3], "float")) return replay_states<float>(states, force_dim, argv[2], argv[4], fri);
    if (!std::strcmp(argv[3], "double")) return replay_states<double>(states, force_dim, argv[2], argv[4], fri);
  }
  std::fprintf(stderr, "usage: target_golden models DIR | replay|fri MODEL float|double OUT\n");
  return 2;
}
