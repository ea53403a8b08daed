// `incontact SUBCOMMAND [options]`: the desktop CLI.
#include <cstdio>
#include <cstring>

#include "incontact/app/args.hpp"
#include "commands.inc"

namespace {

void print_overview(std::FILE* out) {
  std::fputs("usage: incontact SUBCOMMAND [options]   (incontact SUBCOMMAND --help)\n\nsubcommands:\n",
             out);
  for (const auto* const* c = kCommands; *c; ++c) {
    std::fprintf(out, "  %-12s %s\n", (*c)->name, (*c)->summary);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_overview(stderr);
    return incontact::app::kExitUsage;
  }
  if (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help")) {
    print_overview(stdout);
    return 0;
  }
  for (const auto* const* c = kCommands; *c; ++c) {
    if (!std::strcmp(argv[1], (*c)->name)) return (*c)->run(argc - 1, argv + 1);
  }
  std::fprintf(stderr, "incontact: unknown subcommand '%s'\n", argv[1]);
  print_overview(stderr);
  return incontact::app::kExitUsage;
}
