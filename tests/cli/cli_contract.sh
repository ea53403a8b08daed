#!/usr/bin/env bash
# cli_contract.sh INCONTACT SOURCE_DIR WORK_DIR SIM: SIM is ON when the simulator's subcommands
# are built (INCONTACT_SIM), and then they must be listed; OFF: they must not be.
set -uo pipefail
cli=$1 src=$2 work=$3 sim=$4
rm -rf "$work"; mkdir -p "$work"
source "$(dirname "${BASH_SOURCE[0]}")/../support/expect.sh"
expect "no subcommand" 2 "usage: incontact SUBCOMMAND" "$cli"
expect "unknown subcommand" 2 "unknown subcommand 'fly'" "$cli" fly
expect "overview" 0 "replay" "$cli" --help
for sub in $("$cli" --help | awk '/^  [a-z]/ { print $1 }'); do
  expect "$sub --help" 0 "usage: incontact $sub" "$cli" "$sub" --help
  expect "$sub bad option" 2 "unknown option '--no-such-option'" "$cli" "$sub" --no-such-option
done
model=$src/fixtures/models/synthetic_press.model
poses=$src/fixtures/poses/synthetic_press.csv
expect "replay missing option" 2 "missing required option '--out'" "$cli" replay --model "$model" --input "$poses"
expect "replay bad belief" 2 "--belief takes ends or occupancy" "$cli" replay --model "$model" --input "$poses" --out "$work/o.csv" --belief maybe
# Skill and training options come from one table (incontact/host/options.hpp, train.hpp).
expect "replay bad integrate" 2 "--integrate takes measured or commanded" "$cli" replay --model "$model" --input "$poses" --out "$work/o.csv" --integrate sideways
expect "replay bad settle speed" 2 "--settle-speed: 0 is out of range \\(0, 360\\] deg/s" "$cli" replay --model "$model" --input "$poses" --out "$work/o.csv" --settle-speed 0
expect "controller bad law" 2 "--stiffness-law takes compliant or printed or constant" "$cli" controller --model "$model" --stiffness-law soft
expect "controller bad feed" 2 "--feed must be none or force, not 'half'" "$cli" controller --model "$model" --feed half
expect "controller bad krc" 2 "--krc '10.0.0.1:0' is not ADDR or ADDR:PORT" "$cli" controller --model "$model" --krc 10.0.0.1:0
expect "train bad gamma" 2 "--gamma must be in \\(0, 2\\]" "$cli" train --demos "$src/fixtures/demos/button" --states 2 --gamma 3 --out "$work/m.model"
expect "train bad tare" 2 "--tare takes a time in \\[0, 10\\] s \\(0: off\\)" "$cli" train --demos "$src/fixtures/demos/button" --states 2 --tare -1 --out "$work/m.model"
expect "train tare" 0 "demo_01.csv: tared over the first 0.3 s: subtracted \\(" "$cli" train --demos "$src/fixtures/demos/button" --states 2 --tare 0.3 --out "$work/m.model"
expect "train bad kmin" 2 "--kmin: 'soft' is not a number" "$cli" train --demos "$src/fixtures/demos/button" --states 2 --kmin soft --out "$work/m.model"
expect "evaluate bad contact force" 2 "--contact-force must be > 0 N" "$cli" evaluate --demos "$src/fixtures/demos/button" --states 2 --out "$work/e" --contact-force 0
expect "evaluate one demonstration" 1 "leave-one-out needs at least 2 demonstrations, got 1" "$cli" evaluate --demos "$src/fixtures/demos/button/demo_01.csv" --states 2 --out "$work/e"
# Every skill option's default as --help states it is the code's: the replay with
# `--NAME DEFAULT` is byte for byte the replay without it (a demonstration with its wrench, so
# that the contact options act). The skill options' part of the help is the same in controller.
demo=$src/fixtures/demos/button/demo_02.csv
"$cli" replay --model "$src/fixtures/models/button.model" --input "$demo" --out "$work/default.csv" >/dev/null
checked=0
while read -r name value; do
  "$cli" replay --model "$src/fixtures/models/button.model" --input "$demo" --out "$work/given.csv" "--$name" "$value" >/dev/null
  if cmp -s "$work/default.csv" "$work/given.csv"; then checked=$((checked + 1))
  else echo "FAIL --help says --$name defaults to $value: the replay with it differs"; failures=$((failures + 1)); fi
