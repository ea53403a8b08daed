// printf into a std::string, for the simulator's and the simulated KRC's one-line messages.
#pragma once

#include <cstdarg>
#include <cstdio>
#include <string>

namespace incontact::sim {

__attribute__((format(printf, 1, 2))) inline std::string text(const char* f, ...) {
  char buf[256];
  va_list args;
  va_start(args, f);
  std::vsnprintf(buf, sizeof buf, f, args);
  va_end(args);
  return buf;
}

}  // namespace incontact::sim
