// libFuzzer target over the demonstration CSV reader (core/learn, demo_csv.hpp): arbitrary
// bytes must give either a clean error naming line and column or finite observations with
// unit quaternions; never a crash, an overflow or undefined behaviour.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "incontact/learn/demo_csv.hpp"

namespace {

using Set3 = incontact::learn::DemoSet<3, 2, 256>;
using Set6 = incontact::learn::DemoSet<6, 2, 256>;
Set3 set3;
Set6 set6;

template <class Set>
void check(Set& set, const char* data, std::size_t size) {
  using L = typename Set::Layout;
  set.count = 0;
  set.has_reference = false;
  incontact::learn::DemoDiagnostic diag;
  const auto e = incontact::learn::add_demo_csv(set, "fuzz.csv", data, size, incontact::learn::DemoReadOptions{}, diag);
  if (e != incontact::learn::DemoError::none) {
    if (diag.message[0] == '\0' || std::strncmp(diag.message, "fuzz.csv", 8) != 0) std::abort();
    if (std::memchr(diag.message, '\0', sizeof diag.message) == nullptr) std::abort();
    return;
  }
  if (set.count != 1 || set.length[0] < 2 || !(set.period[0] > 0)) std::abort();
  const auto* z = set.sequence(0);
  for (int t = 0; t < set.length[0]; ++t) {
    if (!z[t].allFinite()) std::abort();
    if (std::fabs(z[t].template segment<4>(L::orientation).norm() - 1) > 1e-9) std::abort();
    if (z[t].template segment<4>(L::orientation).dot(set.reference_orientation) < 0) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const char* text = reinterpret_cast<const char*>(data);
  check(set3, text, size);
  check(set6, text, size);
  return 0;
}