done < <("$cli" replay --help | sed -nE 's/^  --([a-z-]+) .*\(default ([^)]+)\)$/\1 \2/p')
if [ "$checked" -eq 26 ]; then echo "ok   26 skill defaults of --help are the code's"
else echo "FAIL $checked skill defaults checked, want 26"; failures=$((failures + 1)); fi
# ... and the check can fail: a value other than the default changes that replay, for every option.
for given in "belief ends" "conditioning joint" "initial-segment printed" "stiffness-law printed" "integrate measured" \
  "regression-orientation measured" "conditioning-radius 0" "touch-evidence 0.02" "evidence-weight 1" \
  "measured-contact on" "contact-clock on" "release-clock on" "approach-clock on" "force-gain 0.5" "hold-contact-axes off" \
  "follow-released-axes off" "mask-pushed-axes off" "contact-damping-mass 0" "damp-relative-to-regression off" \
  "settle-rate 0" "settle-speed 20"; do
  read -r name value <<<"$given"
  "$cli" replay --model "$src/fixtures/models/button.model" --input "$demo" --out "$work/given.csv" "--$name" "$value" >/dev/null
  if cmp -s "$work/default.csv" "$work/given.csv"; then
    echo "FAIL --$name $value replays as the default: the default check above could not fail"; failures=$((failures + 1))
  fi
done
# The wait fraction acts through the contact clock: against the clock on, it changes the replay.
"$cli" replay --model "$src/fixtures/models/button.model" --input "$demo" --out "$work/clock.csv" --contact-clock on >/dev/null
"$cli" replay --model "$src/fixtures/models/button.model" --input "$demo" --out "$work/given.csv" --contact-clock on \
  --touch-wait-fraction 1 >/dev/null
if cmp -s "$work/clock.csv" "$work/given.csv"; then
  echo "FAIL --touch-wait-fraction 1 replays as 0.25 with the contact clock on"; failures=$((failures + 1))
fi
# The signed gate, the full touch force, the free states' means and the release rate act on
# measured contact: against it on, each changes the replay.
"$cli" replay --model "$src/fixtures/models/button.model" --input "$demo" --out "$work/gated.csv" --measured-contact on >/dev/null
for given in "signed-contact-gate on" "full-touch-force 20" "gate-to-free-means on" "release-rate 10"; do
  read -r name value <<<"$given"
  "$cli" replay --model "$src/fixtures/models/button.model" --input "$demo" --out "$work/given.csv" --measured-contact on \
    "--$name" "$value" >/dev/null
  if cmp -s "$work/gated.csv" "$work/given.csv"; then
    echo "FAIL --$name $value replays as the default with measured contact on"; failures=$((failures + 1))
  fi
done
skill_help() { "$cli" "$1" --help | sed -n '/^skill options/,$p'; }
if [ "$(skill_help replay)" = "$(skill_help controller)" ]; then echo "ok   controller lists replay's skill options"
else echo "FAIL controller and replay list different skill options"; failures=$((failures + 1)); fi
expect "controller help: integrate" 0 "^  --integrate measured\|commanded  \(default commanded\)$" "$cli" controller --help
expect "controller help: radius" 0 "^  --conditioning-radius R in \[0, inf\) sd  \(default 3\)$" "$cli" controller --help
expect "controller help: margin" 0 "^  --wrench-margin N >= 0  \(default 2\)$" "$cli" controller --help
expect "train help: states-max" 0 "^  --states-max N in 1..20  \(default 10\)$" "$cli" train --help
expect "train help: gamma" 0 "^  --gamma G in \(0, 2\]  \(default 2\)$" "$cli" train --help
expect "replay missing model" 1 "cannot open" "$cli" replay --model "$work/none.model" --input "$poses" --out "$work/o.csv"
sed 's/^period .*/period -1/' "$model" >"$work/bad.model"
expect "replay invalid model" 1 "bad.model: line 6: field 'period': invalid model: period is not positive" \
  "$cli" replay --model "$work/bad.model" --input "$poses" --out "$work/o.csv"
printf 't,x,y,z,qw,qx,qy\n0,1,2,3,1,0,0\n' >"$work/p.csv"
expect "replay missing column" 1 "p.csv:1: missing column 'qz'" "$cli" replay --model "$model" --input "$work/p.csv" --out "$work/o.csv"
printf 't,x,y,z,qw,qx,qy,qz\n0,0.5,0,abc,0,1,0,0\n' >"$work/p.csv"
expect "replay non-number" 1 "p.csv:2: column z: 'abc' is not a finite number" "$cli" replay --model "$model" --input "$work/p.csv" --out "$work/o.csv"
expect "replay occupancy" 0 "replayed 200 steps" "$cli" replay --model "$model" --input "$poses" --out "$work/o.csv" --belief occupancy
# The trained fixture models export for a float board; the button's contact probabilities of
# about 1e-61 underflow to 0 there rather than being refused.
expect "export button float" 0 "exported .*button.model \\(float, 10 states" \
  "$cli" export --model "$src/fixtures/models/button.model" --out "$work/button.hpp"
