#!/usr/bin/env bash
# Run a test firmware under QEMU and return its exit code (semihosting SYS_EXIT_EXTENDED on the
# MPS2 boards, the process status under qemu-aarch64).
#   run-qemu.sh --machine mps2-an386|mps2-an500|linux-aarch64 [--icount] [--timeout S]
#               [--expect-exit N] [--expect-text REGEX] FIRMWARE [ARGS...]
# --icount makes SysTick count guest instructions (shift=0: one instruction per ns).
# --expect-exit/--expect-text: succeed only if the firmware exits with N and printed REGEX
# (tests that a failure path really fails).
set -uo pipefail
machine="" icount=0 timeout=60 expect_exit="" expect_text=""
while [ $# -gt 0 ]; do
  case "$1" in
    --machine) machine=$2; shift 2 ;;
    --icount) icount=1; shift ;;
    --timeout) timeout=$2; shift 2 ;;
    --expect-exit) expect_exit=$2; shift 2 ;;
    --expect-text) expect_text=$2; shift 2 ;;
    --) shift; break ;;
    -*) echo "run-qemu.sh: unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
done
[ $# -ge 1 ] && [ -n "$machine" ] || { sed -n '2,9p' "$0" >&2; exit 2; }
firmware=$1; shift

if [ "$machine" = linux-aarch64 ]; then
  cmd=(qemu-aarch64 "$firmware" "$@")
else
  # Semihosting arguments: QEMU's option syntax doubles commas.
  config="enable=on,target=native,arg=${firmware//,/,,}"
  for a in "$@"; do config+=",arg=${a//,/,,}"; done
  cmd=(qemu-system-arm -M "$machine" -nographic -monitor none -serial none
       -semihosting-config "$config" -kernel "$firmware")
  [ "$icount" -eq 1 ] && cmd+=(-icount shift=0,align=off,sleep=off)
fi

if [ -z "$expect_exit" ] && [ -z "$expect_text" ]; then
  exec timeout "$timeout" "${cmd[@]}"
fi
out=$(timeout "$timeout" "${cmd[@]}" 2>&1)
rc=$?
printf '%s\n' "$out"
if [ -n "$expect_exit" ] && [ "$rc" -ne "$expect_exit" ]; then
  echo "run-qemu.sh: expected exit code $expect_exit, got $rc" >&2; exit 1
fi
if [ -n "$expect_text" ] && ! grep -Eq -- "$expect_text" <<<"$out"; then
  echo "run-qemu.sh: output does not match /$expect_text/" >&2; exit 1
fi
echo "run-qemu.sh: exit code $rc and output as expected"
