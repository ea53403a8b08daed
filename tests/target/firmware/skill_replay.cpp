// On-target golden test of the skill: the exported model (incontact export, compiled into
// flash) drives a SkillController that replays the host's golden poses and wrenches and compares
// every SkillStep with the host's within Tolerance<Scalar> (golden_format.hpp; the wrench also
// within the host's allowance for it, wrench_allowance in golden_tool.cpp); the golden file
// streams in over semihosting one step at a time, so it costs no RAM.
//   skill_<cfg> GOLDEN.bin [fri=GOLDEN.fri] [max_instructions=N] [max_step_stack=BYTES]
// With fri=, the same inputs then go through the FRI codec and session on target
// (fri_golden.hpp): the target's encoded measurements must equal the host's bytes, and the
// decoded replies of its Session<SkillClient> must match the host's within tolerance.
// Prints PROOF lines (toolchain/target/proof_table.py) and exits non-zero on any mismatch or
// exceeded budget. Where the heap exists (Linux) every call into it during a step, after
// initialisation, fails the replay (platform.hpp, heap_calls). Built once per configuration by
// skill.cmake with INCONTACT_EXPORTED_HEADER and INCONTACT_EXPORTED_NAME
// (INCONTACT_ALLOCATE_IN_STEP: a step that allocates, to show that this is caught).
#include <cstdint>
#include <cstring>

#include "fri_golden.hpp"
#include "golden_format.hpp"
#include "incontact/skill_controller.hpp"
#include "platform.hpp"
#include "tiny_format.hpp"
#include INCONTACT_EXPORTED_HEADER

namespace t = incontact::target;
namespace golden = incontact::target_golden;
namespace exported = incontact::exported::INCONTACT_EXPORTED_NAME;

namespace {

using Spec = exported::Spec;
using Scalar = Spec::Scalar;
constexpr int kOutputs = golden::output_values<Spec>();
#define INCONTACT_STRINGIFY2(x) #x
#define INCONTACT_STRINGIFY(x) INCONTACT_STRINGIFY2(x)
constexpr const char* kConfig = INCONTACT_STRINGIFY(INCONTACT_EXPORTED_NAME);

incontact::SkillController<Spec> g_controller;  // the controller's whole memory (.bss)
using Client = incontact::port::SkillClient<incontact::SkillController<Spec>>;
const incontact::port::SessionConfig<Scalar> g_session_config{};
Client g_client(g_controller, g_session_config);
incontact::port::Session<Client> g_session(g_client, g_session_config);

// The measured unit: one control step, kept out of line so its stack is a node of its own in
// the -fcallgraph-info graph (toolchain/target/stack_report.py, root "control_step").
[[gnu::noinline]] incontact::SkillStep<Spec> control_step(const incontact::Pose<Scalar>& measured,
                                                         const incontact::Vec<Scalar, 6>& wrench) {
#ifdef INCONTACT_ALLOCATE_IN_STEP
  int* volatile scratch = new int(1);  // volatile: the compiler may not elide new/delete
  delete scratch;
#endif
  return g_controller.step(measured, wrench);
}

// Heap calls made by the code run since `before` (0 where the heap is not even linked).
std::uint64_t heap_calls_since(std::uint64_t before) { return t::heap_calls() - before; }

// Boot: the flash copy of the prepared model goes through the stack once, then lives in the
// controller only.
[[gnu::noinline]] void load_from_flash() {
  incontact::PreparedModel<Spec> prepared;
  exported::fill(prepared);
  g_controller.load_prepared(prepared);
}

unsigned long parse_unsigned(const char* s) {
  unsigned long v = 0;
  for (; *s >= '0' && *s <= '9'; ++s) v = v * 10 + static_cast<unsigned long>(*s - '0');
  return v;
}

bool read_exactly(int handle, void* buf, std::size_t bytes) {
  return t::read(handle, buf, bytes) == static_cast<long>(bytes);
}

int fail(const char* why) {
  t::Line().str(kConfig).str(": ").str(why).endl();
  return 2;
}

// The FRI phase: returns the number of mismatching datagrams, or -1 on a file error.
int replay_fri(const char* golden_path, const char* fri_path, std::uint64_t& instructions_max,
               std::uint64_t& heap_calls) {
  namespace fri = incontact::port::fri;
  const int poses = t::open_read(golden_path);
  const int file = t::open_read(fri_path);
  golden::Header h;
  golden::FriHeader fh;
  if (poses < 0 || file < 0 || !read_exactly(poses, &h, sizeof h) || !read_exactly(file, &fh, sizeof fh) ||
      std::memcmp(fh.magic, golden::kFriMagic, sizeof fh.magic) != 0 || fh.steps != h.steps ||
      fh.msr_bytes != fri::kMsrSize || fh.cmd_bytes != fri::kCmdSize) {
    return -1;
  }
  g_session.set_ready(true);
  int mismatches = 0;
  static std::uint8_t host_msr[fri::kMsrSize], own_msr[fri::kMsrSize];
  static std::uint8_t host_cmd[fri::kCmdSize], own_cmd[fri::kCmdSize];
  for (std::uint32_t k = 0; k < fh.steps; ++k) {
    Scalar in[golden::kInputValues];
    Scalar skip[kOutputs];
    Scalar skip_allowance[golden::kWrenchAllowanceValues];
    golden::WireAllowance allowance;
    std::uint32_t host_size = 0;
    if (!read_exactly(poses, in, sizeof in) || !read_exactly(poses, skip, sizeof skip) ||
        !read_exactly(poses, skip_allowance, sizeof skip_allowance) ||
        !read_exactly(file, host_msr, sizeof host_msr) || !read_exactly(file, &host_size, sizeof host_size) ||
        !read_exactly(file, host_cmd, sizeof host_cmd) || !read_exactly(file, &allowance, sizeof allowance)) {
      return -1;
    }
    const fri::MsrDatagram m = golden::fri_measurement(k, golden::unpack_pose(in), golden::unpack_wrench(in));
    const bool encoded = fri::encode(m, own_msr, sizeof own_msr) == sizeof own_msr &&
                         std::memcmp(own_msr, host_msr, sizeof own_msr) == 0;

    std::memset(own_cmd, 0, sizeof own_cmd);
    const std::uint64_t start = t::instructions();
    const std::uint64_t heap_before = t::heap_calls();
    const std::size_t size = g_session.step(host_msr, sizeof host_msr, golden::fri_time(k), own_cmd, sizeof own_cmd);
    heap_calls += heap_calls_since(heap_before);
    const std::uint64_t spent = t::instructions() - start;
    if (spent > instructions_max) instructions_max = spent;

    const char* field = "";
    int differences = 0;
    if (size != host_size) {
      field = "reply size";
      differences = 1;
    } else if (size > 0) {
      fri::CmdDatagram got, want;
      if (!fri::decode(own_cmd, size, got).ok() || !fri::decode(host_cmd, size, want).ok()) {
        field = "reply does not decode";
        differences = 1;
      } else {
        const float scale = static_cast<float>(g_controller.model().stiffness_max.maxCoeff());
        differences = golden::fri_reply_differences(got, want, scale, allowance, field);
      }
    }
    if (!encoded || differences > 0) {
      if (++mismatches <= 10) {
        t::Line().str("FRI MISMATCH datagram ").unum(k).str(encoded ? "" : " (measurement encoding differs)")
            .str(differences ? " reply: " : "").str(field).endl();
      }
    }
  }
  t::close(poses);
  t::close(file);
  return mismatches;
}

}  // namespace