expect "export handle double" 0 "\\(double, 15 states, t_max 126" \
  "$cli" export --model "$src/fixtures/models/handle.model" --scalar double --out "$work/handle.hpp"
expect "export 6-axis float" 0 "\\(float, 8 states, t_max 100, capacity 100, force_dim 6\\)" \
  "$cli" export --model "$src/fixtures/golden/target/skill_n8f6.model" --out "$work/n8f6.hpp"
expect "export bad capacity" 2 "--capacity must be 192..1638 for this model" \
  "$cli" export --model "$src/fixtures/models/button.model" --capacity 5 --out "$work/b.hpp"
listed=$("$cli" --help | awk '/^  [a-z]/ { print $1 }' | sort | tr '\n' ' ')
if [ "$sim" = ON ]; then want="campaign controller evaluate experiment export replay robot simulate teach train "
else want="controller evaluate export replay train "; fi
if [ "$listed" = "$want" ]; then echo "ok   subcommands: $listed"
else echo "FAIL subcommands: listed '$listed', want '$want'"; failures=$((failures + 1)); fi
if [ "$sim" = ON ]; then  # the robot takes the scene options of teach and experiment (scene_options.hpp)
  expect "robot bad click force" 2 "the click force must exceed the preload" "$cli" robot --click-force 1
  expect "robot bad lever stop" 2 "the lever's stop must be 3..80 deg" "$cli" robot --scene handle --lever-stop 90
  expect "robot bad sensor seed" 2 "--sensor-seed must be >= 0" "$cli" robot --sensor-seed -3
fi
if [ "$sim" = ON ]; then  # each scene default --help states gives the scene's own demonstration, bit for bit
  "$cli" teach --scene button --count 1 --out "$work/scene-button" >/dev/null
  "$cli" teach --scene handle --count 1 --out "$work/scene-handle" >/dev/null
  checked=0
  while read -r name value; do
    case $name in lever-*) scene=handle ;; *) scene=button ;; esac
    "$cli" teach --scene $scene --count 1 --out "$work/scene-$name" "--$name" "$value" >/dev/null
    if cmp -s "$work/scene-$scene/demo_01.csv" "$work/scene-$name/demo_01.csv"; then checked=$((checked + 1))
    else echo "FAIL teach --help says --$name defaults to $value: the demonstration with it differs"; failures=$((failures + 1)); fi
  done < <("$cli" teach --help | sed -n '/^scene options/,$p' | sed -nE 's/^  --([a-z-]+) .*\(default ([^)]+)\)$/\1 \2/p')
  if [ "$checked" -eq 6 ]; then echo "ok   6 scene defaults of --help are the scenes'"
  else echo "FAIL $checked scene defaults checked, want 6"; failures=$((failures + 1)); fi
fi
if [ "$sim" = ON ]; then  # seed 3 at variability 3: demonstration 2 does not click; a retry draws variation 5
  expect "teach failed demonstration" 1 "1 of 4 demonstrations failed" \
    "$cli" teach --scene button --seed 3 --variability 3 --out "$work/teach"
  expect "teach retried demonstration" 0 "^1 of 4 demonstrations retried with a new variation$" \
    "$cli" teach --scene button --seed 3 --variability 3 --retries 1 --out "$work/teach-retried"
  expect "teach retry named" 0 "^demo_02.csv \(variation 5\): clicked" \
    "$cli" teach --scene button --seed 3 --variability 3 --retries 1 --out "$work/teach-retried"
fi
[ "$sim" = ON ] && expect "experiment prior with a model" 2 "--covariance-prior is a training option: not with --model" \
  "$cli" experiment button --model "$src/fixtures/models/button.model" --covariance-prior 300 --out "$work/x"
# --remote: a remote side's command line, run in the variant default
[ "$sim" = ON ] && expect "experiment empty remote" 2 "--remote needs a command line" \
  "$cli" experiment button --model "$src/fixtures/models/button.model" --remote " " --out "$work/x"
[ "$sim" = ON ] && expect "experiment remote without default" 2 "--remote runs the variant default" \
  "$cli" experiment button --model "$src/fixtures/models/button.model" --remote "x controller" --variants paper --out "$work/x"
echo "$failures failures"
[ "$failures" -eq 0 ]
