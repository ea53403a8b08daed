# The same tests under AddressSanitizer + UndefinedBehaviorSanitizer (slow ones excluded).
build asan
record_ctest build/asan -LE "slow|golden"
