# Every libFuzzer target for a bounded time from its committed seed corpus. Fails on any
# crash, leak or undefined behaviour (the targets abort on UB: -fno-sanitize-recover).
FUZZ_SECONDS=${FUZZ_SECONDS:-60}
build fuzz
for fuzzer in $(find build/fuzz/tests/fuzz -maxdepth 1 -type f -name 'fuzz_*' -perm -u+x | sort); do
  name=$(basename "$fuzzer")
  seeds="tests/fuzz/corpus/${name#fuzz_}"
  work=$(mktemp -d)
  [ -d "$seeds" ] && cp -r "$seeds"/. "$work"/
  record_check "$name (${FUZZ_SECONDS}s)" \
    "$fuzzer" -max_total_time="$FUZZ_SECONDS" -print_final_stats=1 -timeout=10 -rss_limit_mb=2048 "$work"
  rm -rf "$work"
done
