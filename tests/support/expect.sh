# Sourced by the CLI test scripts. expect NAME EXIT_CODE PATTERN COMMAND...: runs COMMAND and
# requires its exit code and a line of its output (stdout and stderr) matching PATTERN;
# counts misses in $failures.
failures=0
expect() {
  local name=$1 code=$2 pattern=$3; shift 3
  local out rc
  out=$("$@" 2>&1); rc=$?
  if [ "$rc" -ne "$code" ] || ! grep -qE -- "$pattern" <<<"$out"; then
    echo "FAIL $name: exit $rc (want $code), output:"; echo "$out" | tail -8
    failures=$((failures + 1))
  else
    echo "ok   $name"
  fi
}
