#!/usr/bin/env bash
# fixture_models.sh INCONTACT SOURCE_DIR WORK_DIR: retrains the fixture models from the
# fixture demonstrations with the commands of fixtures/models/README.md and compares bytes.
set -uo pipefail
cli=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
failures=0
check() {  # check NAME DEMOS STATES [TRAIN OPTIONS...]
  local name=$1 demos=$2 states=$3; shift 3
  if ! "$cli" train --demos "$src/fixtures/demos/$demos" --states "$states" --out "$work/$name.model" --quiet "$@" >"$work/$name.log" 2>&1; then
    echo "FAIL $name: train failed"; cat "$work/$name.log"; failures=$((failures + 1)); return
  fi
  if cmp "$work/$name.model" "$src/fixtures/models/$name.model"; then
    echo "ok   $name.model is bit-identical"
  else
    echo "FAIL $name.model differs from fixtures/models/$name.model"; failures=$((failures + 1))
  fi
}
check button button 10
check handle handle 15
check button_broad button 10 --covariance-prior 300 --covariance-prior-relative 1e-2
[ "$failures" -eq 0 ]
