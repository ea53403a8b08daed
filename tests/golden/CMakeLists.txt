# Golden files: outputs regenerated in the golden preset and compared bitwise with the
# committed ones (fixtures/). Regenerate with: toolchain/golden.sh (prints each command).
if(TARGET incontact)
  add_test(NAME golden_replay_synthetic_press
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare.sh ${CMAKE_SOURCE_DIR}/fixtures/golden/replay_synthetic_press.csv
            $<TARGET_FILE:incontact> replay --model ${CMAKE_SOURCE_DIR}/fixtures/models/synthetic_press.model
            --input ${CMAKE_SOURCE_DIR}/fixtures/poses/synthetic_press.csv --out @OUT@)
  set_tests_properties(golden_replay_synthetic_press PROPERTIES LABELS golden)
endif()
if(TARGET make_synthetic_fixture)
  add_test(NAME golden_synthetic_press_fixture
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare_pair.sh
            ${CMAKE_SOURCE_DIR}/fixtures/models/synthetic_press.model ${CMAKE_SOURCE_DIR}/fixtures/poses/synthetic_press.csv
            $<TARGET_FILE:make_synthetic_fixture>)
  set_tests_properties(golden_synthetic_press_fixture PROPERTIES LABELS golden)
endif()
