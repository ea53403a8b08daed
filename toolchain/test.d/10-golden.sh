# Main pass: the golden configuration (bitwise-reproducible), every host test.
build golden "${CACHED[@]}"
record_ctest build/golden
