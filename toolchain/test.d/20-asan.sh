# The same tests under AddressSanitizer + UndefinedBehaviorSanitizer (slow, golden and heap-counting ones excluded).
build asan
record_ctest build/asan -LE "slow|golden|heap"
