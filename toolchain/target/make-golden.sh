#!/usr/bin/env bash
# Writes what the on-target golden tests compile and compare against, from a host build:
# the exported headers (incontact export), the golden replays (host Commands per step) and
# the FRI datagram replays (host Session replies) of the committed fixture models in
# fixtures/golden/target/ (n8f6: the 6-axis wrench model, host only: export_test.cpp), and the
# button model the board firmware runs in closed loop (skill_button_<scalar>.hpp, with the
# model file it came from: fri_board.cpp, board-remote.sh).
#   make-golden.sh TARGET_GOLDEN INCONTACT_CLI MODELS_DIR OUT_DIR [BUTTON_MODEL]
# Then configure a cross preset with -DINCONTACT_TARGET_GOLDEN_DIR=OUT_DIR (40-cross.sh does).
# The models themselves: `TARGET_GOLDEN models MODELS_DIR` (only to change the fixtures).
set -euo pipefail
[ $# -eq 4 ] || [ $# -eq 5 ] || { sed -n '2,9p' "$0" >&2; exit 2; }
tool=$1 cli=$2 models=$(cd "$3" && pwd) out=$4 button=${5:-}
mkdir -p "$out"
out=$(cd "$out" && pwd)
for cfg in n10_float n15_float n15_double n8f6_float n8f6_double; do
  states=${cfg%%_*} scalar=${cfg#*_}
  "$tool" replay "$models/skill_$states.model" "$scalar" "$out/skill_$cfg.bin" >/dev/null
  "$tool" fri "$models/skill_$states.model" "$scalar" "$out/skill_$cfg.fri" >/dev/null
  "$cli" export --model "$models/skill_$states.model" --scalar "$scalar" --name "skill_$cfg" \
    --out "$out/skill_$cfg.hpp" >/dev/null
done
if [ -n "$button" ]; then
  cp "$button" "$out/skill_button.model"
  for scalar in float double; do
    "$cli" export --model "$button" --scalar "$scalar" --name "skill_button_$scalar" --out "$out/skill_button_$scalar.hpp" >/dev/null
  done
fi
echo "make-golden.sh: $(ls "$out" | wc -l) files in $out"
