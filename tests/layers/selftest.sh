#!/usr/bin/env bash
# selftest.sh CHECK WORK: the layer check fails, naming the file and the rule, on a tree with
# violations planted (a port header including the simulator, an experiment source including
# sim/cli, a source in a folder of no rule), and passes on the same tree without them.
set -uo pipefail
check=$1 work=$2
rm -rf "$work"
mkdir -p "$work/port/include/incontact/port" "$work/sim/experiment/src" "$work/sim/cli" "$work/port/stray"
printf '#include "incontact/types.hpp"\n#include <vector>\n' >"$work/port/include/incontact/port/a.hpp"
printf '#include "incontact/port/a.hpp"\n' >"$work/sim/experiment/src/b.cpp"
: >"$work/sim/cli/args.hpp"
if ! out=$(bash "$check" "$work"); then echo "FAIL: a clean tree is refused:"; echo "$out"; exit 1; fi
printf '#include "incontact/sim/simulation.hpp"\n' >>"$work/port/include/incontact/port/a.hpp"
printf '#include "../../cli/args.hpp"\n#include "args.hpp"\n' >>"$work/sim/experiment/src/b.cpp"
: >"$work/port/stray/c.cpp"
out=$(bash "$check" "$work"); rc=$?
failures=0
want() { grep -qF -- "$1" <<<"$out" || { echo "FAIL: no report of: $1"; failures=$((failures + 1)); }; }
[ "$rc" -eq 1 ] || { echo "FAIL: exit $rc, want 1"; failures=$((failures + 1)); }
want 'port/include/incontact/port/a.hpp:3: includes "incontact/sim/simulation.hpp" (sim); port/include may include: core port'
want 'sim/experiment/src/b.cpp:3: includes "args.hpp", not a file of its own folder'
want 'sim/experiment/src/b.cpp:2: includes "../../cli/args.hpp", a path out of its own folder'
want 'port/stray/c.cpp: in no folder of the layer table'
want '4 layer violations'
echo "$out"
[ "$failures" -eq 0 ] && echo "selftest passed"
