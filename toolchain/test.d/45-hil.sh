# Hardware in the loop without hardware (issue 27, docs/porting.md "Hardware in the loop"): per
# target one closed-loop button press against `incontact robot` (build/golden's, stage 10): the
# M4F and M7 firmware (fri_board.cpp, built by stage 40) on their MPS2 boards' Ethernet under
# qemu-system-arm, and the board's own `incontact controller` cross-built for aarch64 under
# qemu-aarch64. Real time: a press on a platform that did not hold 10 ms is skipped (ctest's
# skip, exit 77 of hil-press.sh), as the end-to-end tests do. `toolchain/dev hil` runs the
# longer comparison with the host controller.
for preset in m4f m7 aarch64; do
  if [ ! -f "build/$preset/CMakeCache.txt" ]; then
    record_check "cross build $preset configured (stage 40)" false
    continue
  fi
  if [ "$preset" = aarch64 ] && ! timed_build cmake --build build/aarch64 -j "$JOBS" --target incontact; then
    record_check "build the aarch64 incontact" false
    continue
  fi
  record_ctest "build/$preset" -L hil
done
record_check "proof table, closed loop (answer times, instructions per FRI cycle)" \
  /usr/bin/python3 toolchain/target/proof_table.py --closed-loop build/m4f build/m7 build/aarch64
