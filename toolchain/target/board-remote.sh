#!/usr/bin/env bash
# A board firmware as the FRI remote, in place of `incontact controller`: the MPS2 board under
# qemu-system-arm with its Ethernet (LAN9118) on QEMU's user network, the host's UDP port
# forwarded to the firmware's (docs/porting.md, "Hardware in the loop").
#   board-remote.sh --machine mps2-an500|mps2-an386 [--no-icount] FIRMWARE.elf [controller options]
# Takes the options `incontact experiment --remote` and the HIL tests give a controller:
# --model M (must be the model the firmware was exported from, FIRMWARE.model beside it),
# --port P (0: a free one), --bind ADDR, --idle-exit S, --duration S, --rt-priority P (QEMU
# under SCHED_FIFO P); --status-period is
# ignored, a skill option other than the defaults is refused (the firmware runs the defaults).
# Prints "listening on UDP port P" once the firmware answers, then the firmware's output.
set -uo pipefail
machine="" icount=1
while [ $# -gt 0 ]; do
  case "$1" in
    --machine) machine=$2; shift 2 ;;
    --no-icount) icount=0; shift ;;
    *) break ;;
  esac
done
[ $# -ge 1 ] && [ -n "$machine" ] || { sed -n '2,10p' "$0" >&2; exit 2; }
firmware=$1; shift
model="" port=0 bind=127.0.0.1 idle_exit=1 duration=0 rt_priority=0
while [ $# -gt 0 ]; do
  case "$1" in
    --model) model=$2; shift 2 ;;
    --port) port=$2; shift 2 ;;
    --bind) bind=$2; shift 2 ;;
    --idle-exit) idle_exit=$2; shift 2 ;;
    --duration) duration=$2; shift 2 ;;
    --rt-priority) rt_priority=$2; shift 2 ;;
    --status-period) shift 2 ;;
    --conditioning-radius)
      awk -v r="$2" 'BEGIN { exit !(r == 3) }' || { echo "board-remote.sh: the firmware runs the defaults (--conditioning-radius 3), not $2" >&2; exit 2; }
      shift 2 ;;
    *) echo "board-remote.sh: $1: the firmware runs the skill's defaults" >&2; exit 2 ;;
  esac
done
if [ -n "$model" ] && ! cmp -s "$model" "$firmware.model"; then
  echo "board-remote.sh: $model is not the model $firmware was exported from ($firmware.model)" >&2
  exit 2
fi
if [ "$port" = 0 ]; then  # a free UDP port on the address the KRC sends to
  port=$(python3 -c 'import socket, sys; s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM); s.bind((sys.argv[1], 0)); print(s.getsockname()[1])' "$bind")
fi
idle_ms=$(awk -v s="$idle_exit" 'BEGIN { printf "%d", s * 1000 }')
config="enable=on,target=native,arg=${firmware//,/,,},arg=port=49938,arg=idle_exit_ms=$idle_ms"
cmd=(qemu-system-arm -M "$machine" -nographic -monitor none -serial none -semihosting-config "$config"
     -nic "user,hostfwd=udp:$bind:$port-10.0.2.15:49938" -kernel "$firmware")
[ "$icount" -eq 1 ] && cmd+=(-icount shift=0,align=off,sleep=on)
# --rt-priority P: QEMU under SCHED_FIFO P, as the controller asks for itself (normal
# scheduling if the system refuses)
if [ "$rt_priority" != 0 ] && chrt -f "$rt_priority" true 2>/dev/null; then
  cmd=(chrt -f "$rt_priority" "${cmd[@]}")
  echo "board-remote.sh: real-time: SCHED_FIFO priority $rt_priority"
fi
[ "$duration" != 0 ] && cmd=(timeout "$duration" "${cmd[@]}")
out=$(mktemp)
trap 'rm -f "$out"' EXIT
"${cmd[@]}" >"$out" 2>&1 &
qemu=$!
trap 'kill "$qemu" 2>/dev/null' TERM INT
for _ in $(seq 400); do  # the firmware says it answers (or QEMU ended)
  grep -q "answers FRI" "$out" && break
  kill -0 "$qemu" 2>/dev/null || break
  sleep 0.025
done
cat "$out"
grep -q "answers FRI" "$out" && echo "board-remote.sh: $(basename "$firmware") on $machine, listening on UDP port $port ($bind, forwarded to 10.0.2.15:49938)"
tail -n +$(($(wc -l <"$out") + 1)) -f --pid="$qemu" "$out" 2>/dev/null
wait "$qemu"
