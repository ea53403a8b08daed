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

# The fixture models retrained from the fixture demonstrations, compared bytewise (golden).
if(TARGET incontact AND EXISTS ${CMAKE_SOURCE_DIR}/fixtures/models/button.model)
  add_test(NAME learn_fixture_models
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fixture_models.sh $<TARGET_FILE:incontact> ${CMAKE_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/fixture_models)
  set_tests_properties(learn_fixture_models PROPERTIES LABELS "learn;golden")
endif()

# incontact train end to end (BIC table, progress, errors with file/line/column, usage errors).
if(TARGET incontact AND EXISTS ${CMAKE_SOURCE_DIR}/fixtures/demos/button)
  add_test(NAME learn_train_cli
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/train_cli.sh $<TARGET_FILE:incontact> ${CMAKE_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/train_cli)
  set_tests_properties(learn_train_cli PROPERTIES LABELS "learn;cli")
endif()

# Real demonstrations (fixtures/demos/rim): training at every count, data-quality warnings,
# replay's time checks.
if(TARGET incontact AND EXISTS ${CMAKE_SOURCE_DIR}/fixtures/demos/rim)
  add_test(NAME learn_rim_cli
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rim_cli.sh $<TARGET_FILE:incontact> ${CMAKE_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/rim_cli)
  set_tests_properties(learn_rim_cli PROPERTIES LABELS "learn;cli;real;slow")
endif()
if(TARGET incontact AND EXISTS ${CMAKE_SOURCE_DIR}/fixtures/golden/evaluate/rim_defaults.csv)
  add_test(NAME learn_rim_evaluate
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rim_evaluate.sh $<TARGET_FILE:incontact> ${CMAKE_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/rim_evaluate)
  set_tests_properties(learn_rim_evaluate PROPERTIES LABELS "learn;golden;real")
endif()
