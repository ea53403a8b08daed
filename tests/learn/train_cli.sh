#!/usr/bin/env bash
# train_cli.sh INCONTACT SOURCE_DIR WORK_DIR: `incontact train` end to end on the fixture
# demonstrations: BIC table for --states auto, errors naming file/line/column, usage errors.
set -uo pipefail
cli=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
source "$(dirname "${BASH_SOURCE[0]}")/../support/expect.sh"
demos=$src/fixtures/demos/button
expect "auto prints the BIC table" 0 "states  log-likelihood      parameters  BIC" \
  "$cli" train --demos "$demos" --states auto --states-min 2 --states-max 3 --out "$work/auto.model" --quiet
expect "auto marks its choice" 0 "<- chosen" \
  "$cli" train --demos "$demos" --states auto --states-min 2 --states-max 3 --out "$work/auto.model" --quiet
expect "progress per iteration" 0 "iteration   1  log-likelihood .* change \+" \
  "$cli" train --demos "$demos/demo_01.csv" "$demos/demo_02.csv" --states 4 --max-iterations 3 --out "$work/p.model"
expect "counted mode" 0 "wrote .*c.model \(5 states\)" \
  "$cli" train --demos "$demos" --states 5 --durations counted --out "$work/c.model" --quiet
head -n 40 "$demos/demo_01.csv" >"$work/bad.csv"
sed -i '12s/^\([^,]*\),[^,]*,/\1,abc,/' "$work/bad.csv"
expect "bad number names file, line and column" 1 "bad.csv:12:[0-9]+: column x: not a number 'abc'" \
  "$cli" train --demos "$work/bad.csv" --states 2 --out "$work/x.model"
head -n 20 "$demos/demo_01.csv" >"$work/short.csv"
expect "too short for N" 1 "short.csv:20:1: column t: demonstration has 19 samples, fewer than 3 per state for 10 states" \
  "$cli" train --demos "$work/short.csv" --states 10 --out "$work/x.model"
expect "bad --durations" 2 "--durations takes em or counted" \
  "$cli" train --demos "$demos" --states 3 --durations maybe --out "$work/x.model"
expect "bad --kmax" 2 "takes 1, 2 \(linear angular\) or 6 values" \
  "$cli" train --demos "$demos" --states 3 --kmax 1 2 3 --out "$work/x.model"
expect "missing --out" 2 "missing required option '--out'" "$cli" train --demos "$demos" --states 3
echo "$failures failures"
[ "$failures" -eq 0 ]
