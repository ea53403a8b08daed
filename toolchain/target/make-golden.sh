#!/usr/bin/env bash
# Writes what the on-target golden tests compile and compare against, from a host build:
# the exported headers (incontact export), the golden replays (host Commands per step) and
# the FRI datagram replays (host Session replies)
#   - of the committed fixture models in fixtures/golden/target/ (random poses, a synthetic press;
#     n8f6: the 6-axis wrench model, host only: export_test.cpp);
#   - of the golden experiments' skills (EXPERIMENTS_DIR, fixtures/golden/experiments) on
#     their recorded reproductions, the measured pose and wrench through contact: the button
#     press (button/3_default.csv, N = 10; also the model the board firmware runs in closed
#     loop: fri_board.cpp, board-remote.sh) and the handle pull (handle/handle_default.csv,
#     N = 15).
#   make-golden.sh TARGET_GOLDEN INCONTACT_CLI MODELS_DIR OUT_DIR [EXPERIMENTS_DIR]
# Then configure a cross preset with -DINCONTACT_TARGET_GOLDEN_DIR=OUT_DIR (40-cross.sh does).
# The models themselves: `TARGET_GOLDEN models MODELS_DIR` (only to change the fixtures).
set -euo pipefail
[ $# -eq 4 ] || [ $# -eq 5 ] || { sed -n '2,14p' "$0" >&2; exit 2; }
tool=$1 cli=$2 models=$(cd "$3" && pwd) out=$4 experiments=${5:-}
mkdir -p "$out"
out=$(cd "$out" && pwd)
for cfg in n10_float n15_float n15_double n8f6_float n8f6_double; do
  states=${cfg%%_*} scalar=${cfg#*_}
  "$tool" replay "$models/skill_$states.model" "$scalar" "$out/skill_$cfg.bin" >/dev/null
  "$tool" fri "$models/skill_$states.model" "$scalar" "$out/skill_$cfg.fri" >/dev/null
  "$cli" export --model "$models/skill_$states.model" --scalar "$scalar" --name "skill_$cfg" \
    --out "$out/skill_$cfg.hpp" >/dev/null
done
if [ -n "$experiments" ]; then
  for skill in button:button/button.model:button/3_default.csv handle:handle/handle.model:handle/handle_default.csv; do
    IFS=: read -r name model trace <<<"$skill"
    cp "$experiments/$model" "$out/skill_$name.model"
    for scalar in float double; do
      "$tool" replay "$experiments/$model" "$scalar" "$out/skill_${name}_$scalar.bin" "$experiments/$trace" >/dev/null
      "$tool" fri "$experiments/$model" "$scalar" "$out/skill_${name}_$scalar.fri" "$experiments/$trace" >/dev/null
      "$cli" export --model "$experiments/$model" --scalar "$scalar" --name "skill_${name}_$scalar" \
        --out "$out/skill_${name}_$scalar.hpp" >/dev/null
    done
  done
fi
echo "make-golden.sh: $(ls "$out" | wc -l) files in $out"
