#!/usr/bin/env bash
# The 1 kHz benchmark (docs/fri-port.md, "1 kHz"): `incontact robot` (the simulated KRC, the
# button scene) and `incontact controller` (button_broad.model, eq. 12 from the commanded x*)
# over loopback UDP at friOpen(1), both under SCHED_FIFO, for DURATION seconds in CMD. Prints
# the robot loop's wake-up lateness and the KRC's round trip (measurement sent -> answer
# received) percentiles, the KRC's misses and fallbacks, and the remote's watchdog trips
# during the run. A benchmark that prints, not a test: figures are only meaningful on a quiet
# machine (it says the load and the CPU stolen by a hypervisor).
#
#   toolchain/fri-1khz.sh [DURATION_S] [PORT]      (defaults: 600 s, port 49990)
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT"
duration=${1:-600}
port=${2:-49990}
CLI=${CLI:-build/golden/bin/incontact}
if [ -z "${SKIP_BUILD:-}" ]; then
  cmake --preset golden >/dev/null
  cmake --build --preset golden -j "${JOBS:-2}" --target incontact >/dev/null
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

steal() { awk '/^cpu /{print $9}' /proc/stat; }  # jiffies, all CPUs
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
steal_before=$(steal)
"$CLI" controller --model fixtures/models/button_broad.model --integrate commanded --port "$port" --bind 127.0.0.1 \
  --idle-exit 1.0 --duration $((duration + 60)) --rt-priority 20 >"$out/controller.log" 2>&1 &
controller=$!
sleep 0.5
set +e
"$CLI" robot --scene button --period-ms 1 --port "$port" --run-time "$duration" --rt-priority 30 >"$out/robot.log" 2>&1
robot_rc=$?
wait "$controller"
controller_rc=$?
set -e
stolen_ms=$(( ($(steal) - steal_before) * 1000 / $(getconf CLK_TCK) ))

value() {  # value FILE PREFIX KEY
  grep "^$2" "$1" | tail -n 1 | tr ' ' '\n' | sed -n "s/^$3=//p"
}
r=$out/robot.log c=$out/controller.log
fifo_robot=$(grep -c "robot: real-time: SCHED_FIFO" "$r" || true)
fifo_controller=$(grep -c "controller: real-time: SCHED_FIFO" "$c" || true)
trips=$(value "$c" "controller summary:" link_losses)
echo "FRI at 1 kHz for $duration s: robot exit $robot_rc, controller exit $controller_rc"
echo "  SCHED_FIFO: robot $([ "$fifo_robot" -gt 0 ] && echo granted || echo refused)," \
     "controller $([ "$fifo_controller" -gt 0 ] && echo granted || echo refused);" \
     "load average before $load_before; CPU stolen by the hypervisor ${stolen_ms} ms"
for k in cycles skipped overruns; do printf '  %s=%s' "$k" "$(value "$r" "robot timing:" $k)"; done
echo
echo "  wake-up lateness us: p50 $(value "$r" "robot timing:" wake_p50_us)" \
     "p99 $(value "$r" "robot timing:" wake_p99_us) p99.9 $(value "$r" "robot timing:" wake_p999_us)" \
     "max $(value "$r" "robot timing:" wake_max_us)"
echo "  KRC round trip us:   p50 $(value "$r" "robot timing:" answer_p50_us)" \
     "p99 $(value "$r" "robot timing:" answer_p99_us) p99.9 $(value "$r" "robot timing:" answer_p999_us)" \
     "max $(value "$r" "robot timing:" answer_max_us)"
echo "  cycle work us:       p99 $(value "$r" "robot timing:" work_p99_us) max $(value "$r" "robot timing:" work_max_us)"
echo "  KRC: sent $(value "$r" "robot summary:" sent) answered $(value "$r" "robot summary:" answered)" \
     "misses $(value "$r" "robot summary:" misses) fallbacks $(value "$r" "robot summary:" fallbacks)" \
     "fri_starts $(value "$r" "robot summary:" fri_starts) cmd_time $(value "$r" "robot summary:" cmd_time) s"
echo "  remote: watchdog trips ${trips:-?} (the last after friClose: $(( ${trips:-1} - 1 )) in the run)," \
     "seeds $(value "$c" "controller summary:" seeds), commanded $(value "$c" "controller summary:" commanded)"
if [ "$robot_rc" -ne 0 ] || [ "$controller_rc" -ne 0 ]; then  # why: the logs' last lines
  echo "robot log (last lines):"; tail -n 15 "$r" | sed 's/^/  /'
  echo "controller log (last lines):"; tail -n 15 "$c" | sed 's/^/  /'
  exit 1
fi
