#!/usr/bin/env bash
# rim_evaluate.sh INCONTACT SOURCE_DIR WORK_DIR: leave-one-out on the real rim-wiping set with
# the commands of fixtures/golden/evaluate/README.md, each evaluation.csv compared bytewise.
set -uo pipefail
cli=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
failures=0
check() {  # check NAME [SKILL OPTIONS...]
  local name=$1; shift
  if ! "$cli" evaluate --demos "$src/fixtures/demos/rim" --states 10 --contact-force 8 --out "$work/$name" --no-plots "$@" \
      >"$work/$name.log" 2>&1; then
    echo "FAIL $name: evaluate failed"; tail -5 "$work/$name.log"; failures=$((failures + 1)); return
  fi
  if cmp "$work/$name/evaluation.csv" "$src/fixtures/golden/evaluate/$name.csv"; then
    echo "ok   $name.csv is bit-identical"
  else
    echo "FAIL $name.csv differs from fixtures/golden/evaluate/$name.csv"; failures=$((failures + 1))
  fi
}
check rim_defaults
check rim_contact --measured-contact on --full-touch-force 8 --signed-contact-gate on --approach-clock on \
  --release-clock on --touch-wait-fraction 0.05 --evidence-weight 0.0005 --force-gain 0.25 \
  --release-rate 10 --gate-to-free-means on
[ "$failures" -eq 0 ]
