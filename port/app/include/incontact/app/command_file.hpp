// The names a subcommand's file (port/app/cli, sim/cli: cmd_*.cpp) uses; the file declares its
// Command first and defines self() as it: `const Command& self() { return incontact_cmd_X; }`.
#pragma once

#include "incontact/app/args.hpp"

namespace {

using incontact::app::Args;
using incontact::app::Command;
using incontact::app::usage_error;

}  // namespace
