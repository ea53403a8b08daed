// The frame of a subcommand's file (port/app/cli, sim/cli: cmd_*.cpp): the names its code
// uses, and self(), the file's own Command, which the file defines after that Command.
#pragma once

#include "incontact/app/args.hpp"

namespace {

using incontact::app::Args;
using incontact::app::Command;
using incontact::app::usage_error;

const Command& self();

}  // namespace
