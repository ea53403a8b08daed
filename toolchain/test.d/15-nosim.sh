# Without the simulator (INCONTACT_SIM=OFF, preset nosim-test: nosim with the state counts the
# tests use; stage 10 builds all of them): core, learn, port, the host runtime,
# the controller, the exporter and their tests configure, build and pass with ODE uninstalled:
# toolchain/without-ode.sh hides every file of Debian's libode-dev and libode8 from each step
# (a find of ODE, an ODE header or libode would fail it). Then the build tree is searched for
# any trace of ODE.
without_ode() { "$ROOT/toolchain/without-ode.sh" "$@"; }
no_ode_in() {  # no_ode_in BUILD_DIR: no ODE in the cache, the compile and link lines, the binaries
  local dir=$1 found
  found=$(grep -rlE --include=CMakeCache.txt --include=flags.make --include=link.txt --include=compile_commands.json \
            -e '-lode\b|libode|/include/ode\b|PkgConfig::ODE|ode\.pc' "$dir" || true)
  if grep -q '^ODE_' "$dir/CMakeCache.txt"; then found+=" $dir/CMakeCache.txt (ODE_ entries)"; fi
  if [ ! -x "$dir/bin/incontact" ]; then echo "no $dir/bin/incontact"; return 1; fi
  if ldd "$dir/bin/incontact" | grep -q libode; then found+=" $dir/bin/incontact (links libode)"; fi
  if [ -n "$found" ]; then echo "ODE reached: $found"; return 1; fi
  echo "no trace of ODE in $dir"
}
ccache --zero-stats >/dev/null
if timed_build without_ode cmake --preset nosim-test "${CACHED[@]}" >/dev/null &&
   timed_build without_ode cmake --build build/nosim-test -j "$JOBS"; then
  ccache --show-stats | grep -E '^ *(Hits|Misses):' | sed 's/^ */ccache (stage 10 objects reused): /'
  ctest_wrapper=(without_ode)
  record_ctest build/nosim-test
  ctest_wrapper=()
  record_check "nosim: no ODE in the build tree" no_ode_in build/nosim-test
else
  record_check "configure and build preset nosim-test with ODE hidden" false
fi
