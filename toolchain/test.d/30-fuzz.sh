# Every libFuzzer target for a bounded time from its committed seed corpus, all at once (they
# share the cores). Fails on any crash, leak or undefined behaviour (the targets abort on UB:
# -fno-sanitize-recover). Each run's executions (libFuzzer's final stats, and fuzz_fri's and
# fuzz_krc's datagrams) are printed after the run and together at the end. The
# hour-long runs and the corpus minimisation are toolchain/fuzz-long.sh (docs/fri-port.md,
# "Fuzzing").
FUZZ_SECONDS=${FUZZ_SECONDS:-60}
build fuzz
fuzz_executions=()
fuzz_logs=$(mktemp -d)
fuzz_result() {  # fuzz_result NAME: the run's output, its executions, its exit status
  local name=$1 log="$fuzz_logs/$1.log"
  tail -n 25 "$log"
  local execs datagrams
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | tail -n 1 | awk '{print $2}')
  datagrams=$(grep -oE 'datagrams through the (session|KRC): [0-9]+' "$log" | tail -n 1 | awk '{print $5}')
  local line="$name: ${execs:-?} executions in ${FUZZ_SECONDS} s${datagrams:+, $datagrams datagrams}"
  echo "$line"
  fuzz_executions+=("$line")
  return "$(cat "$fuzz_logs/$name.rc")"
}
fuzz_names=() fuzz_pids=()
fuzz_start=$(now_ms)
for fuzzer in $(find build/fuzz/tests/fuzz -maxdepth 1 -type f -name 'fuzz_*' -perm -u+x | sort); do
  fuzz_name=$(basename "$fuzzer")
  seeds="tests/fuzz/corpus/${fuzz_name#fuzz_}"
  work="$fuzz_logs/$fuzz_name.corpus"
  mkdir "$work"
  [ -d "$seeds" ] && cp -r "$seeds"/. "$work"/
  ( rc=0
    "$fuzzer" -max_total_time="$FUZZ_SECONDS" -print_final_stats=1 -timeout=10 -rss_limit_mb=2048 "$work" \
      >"$fuzz_logs/$fuzz_name.log" 2>&1 || rc=$?
    echo "$rc" >"$fuzz_logs/$fuzz_name.rc" ) &
  fuzz_names+=("$fuzz_name") fuzz_pids+=($!)
done
wait "${fuzz_pids[@]}" || true
STAGE_TEST_SECONDS=$(add_seconds "$STAGE_TEST_SECONDS" "$(seconds_since "$fuzz_start")")
for fuzz_name in "${fuzz_names[@]}"; do
  record_check "$fuzz_name (${FUZZ_SECONDS}s)" fuzz_result "$fuzz_name"
done
rm -rf "$fuzz_logs"
printf 'fuzz executions per run:\n'
printf '  %s\n' "${fuzz_executions[@]}"
