# Every libFuzzer target for a bounded time from its committed seed corpus. Fails on any
# crash, leak or undefined behaviour (the targets abort on UB: -fno-sanitize-recover). Each
# run's executions (libFuzzer's final stats, and fuzz_fri's datagrams through the session) are
# printed after the run and together at the end. The hour-long runs and the corpus
# minimisation are toolchain/fuzz-long.sh (docs/fri-port.md, "Fuzzing").
FUZZ_SECONDS=${FUZZ_SECONDS:-60}
build fuzz
fuzz_executions=()
fuzz_run() {  # fuzz_run NAME FUZZER ARGS...: the run's output, then its executions
  local name=$1; shift
  local log rc=0
  log=$(mktemp)
  "$@" >"$log" 2>&1 || rc=$?
  tail -n 25 "$log"
  local execs datagrams
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | tail -n 1 | awk '{print $2}')
  datagrams=$(grep -o 'datagrams through the session: [0-9]*' "$log" | tail -n 1 | awk '{print $5}')
  local line="$name: ${execs:-?} executions in ${FUZZ_SECONDS} s${datagrams:+, $datagrams datagrams}"
  echo "$line"
  fuzz_executions+=("$line")
  rm -f "$log"
  return $rc
}
for fuzzer in $(find build/fuzz/tests/fuzz -maxdepth 1 -type f -name 'fuzz_*' -perm -u+x | sort); do
  name=$(basename "$fuzzer")
  seeds="tests/fuzz/corpus/${name#fuzz_}"
  work=$(mktemp -d)
  [ -d "$seeds" ] && cp -r "$seeds"/. "$work"/
  record_check "$name (${FUZZ_SECONDS}s)" \
    fuzz_run "$name" "$fuzzer" -max_total_time="$FUZZ_SECONDS" -print_final_stats=1 -timeout=10 -rss_limit_mb=2048 "$work"
  rm -rf "$work"
done
printf 'fuzz executions per run:\n'
printf '  %s\n' "${fuzz_executions[@]}"
