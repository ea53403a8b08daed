#!/usr/bin/env bash
# The long fuzzing runs (docs/fri-port.md, "Fuzzing"): every libFuzzer target (or the named
# ones) for SECONDS (default one hour) from its committed corpus, then the grown corpus
# minimised with libFuzzer's -merge=1 into out/fuzz-long/<target>/minimised. Prints each run's
# executions (and fuzz_fri's and fuzz_krc's datagrams) and the corpus sizes; commits nothing:
# review, then copy a minimised corpus over tests/fuzz/corpus/<name>/ in a commit of its own.
#
#   toolchain/fuzz-long.sh [--seconds S] [fuzz_fri fuzz_krc fuzz_model_file fuzz_demo_csv ...]
# Use a quiet machine: one run takes one core for the whole time.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT"
seconds=3600
if [ "${1:-}" = "--seconds" ]; then seconds=$2; shift 2; fi

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "${JOBS:-2}"
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  mapfile -t targets < <(find build/fuzz/tests/fuzz -maxdepth 1 -type f -name 'fuzz_*' -perm -u+x -printf '%f\n' | sort)
fi

summary=()
for name in "${targets[@]}"; do
  fuzzer=build/fuzz/tests/fuzz/$name
  seeds=tests/fuzz/corpus/${name#fuzz_}
  out=out/fuzz-long/$name
  rm -rf "$out"
  mkdir -p "$out/grown" "$out/minimised"
  [ -d "$seeds" ] && cp -r "$seeds"/. "$out/grown"/
  before=$(find "$out/grown" -type f | wc -l)
  echo "== $name: ${seconds} s from $before seed(s) ($seeds)"
  set +e
  "$fuzzer" -max_total_time="$seconds" -print_final_stats=1 -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$out/" "$out/grown" >"$out/run.log" 2>&1
  rc=$?
  set -e
  tail -n 15 "$out/run.log"
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$out/run.log" | tail -n 1 | awk '{print $2}')
  datagrams=$(grep -oE 'datagrams through the (session|KRC): [0-9]+' "$out/run.log" | tail -n 1 | awk '{print $5}' || true)  # fuzz_fri and fuzz_krc only
  grown=$(find "$out/grown" -type f | wc -l)
  # -merge=1: the smallest subset of the seeds and the grown corpus with the same coverage.
  "$fuzzer" -merge=1 "$out/minimised" "$seeds" "$out/grown" >"$out/merge.log" 2>&1
  minimised=$(find "$out/minimised" -type f | wc -l)
  line="$name: exit $rc, ${execs:-?} executions in $seconds s${datagrams:+, $datagrams datagrams}; corpus $before -> $grown grown -> $minimised minimised ($out/minimised)"
  # issues 16 and 28: an hour of fuzz_fri (fuzz_krc) is to pass at least 10 million datagrams
  # through the session (the KRC).
  if [ -n "$datagrams" ]; then
    if [ "$datagrams" -ge 10000000 ]; then line+="; >= 10 million datagrams"; else line+="; FEWER than 10 million datagrams"; fi
  fi
  echo "$line"
  summary+=("$line")
done
printf '\n'
printf '%s\n' "${summary[@]}"
