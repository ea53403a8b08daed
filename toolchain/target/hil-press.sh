#!/usr/bin/env bash
# One closed-loop button press with a remote side of the caller's choosing (the hardware in the
# loop, docs/porting.md): `incontact robot` (the simulated KRC, condition 3's button and wrist
# sensor) at friOpen(10 ms) against REMOTE, which is run with the options of `incontact
# controller` appended (--model, --port 0, --idle-exit, ...) and must print "listening on UDP
# port N" (the controller itself, natively or under qemu-aarch64, or board-remote.sh).
#   hil-press.sh CLI MODEL REMOTE...     (CLI: the host's incontact, for `incontact robot`)
# Exit 0: pressed, one friStart, no fallback. 77: not pressed, but the platform did not hold
# the period (the robot refused SCHED_FIFO or woke up 2 periods late): a skip, as the real-time
# tests do. 1: not pressed on a platform that held. Prints both sides' summaries and the KRC's
# answer-time percentiles; with HIL_RESULT=FILE also one line of key=value for the proof table
# (toolchain/target/proof_table.py --closed-loop).
set -uo pipefail
[ $# -ge 3 ] || { sed -n '2,11p' "$0" >&2; exit 2; }
cli=$1 model=$2; shift 2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
period_ms=10
"$@" --model "$model" --port 0 --bind 127.0.0.1 --idle-exit 1.0 --duration 120 --status-period 0 --rt-priority 20 \
  >"$dir/remote.log" 2>&1 &
remote=$!
port=""
for _ in $(seq 800); do
  port=$(sed -n 's/.*listening on UDP port \([0-9][0-9]*\).*/\1/p' "$dir/remote.log" | head -n 1)
  [ -n "$port" ] && break
  kill -0 "$remote" 2>/dev/null || break
  sleep 0.025
done
if [ -z "$port" ]; then
  echo "hil-press.sh: the remote did not say its UDP port:"; cat "$dir/remote.log"
  kill "$remote" 2>/dev/null; wait "$remote"
  exit 1
fi
"$cli" robot --scene button --period-ms "$period_ms" --port "$port" --run-time 7 --max-starts 1 --status-period 0 \
  --sensor-seed 1002 --rt-priority 30 >"$dir/robot.log" 2>&1
robot_rc=$?
wait "$remote"
remote_rc=$?
grep -E "summary:|timing:|real-time" "$dir/remote.log" "$dir/robot.log" | sed "s|$dir/||"
value() {  # value FILE PREFIX KEY
  grep "$2" "$1" | tail -n 1 | tr ' ' '\n' | sed -n "s/^$3=//p"
}
r=$dir/robot.log
clicks=$(value "$r" "robot summary:" clicks) completed=$(value "$r" "robot summary:" completed)
starts=$(value "$r" "robot summary:" fri_starts) fallbacks=$(value "$r" "robot summary:" fallbacks)
wake_max=$(value "$r" "robot timing:" wake_max_us)
echo "hil-press.sh: $* -> robot exit $robot_rc, remote exit $remote_rc, clicks ${clicks:-?}, fri_starts ${starts:-?}," \
     "fallbacks ${fallbacks:-?}; answer us p50 $(value "$r" "robot timing:" answer_p50_us)" \
     "p99 $(value "$r" "robot timing:" answer_p99_us) p99.9 $(value "$r" "robot timing:" answer_p999_us)" \
     "max $(value "$r" "robot timing:" answer_max_us)"
pressed=0
if [ "$robot_rc" -eq 0 ] && [ "$remote_rc" -eq 0 ] && [ "${completed:-0}" = 1 ] && [ "${clicks:-0}" -ge 1 ] &&
   [ "${starts:-0}" = 1 ] && [ "${fallbacks:-1}" = 0 ]; then
  pressed=1
fi
held=1  # the platform held the period: the robot got SCHED_FIFO and never woke 2 periods late
if ! grep -q "robot: real-time: SCHED_FIFO" "$r" || [ -z "$wake_max" ] || [ "${wake_max%.*}" -ge $((2 * period_ms * 1000)) ]; then
  held=0
fi
if [ -n "${HIL_RESULT:-}" ]; then
  mkdir -p "$(dirname "$HIL_RESULT")"
  line="remote=$(basename "$1") pressed=$pressed platform_held=$held clicks=${clicks:-0}"
  for k in sent answered late; do line+=" $k=$(value "$r" "robot summary:" $k)"; done
  for k in answer_p50_us answer_p99_us answer_p999_us answer_max_us wake_max_us; do line+=" $k=$(value "$r" "robot timing:" $k)"; done
  for k in command_instructions_mean command_instructions_max; do  # a board firmware's (fri_board.cpp)
    v=$(value "$dir/remote.log" "fri_board summary:" $k)
    [ -n "$v" ] && line+=" $k=$v"
  done
  echo "$line" >"$HIL_RESULT"
fi
if [ "$pressed" = 1 ]; then
  echo "hil-press.sh: pressed"
  exit 0
fi
if [ "$held" = 0 ]; then
  echo "hil-press.sh: not pressed, and the platform did not hold $period_ms ms (SCHED_FIFO" \
       "$(grep -q "robot: real-time: SCHED_FIFO" "$r" && echo granted || echo refused), the robot woke up to ${wake_max:-?} us late): skipped"
  exit 77
fi
echo "hil-press.sh: NOT pressed on a platform that held its period"
exit 1
