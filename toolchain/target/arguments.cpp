// The command line (semihosting SYS_GET_CMDLINE on the boards) split into words.
#include "platform.hpp"

namespace incontact::target {

int arguments(const char** argv, int max) {
  static char line[512];
  const int length = command_line(line, static_cast<int>(sizeof line));
  if (length < 0) return 0;
  int argc = 0;
  char* p = line;
  char* const end = line + length;
  while (p < end && argc < max) {
    while (p < end && *p == ' ') *p++ = '\0';
    if (p >= end) break;
    argv[argc++] = p;
    while (p < end && *p != ' ') ++p;
  }
  if (p < end) *p = '\0';
  return argc;
}

}  // namespace incontact::target
