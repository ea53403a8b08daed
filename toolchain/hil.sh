#!/usr/bin/env bash
# Hardware in the loop, the longer version (`toolchain/dev hil`; docs/porting.md, "Hardware in
# the loop"): `incontact experiment button` with the committed button model, its FRI path run
# with each remote side in turn: the host's `incontact controller`, the aarch64 board's
# controller under qemu-aarch64, the M7 and the M4F firmware on their MPS2 boards under
# qemu-system-arm. Per seed of the wrist sensor (the experiment's --sensor-seed), the outcome
# of every condition that sends the full command (3, 4a, 4b) must be the same with every remote;
# then once more with a button that clicks only at 60 N (--click-force 60: the skill pushes it
# but never clicks it, so the outcome to agree on is "not pressed").
# Prints one row per seed, condition and remote (pressed, the KRC's measurements and the answers
# that came after the answer window, answer-time percentiles) and exits 1 if any outcome differs or a run did not complete.
#
#   toolchain/hil.sh [SEEDS] [OUT]      (defaults: "1000 1100 1200", out/hil; run "stiff" is the
#                                        60 N button at the first seed)
# Expects the builds of `toolchain/dev hil`: build/golden (robot, controller, the exported
# model), build/aarch64/bin/incontact, build/m7/bin/fri-board-button, build/m4f/bin/fri-board-button.
set -uo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT"
seeds=${1:-"1000 1100 1200"}
out=${2:-out/hil}
cli=${CLI:-build/golden/bin/incontact}  # robot, experiment and the host controller
model=fixtures/golden/experiments/button/button.model
declare -A remotes=(
  [host]="$cli controller"
  [aarch64]="qemu-aarch64 build/aarch64/bin/incontact controller"
  [m7]="build/m7/bin/fri-board-button"
  [m4f]="build/m4f/bin/fri-board-button"
)
order=(host aarch64 m7 m4f)
rc=0
printf '%-6s %-4s %-8s %-8s %6s %6s %9s %9s %9s\n' seed cond remote pressed sent late p50_us p99_us max_us
runs=()
for seed in $seeds; do runs+=("$seed|--sensor-seed $seed"); done
runs+=("stiff|--sensor-seed ${seeds%% *} --click-force 60")
for run in "${runs[@]}"; do
  seed=${run%%|*}
  read -r -a options <<<"${run#*|}"
  for name in "${order[@]}"; do
    dir="$out/$name/s$seed"
    mkdir -p "$out/$name"
    if ! "$cli" experiment button --model "$model" --variants default --remote "${remotes[$name]}" \
         "${options[@]}" --no-plots --quiet --out "$dir" >"$dir.log" 2>&1; then
      echo "hil.sh: the experiment with $name failed: $dir.log"
      rc=1
    fi
  done
  for cond in 3 4a 4b; do
    outcomes=""
    for name in "${order[@]}"; do
      row=$(awk -F, -v c="$cond" '$1 == c' "$out/$name/s$seed/fri.csv" 2>/dev/null)
      IFS=, read -r _ _ _ completed success _ _ _ _ _ _ _ sent answered _ p50 p99 _ pmax <<<"$row"
      [ -n "$row" ] && [ "$completed" = 1 ] || { rc=1; success="?"; }
      printf '%-6s %-4s %-8s %-8s %6s %6s %9s %9s %9s\n' "$seed" "$cond" "$name" \
        "$([ "$success" = 1 ] && echo yes || echo "no$([ "$success" = "?" ] && echo ' (run failed)')")" \
        "${sent:-?}" "$(( ${sent:-0} - ${answered:-0} ))" "${p50:-?}" "${p99:-?}" "${pmax:-?}"
      outcomes+="$success "
    done
    if [ "$(tr ' ' '\n' <<<"$outcomes" | sed '/^$/d' | sort -u | wc -l)" -ne 1 ]; then
      echo "hil.sh: seed $seed condition $cond: the outcomes differ between the remotes ($outcomes)"
      rc=1
    fi
  done
done
[ "$rc" -eq 0 ] && echo "hil.sh: the same outcome with every remote in every run"
exit "$rc"
