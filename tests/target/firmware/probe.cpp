// Toolchain probe: proves the startup code, the FPU, semihosting (console, exit code, files)
// and the fault paths on each board, with core's fixed-size Eigen math. The skill firmware
// (skill_replay.cpp) builds on the same platform.
//   probe                 run every check, exit 0
//   probe exit N          exit with N (semihosting SYS_EXIT_EXTENDED carries any code)
//   probe fault|assert|overflow   take that failure path (must exit non-zero and say why)
//   probe copy IN OUT     copy host file IN to OUT over semihosting and check the bytes
#include <Eigen/Cholesky>
#include <cstdint>
#include <cstring>

#include "incontact/contact.hpp"
#include "incontact/types.hpp"
#include "platform.hpp"
#include "tiny_format.hpp"

namespace t = incontact::target;

namespace {

int g_initialised = 42;  // .data, copied from flash
int g_zeroed;            // .bss
struct Constructed {
  int value;
  Constructed() : value(g_initialised + 1) {}
};
Constructed g_constructed;  // static constructor: __libc_init_array

int failures = 0;
void check(bool ok, const char* what) {
  t::Line line;
  line.str(ok ? "ok   " : "FAIL ").str(what).endl();
  if (!ok) ++failures;
}

int parse_int(const char* s) {
  int v = 0;
  for (; *s >= '0' && *s <= '9'; ++s) v = v * 10 + (*s - '0');
  return v;
}

// A symmetric positive definite matrix from a fixed recipe, solved column by column (a matrix
// right-hand side would link Eigen's malloc fallback, docs/porting.md).
template <typename Scalar, int D>
Scalar llt_residual() {
  using M = incontact::Mat<Scalar, D, D>;
  using V = incontact::Vec<Scalar, D>;
  M a;
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j)
      a(i, j) = Scalar(1) / Scalar(1 + i + j) + (i == j ? Scalar(D) : Scalar(0));
  V b;
  for (int i = 0; i < D; ++i) b(i) = Scalar(i % 3) - Scalar(1);
  const Eigen::LLT<M> llt(a);
  const V x = llt.solve(b);
  return (a * x - b).norm() / b.norm();
}

int copy_file(const char* in, const char* out) {
  static unsigned char buffer[4096];
  const int src = t::open_read(in);
  if (src < 0) return 3;
  const long n = t::read(src, buffer, sizeof buffer);
  t::close(src);
  if (n <= 0) return 4;
  const int dst = t::open_write(out);
  if (dst < 0 || !t::write_file(dst, buffer, static_cast<std::size_t>(n))) return 5;
  t::close(dst);
  static unsigned char again[4096];
  const int back = t::open_read(out);
  const long m = t::read(back, again, sizeof again);
  t::close(back);
  t::Line line;
  line.str("copied ").num(n).str(" bytes, read back ").num(m).endl();
  return (m == n && std::memcmp(buffer, again, static_cast<std::size_t>(n)) == 0) ? 0 : 6;
}

#ifdef INCONTACT_TARGET_BAREMETAL
[[gnu::noinline]] int overflow_stack(int seed) {
  volatile unsigned char big[64 * 1024];  // more than the whole stack
  for (unsigned i = 0; i < sizeof big; i += 256) big[i] = static_cast<unsigned char>(seed + i);
  return big[seed & 0xFF];
}
#endif

}  // namespace

int t::firmware_main() {
  const char* argv[8];
  const int argc = t::arguments(argv, 8);
  if (argc >= 3 && !std::strcmp(argv[1], "exit")) return parse_int(argv[2]);
  if (argc >= 4 && !std::strcmp(argv[1], "copy")) return copy_file(argv[2], argv[3]);
#ifdef INCONTACT_TARGET_BAREMETAL
  if (argc >= 2 && !std::strcmp(argv[1], "assert")) {
    volatile int zero = 0;  // what assert() calls; the firmware is built with NDEBUG
    if (zero == 0) __assert_func("probe.cpp", __LINE__, "firmware_main", "zero != 0");
  }
  if (argc >= 2 && !std::strcmp(argv[1], "fault")) {
    volatile int zero = 0;
    return 10 / zero;  // DIV_0_TRP is set: UsageFault
  }
  if (argc >= 2 && !std::strcmp(argv[1], "overflow")) return overflow_stack(argc);
#endif

  check(argc >= 1, "command line received");
  check(g_initialised == 42 && g_zeroed == 0, ".data copied and .bss zeroed");
  check(g_constructed.value == 43, "static constructors ran");
  const float rf = llt_residual<float, 20>();
  const double rd = llt_residual<double, 20>();
  t::Line().str("LLT 20x20 relative residual float ").sci(rf).str(" double ").sci(rd).endl();
  check(rf < 1e-6f && rd < 1e-14, "fixed-size LLT solve residual (float and double)");

  // P(C|F) in float against the same formula in double (eq. 18): libm on the target agrees.
  incontact::ContactMixture<float> mf{0.3f, 0.8f, 5.0f, 1.5f};
  incontact::ContactMixture<double> md{0.3, 0.8, 5.0, 1.5};
  double worst = 0;
  for (int i = 0; i <= 40; ++i) {
    const double f = 0.25 * i;
    const double d = static_cast<double>(mf.contact_probability(static_cast<float>(f))) -
                     md.contact_probability(f);
    worst = d < 0 ? (-d > worst ? -d : worst) : (d > worst ? d : worst);
  }
  t::Line().str("contact probability float vs double, worst |diff| ").sci(worst).endl();
  check(worst < 1e-6, "contact probability float agrees with double to 1e-6");

  if (t::instructions_available()) {
    const std::uint64_t start = t::instructions();
    volatile float sink = 0.0f;
    for (int i = 0; i < 1000; ++i) sink = sink + 1.0f;
    t::Line().str("PROOF probe_loop_instructions=").unum(t::instructions() - start).endl();
  }
  t::Line().str("stack high water ").unum(t::stack_high_water()).str(" of ").unum(t::stack_size())
      .endl();
  t::Line().str(failures == 0 ? "probe: all checks passed" : "probe: FAILED").endl();
  return failures == 0 ? 0 : 1;
}
