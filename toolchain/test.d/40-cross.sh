# Cross-compiled targets under QEMU (issue 3, docs/porting.md): the M4F (mps2-an386), the M7
# with double FPU (mps2-an500) and aarch64 Linux (qemu-aarch64). The exported model headers
# and golden replays are the golden host build's (stage 10 writes them with
# toolchain/target/make-golden.sh into build/golden/tests/target/golden). Every firmware
# must link without the heap, pass its on-target tests, and stay within the budgets of the
# proof table printed at the end.
cross_golden="$ROOT/build/golden/tests/target/golden"
record_check "golden replays and exported headers from the host build" test -f "$cross_golden/skill_n15_float.bin"
for preset in m4f m7 aarch64; do
  timed_build cmake --preset "$preset" -DINCONTACT_TARGET_GOLDEN_DIR="$cross_golden" \
    -DINCONTACT_HOST_CLI="$ROOT/build/golden/bin/incontact" >/dev/null
  if timed_build cmake --build "build/$preset" -j "$JOBS" --target incontact_firmware; then
    record_ctest "build/$preset" -LE hil  # the closed-loop presses: stage 45
  else
    record_check "build $preset firmware" false
  fi
done
record_check "proof table (size, stack, instructions per step, budgets)" \
  /usr/bin/python3 toolchain/target/proof_table.py build/m4f build/m7 build/aarch64
