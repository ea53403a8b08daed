#!/usr/bin/env bash
# The main job, run by `toolchain/dev demo` after the golden build (CLI and ROOT are set).
set -euo pipefail
out="$ROOT/out/demo"
mkdir -p "$out"
echo "== replay: the fixture press skill over the fixture pose sequence"
"$CLI" replay --model "$ROOT/fixtures/models/synthetic_press.model" \
  --input "$ROOT/fixtures/poses/synthetic_press.csv" --out "$out/replay.csv"
# Every 10th step: time, belief, commanded z, feed-forward fz, stiffness kz, status.
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; n = 0; for (i = 1; i <= NF; ++i) if ($i ~ /^h_/) ++n;
                   printf "%6s  %-*s %9s %8s %7s %6s\n", "t [s]", 6 * n, "belief h_1..h_N", "z* [m]", "fz [N]", "kz", "status"; next }
          (NR - 2) % 10 == 0 { h = ""; for (i = 1; i <= n; ++i) h = h sprintf("%5.2f ", $(col["h_" i]));
                   printf "%6.2f  %s %9.4f %8.2f %7.0f %6d\n", $(col["t"]), h, $(col["z"]), $(col["fz"]), $(col["kz"]), $(col["status"]) }' \
  "$out/replay.csv"
echo "every step: $out/replay.csv"
