# Tests of the learning library (core/learn) and the train command.
incontact_add_test(test_learn_hsmm SOURCES test_hsmm_train.cpp LIBS incontact::learn LABELS learn)
incontact_add_test(test_learn_demo_csv SOURCES test_demo_csv.cpp LIBS incontact::learn LABELS learn)
incontact_add_test(test_learn_contact_duration SOURCES test_contact_duration.cpp LIBS incontact::learn LABELS learn)
incontact_add_test(test_learn_golden SOURCES test_train_golden.cpp LIBS incontact::learn LABELS "learn;golden")
incontact_add_test(test_learn_heap SOURCES test_train_heap.cpp LIBS incontact::learn incontact_heap_counter LABELS "learn;heap")

if(INCONTACT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(bench_train bench_train.cpp)
  target_link_libraries(bench_train PRIVATE incontact::learn benchmark::benchmark incontact_warnings)
endif()

# A script test of the CLI: bash tests/learn/SCRIPT.sh INCONTACT SOURCE_DIR WORK_DIR, registered
# when the build has the CLI and the fixture it reads exists.
function(learn_cli_test name script fixture labels)
  if(TARGET incontact AND EXISTS ${CMAKE_SOURCE_DIR}/${fixture})
    add_test(NAME ${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}.sh $<TARGET_FILE:incontact> ${CMAKE_SOURCE_DIR}
                     ${CMAKE_CURRENT_BINARY_DIR}/${script})
    set_tests_properties(${name} PROPERTIES LABELS "${labels}")
  endif()
endfunction()

# The fixture models retrained from the fixture demonstrations, compared bytewise (golden).
learn_cli_test(learn_fixture_models fixture_models fixtures/models/button.model "learn;golden")
# incontact train end to end (BIC table, progress, errors with file/line/column, usage errors).
learn_cli_test(learn_train_cli train_cli fixtures/demos/button "learn;cli")
# Real demonstrations (fixtures/demos/rim): training at every count in both modes, the
# data-quality warnings, replay's time checks; leave-one-out against its committed records.
learn_cli_test(learn_rim_cli rim_cli fixtures/demos/rim "learn;cli;real;slow")
learn_cli_test(learn_rim_evaluate rim_evaluate fixtures/golden/evaluate/rim_defaults.csv "learn;golden;real")
