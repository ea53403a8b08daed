#!/usr/bin/env bash
# Regenerates the committed golden files from the golden build, printing each command before
# it runs. These are the commands of fixtures/README.md, fixtures/models/README.md,
# fixtures/golden/experiments/README.md and docs/porting.md ("The models are committed"); the
# golden tests (ctest -L golden) run the same ones and compare bytes with the committed files.
# Regenerate only when a behaviour change requires it, in a commit of its own that says why.
#
#   toolchain/golden.sh [synthetic|replay|models|experiments|target|all]...   (default: all)
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT"
B=build/golden
CLI=$B/bin/incontact

run() {
  printf '+'
  printf ' %q' "$@"
  printf '\n'
  "$@"
}

synthetic() {  # the hand-made press skill and its poses
  run "$B/tests/core/make_synthetic_fixture" fixtures/models/synthetic_press.model fixtures/poses/synthetic_press.csv
}

replay() {  # the core step replayed over those poses
  run "$CLI" replay --model fixtures/models/synthetic_press.model --input fixtures/poses/synthetic_press.csv \
    --out fixtures/golden/replay_synthetic_press.csv
}

models() {  # the skills trained from the fixture demonstrations
  run "$CLI" train --demos fixtures/demos/button --states 10 --out fixtures/models/button.model
  run "$CLI" train --demos fixtures/demos/handle --states 15 --out fixtures/models/handle.model
  run "$CLI" train --demos fixtures/demos/button --states 10 --covariance-prior 300 --covariance-prior-relative 1e-2 \
    --out fixtures/models/button_broad.model
}

experiments() {  # the paper's experiments: models, tables, traces, reports and figures
  local out
  out=$(mktemp -d)
  for s in button handle; do
    run "$CLI" experiment "$s" --out "$out/$s"
    run cp "$out/$s/$s.model" "$out/$s/table.csv" "$out/$s/REPORT.md" "$out/$s"/*.png fixtures/golden/experiments/$s/
  done
  run cp "$out/button/traces/3_default.csv" "$out/button/traces/3_paper.csv" "$out/button/traces/3_commanded.csv" \
    fixtures/golden/experiments/button/
  run cp "$out/handle/traces/handle_default.csv" "$out/handle/traces/handle_paper.csv" \
    "$out/handle/traces/handle_commanded.csv" fixtures/golden/experiments/handle/
  rm -rf "$out"
}

target() {  # the seeded random models the cross targets replay (and the 6-axis export test)
  run "$B/tests/target/target_golden" models fixtures/golden/target
}

run cmake --preset golden
run cmake --build --preset golden -j "${JOBS:-2}" --target incontact make_synthetic_fixture target_golden
[ $# -eq 0 ] && set -- all
for what in "$@"; do
  case "$what" in
    all) synthetic; replay; models; experiments; target ;;
    synthetic | replay | models | experiments | target) "$what" ;;
    *) echo "golden.sh: unknown set '$what' (synthetic|replay|models|experiments|target|all)" >&2; exit 2 ;;
  esac
done
echo "golden.sh: done; review with git diff --stat fixtures/"
