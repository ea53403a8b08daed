# Main pass: the golden configuration (bitwise-reproducible), every host test. The demo's
# target first, so that its build time is printed on its own (from scratch in a fresh clone).
timed_build build_demo
build golden
record_ctest build/golden
