#!/usr/bin/env bash
# The main job, run by `toolchain/dev demo` after the demo preset's build (CLI and ROOT are set):
# the paper's button experiment end to end from the committed demonstrations
# (fixtures/demos/button): train, reproduce under conditions 1, 2, 3, 4a, 4b in the simulator
# (closed loop, lockstep), tables, REPORT.md and plots (docs/experiments.md).
set -euo pipefail
out="$ROOT/out/demo"
mkdir -p "$out"
cd "$ROOT"
echo "== button experiment (D = 4 demonstrations, N = 10 states)"
"$CLI" experiment button --demos "$ROOT/fixtures/demos/button" --out "$out/button" \
  --plots "$ROOT/toolchain/report/plots.py"
echo
echo "report: $out/button/REPORT.md (figures fig*.png next to it)"