int t::firmware_main() {
  const char* argv[6];
  const int argc = t::arguments(argv, 6);
  if (argc < 2) return fail("usage: skill GOLDEN.bin [max_instructions=N] [max_step_stack=BYTES]");
  unsigned long max_instructions = 0, max_step_stack = 0;
  const char* fri_path = nullptr;
  for (int i = 2; i < argc; ++i) {
    if (!std::strncmp(argv[i], "fri=", 4)) fri_path = argv[i] + 4;
    if (!std::strncmp(argv[i], "max_instructions=", 17)) max_instructions = parse_unsigned(argv[i] + 17);
    if (!std::strncmp(argv[i], "max_step_stack=", 15)) max_step_stack = parse_unsigned(argv[i] + 15);
  }

  const int file = t::open_read(argv[1]);
  if (file < 0) return fail("cannot open the golden file");
  golden::Header h;
  if (!read_exactly(file, &h, sizeof h) || std::memcmp(h.magic, golden::kMagic, sizeof h.magic) != 0) {
    return fail("not a golden file");
  }
  if (h.scalar_bytes != sizeof(Scalar) || h.states != Spec::N || h.force_dim != Spec::ForceDim ||
      h.input_values != golden::kInputValues || h.output_values != kOutputs) {
    return fail("golden file is for another configuration");
  }

  load_from_flash();
  const std::size_t boot_stack = t::stack_high_water();  // includes the flash copy's trip
  const std::uint64_t heap_at_boot = t::heap_calls();    // the C/C++ runtime's own, before any step
  const std::size_t depth_before_steps = t::repaint_stack();

  int mismatches = 0;
  double worst_relative = 0;  // max |got - expected| / max(|expected|, tiny), for the report
  const char* worst_value = "none";  // the output worst_relative comes from
  double wrench_worst_used = 0;  // max |got - expected| / allowed over the wrench values
  std::uint64_t instructions_total = 0, instructions_max = 0;
  std::uint64_t heap_calls = 0;  // during the steps (skill, then FRI cycles)
  for (std::uint32_t k = 0; k < h.steps; ++k) {
    Scalar in[golden::kInputValues];
    Scalar expected[kOutputs];
    Scalar allowance[golden::kWrenchAllowanceValues];
    if (!read_exactly(file, in, sizeof in) || !read_exactly(file, expected, sizeof expected) ||
        !read_exactly(file, allowance, sizeof allowance)) {
      return fail("golden file truncated");
    }
    const incontact::Pose<Scalar> pose = golden::unpack_pose(in);
    if (k == 0 && !g_controller.reset(pose)) return fail("reset refused the first golden pose");

    const std::uint64_t start = t::instructions();
    const std::uint64_t heap_before = t::heap_calls();
    const incontact::SkillStep<Spec> out = control_step(pose, golden::unpack_wrench(in));
    heap_calls += heap_calls_since(heap_before);
    const std::uint64_t spent = t::instructions() - start;
    instructions_total += spent;
    if (spent > instructions_max) instructions_max = spent;

    Scalar got[kOutputs];
    golden::pack(out, got);
    for (int v = 0; v < kOutputs; ++v) {
      const bool is_status = v == kOutputs - 1;
      const double magnitude = static_cast<double>(expected[v] < 0 ? -expected[v] : expected[v]);
      const double diff = static_cast<double>(got[v] > expected[v] ? got[v] - expected[v] : expected[v] - got[v]);
      const int wrench_axis = v - golden::kWrenchFirst;
      const Scalar extra = wrench_axis >= 0 && wrench_axis < golden::kWrenchAllowanceValues ? allowance[wrench_axis]
                                                                                          : Scalar(0);
      const Scalar scale = golden::output_scale(g_controller.model(), v);
      const bool ok = is_status ? got[v] == expected[v] : golden::within_tolerance(got[v], expected[v], scale, extra);
      const Scalar allowed = golden::allowed_deviation(expected[v], scale, extra);
      if (wrench_axis >= 0 && wrench_axis < golden::kWrenchAllowanceValues) {
        const double used = diff / static_cast<double>(allowed);
        if (used > wrench_worst_used) wrench_worst_used = used;
      }
      const double relative = diff / (magnitude > 1e-3 ? magnitude : 1e-3);
      if (relative > worst_relative) {
        worst_relative = relative;
        worst_value = golden::output_name(v);
      }
      if (!ok && ++mismatches <= 10) {
        t::Line().str("MISMATCH step ").unum(k).str(" value ").num(v).str(" (").str(golden::output_name(v))
            .str(") target ").sci(got[v], 9).str(" host ").sci(expected[v], 9).str(" bits ").bits(got[v])
            .str(" vs ").bits(expected[v]).endl();
      }
    }
  }
  t::close(file);
  const std::size_t step_stack = t::stack_high_water() - depth_before_steps;

  bool within_budget = true;
  if (max_instructions > 0 && t::instructions_available() && instructions_max > max_instructions) {
    t::Line().str("BUDGET instructions per step ").unum(instructions_max).str(" > ").unum(max_instructions).endl();
    within_budget = false;
  }
  if (max_step_stack > 0 && t::stack_size() > 0 && step_stack > max_step_stack) {
    t::Line().str("BUDGET painted step stack ").unum(step_stack).str(" > ").unum(max_step_stack).endl();
    within_budget = false;
  }

  int fri_mismatches = 0;
  std::uint64_t fri_instructions_max = 0;
  if (fri_path != nullptr) {
    fri_mismatches = replay_fri(argv[1], fri_path, fri_instructions_max, heap_calls);
    if (fri_mismatches < 0) return fail("cannot read the FRI golden file");
  }
  if (t::heap_counted() && heap_calls > 0) {
    t::Line().str("BUDGET heap calls during the steps ").unum(heap_calls).str(" > 0").endl();
    within_budget = false;
  }

  t::Line line;
  line.str("PROOF config=").str(kConfig).str(" steps=").unum(h.steps).str(" mismatches=").num(mismatches)
      .str(" worst_relative=").sci(worst_relative, 2).str(" worst_value=").str(worst_value)
      .str(" wrench_worst_of_allowed=").sci(wrench_worst_used, 2).str(" controller_bytes=").unum(sizeof(g_controller))
      .str(" prepared_model_bytes=").unum(sizeof(incontact::PreparedModel<Spec>));
  if (t::instructions_available()) {
    line.str(" instructions_mean=").unum(instructions_total / (h.steps ? h.steps : 1))
        .str(" instructions_max=").unum(instructions_max);
  }
  if (t::stack_size() > 0) {
    line.str(" step_stack_painted=").unum(step_stack).str(" boot_stack_high_water=").unum(boot_stack)
        .str(" stack_size=").unum(t::stack_size());
  }
  if (t::heap_counted()) line.str(" heap_calls_at_boot=").unum(heap_at_boot).str(" heap_calls_in_steps=").unum(heap_calls);
  if (fri_path != nullptr) {
    line.str(" fri_mismatches=").num(fri_mismatches);
    if (t::instructions_available()) line.str(" fri_cycle_instructions_max=").unum(fri_instructions_max);
  }
  line.endl();
  const bool pass = mismatches == 0 && fri_mismatches == 0 && within_budget;
  t::Line().str(kConfig).str(pass ? ": golden replay passed" : ": golden replay FAILED").endl();
  return pass ? 0 : 1;
}
