#!/usr/bin/env bash
# rim_cli.sh INCONTACT SOURCE_DIR WORK_DIR: `train` and `replay` on real demonstrations
# (fixtures/demos/rim, rim-faults): training completes at every state count this build writes
# in both duration modes and with --states auto; the data-quality warnings, --strict; replay's
# time checks.
set -uo pipefail
cli=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
source "$(dirname "${BASH_SOURCE[0]}")/../support/expect.sh"
rim=$src/fixtures/demos/rim
faults=$src/fixtures/demos/rim-faults

# Every count 2..10 the build writes, both modes (the EM's underflow aborted 4 states and more).
writable=$("$cli" train --help | sed -n 's/^this build writes models of states \([0-9 ]*\);.*/\1/p')
for n in $(seq 2 10); do
  case " $writable " in *" $n "*) ;; *) continue ;; esac
  for mode in em counted; do
    expect "$n states, $mode durations" 0 "wrote .*($n states)" \
      "$cli" train --demos "$rim" --states "$n" --durations "$mode" --out "$work/rim_${n}_$mode.model" --quiet
  done
done
for mode in em counted; do
  expect "--states auto, $mode durations" 0 "<- chosen" \
    "$cli" train --demos "$rim" --states auto --durations "$mode" --out "$work/rim_auto_$mode.model" --quiet
done

# Data quality: the clean recordings raise no warning, each faulty one its own.
out=$("$cli" train --demos "$rim" --states 3 --out "$work/q.model" --quiet 2>&1)
if grep -q "warning:" <<<"$out"; then
  echo "FAIL clean recordings warn:"; grep "warning:" <<<"$out"; failures=$((failures + 1))
else
  echo "ok   clean recordings raise no warning"
fi
expect "frozen F/T" 0 "warning: .*frozen_ft.csv: columns fx,fy,fz: t = 0.00-3.[0-9]+ s: the magnitude stays at 12.7 N for 3.[0-9]+ s \(a frozen" \
  "$cli" train --demos "$rim" "$faults/frozen_ft.csv" --states 3 --out "$work/q.model" --quiet
expect "stale F/T" 0 "warning: .*stale_ft.csv: columns fx,fy,fz: .*repeats its previous value in [0-9]+ % .*stale" \
  "$cli" train --demos "$rim" "$faults/stale_ft.csv" --states 3 --out "$work/q.model" --quiet
expect "offset in free space" 0 "warning: .*offset_ft.csv: columns fx,fy,fz: .*median \|f\| [0-9.]+ N .*offset in free space" \
  "$cli" train --demos "$rim" "$faults/offset_ft.csv" --states 3 --out "$work/q.model" --quiet
expect "--strict refuses" 1 "--strict: 1 data-quality warning, the first: .*offset_ft.csv" \
  "$cli" train --demos "$rim" "$faults/offset_ft.csv" --states 3 --out "$work/q.model" --quiet --strict

# Another rate: the times of demo 1 stretched to 74 Hz.
awk -F, 'BEGIN { OFS = "," } NR == 1 { print; next } { $1 = sprintf("%.6f", $1 * 100 / 74); print }' \
  "$rim/demo_01.csv" >"$work/slow.csv"
expect "replay refuses another period" 1 "slow.csv: column t: period 0.0135135.* s \(74 Hz\), the model's is 0.01 s" \
  "$cli" replay --model "$work/q.model" --input "$work/slow.csv" --out "$work/r.csv"
expect "train refuses mixed periods" 1 "slow.csv:3:1: column t: period 0.0135135.* s differs from 0.01 s" \
  "$cli" train --demos "$rim/demo_02.csv" "$work/slow.csv" --states 3 --out "$work/x.model" --quiet
expect "train --resample reports the rate" 0 "slow.csv: 74 Hz, 933 samples, resampled onto 100 Hz: 1260 samples" \
  "$cli" train --demos "$rim/demo_02.csv" "$work/slow.csv" --states 3 --resample 0.01 --out "$work/x.model" --quiet
# Repeated timestamps and a 1 s gap.
sed '11s/^0.09,/0.08,/' "$rim/demo_01.csv" >"$work/repeat.csv"
expect "replay refuses a repeated time" 1 "repeat.csv:11: column t: time 0.08 does not increase \(previous 0.08\)" \
  "$cli" replay --model "$work/q.model" --input "$work/repeat.csv" --out "$work/r.csv"
awk -F, 'BEGIN { OFS = "," } NR > 101 { $1 = sprintf("%.2f", $1 + 1) } { print }' "$rim/demo_01.csv" >"$work/gap.csv"
expect "replay refuses a gap" 1 "gap.csv:102: column t: gap in time: interval 1.01 s, period 0.01 s" \
  "$cli" replay --model "$work/q.model" --input "$work/gap.csv" --out "$work/r.csv"
# A pose-only replay with an option that waits for measured contact warns that it sees no
# wrench; with the defaults (none of them on) it does not.
cut -d, -f1-8 "$rim/demo_01.csv" >"$work/poses.csv"
expect "pose-only replay warns" 0 "warning: .*poses.csv: no wrench columns" \
  "$cli" replay --model "$work/q.model" --input "$work/poses.csv" --out "$work/r.csv" --contact-clock on
if "$cli" replay --model "$work/q.model" --input "$work/poses.csv" --out "$work/r.csv" 2>&1 | grep -q "no wrench columns"; then
  echo "FAIL pose-only replay at the defaults warns"; failures=$((failures + 1))
else
  echo "ok   pose-only replay at the defaults: no warning"
fi
echo "$failures failures"
[ "$failures" -eq 0 ]
