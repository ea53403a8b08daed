#!/usr/bin/env bash
# Writes what the on-target golden tests compile and compare against, from a host build:
# the exported headers (incontact export), the golden replays (host Commands per step) and
# the FRI datagram replays (host Session replies) of the committed fixture models in
# fixtures/golden/target/ (n8f6: the 6-axis wrench model, host only: export_test.cpp).
#   make-golden.sh TARGET_GOLDEN INCONTACT_CLI MODELS_DIR OUT_DIR
# Then configure a cross preset with -DINCONTACT_TARGET_GOLDEN_DIR=OUT_DIR (40-cross.sh does).
# The models themselves: `TARGET_GOLDEN models MODELS_DIR` (only to change the fixtures).
set -euo pipefail
[ $# -eq 4 ] || { sed -n '2,7p' "$0" >&2; exit 2; }
tool=$1 cli=$2 models=$(cd "$3" && pwd) out=$4
mkdir -p "$out"
out=$(cd "$out" && pwd)
for cfg in n10_float n15_float n15_double n8f6_float n8f6_double; do
  states=${cfg%%_*} scalar=${cfg#*_}
  "$tool" replay "$models/skill_$states.model" "$scalar" "$out/skill_$cfg.bin" >/dev/null
  "$tool" fri "$models/skill_$states.model" "$scalar" "$out/skill_$cfg.fri" >/dev/null
  "$cli" export --model "$models/skill_$states.model" --scalar "$scalar" --name "skill_$cfg" \
    --out "$out/skill_$cfg.hpp" >/dev/null
done
echo "make-golden.sh: $(ls "$out" | wc -l) files in $out"
