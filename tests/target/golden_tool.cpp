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
  for (int k = 0; k < kSteps; ++k) {
    for (int i = 0; i < golden::kInputValues; ++i) in[i] = static_cast<Scalar>(poses[k](i));
    const incontact::Pose<Scalar> pose = golden::unpack_pose(in);
    if (k == 0 && !controller->reset(pose)) return 1;
    golden::pack(controller->step(pose), expected);
    out.write(reinterpret_cast<const char*>(in), sizeof in);
    out.write(reinterpret_cast<const char*>(expected), sizeof expected);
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
  for (int k = 0; k < kSteps; ++k) {
    Scalar in[golden::kInputValues];
    for (int i = 0; i < golden::kInputValues; ++i) in[i] = static_cast<Scalar>(poses[k](i));
    const auto m = golden::fri_measurement(static_cast<std::uint32_t>(k), golden::unpack_pose(in));
    if (incontact::port::fri::encode(m, msr, sizeof msr) != sizeof msr) return 1;
    std::memset(cmd, 0, sizeof cmd);
    const std::uint32_t size = static_cast<std::uint32_t>(
        session->step(msr, sizeof msr, golden::fri_time(static_cast<std::uint32_t>(k)), cmd, sizeof cmd));
    out.write(reinterpret_cast<const char*>(msr), sizeof msr);
    out.write(reinterpret_cast<const char*>(&size), sizeof size);
    out.write(reinterpret_cast<const char*>(cmd), sizeof cmd);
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
