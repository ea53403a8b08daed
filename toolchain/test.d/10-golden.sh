# Main pass: the golden configuration (bitwise-reproducible), every host test.
build golden
record_ctest build/golden
