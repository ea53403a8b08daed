# Tests of the closed-loop experiments (sim/experiment, `incontact experiment`).
if(NOT TARGET incontact_experiment)
  return()
endif()
incontact_add_test(test_experiment_metrics SOURCES test_experiment_metrics.cpp LIBS incontact_experiment
                   LABELS experiment)
incontact_add_test(test_experiment_loop SOURCES test_experiment_loop.cpp LIBS incontact_experiment
                   LABELS experiment)
target_compile_definitions(test_experiment_loop PRIVATE SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_definitions(test_experiment_metrics PRIVATE SOURCE_DIR_FOR_DEMOS="${PROJECT_SOURCE_DIR}")

# End to end through the CLI: trains from the fixture demos and regenerates every golden file
# (model, traces, tables) bitwise. Bits depend on the build flags (golden preset) and ODE.
if(TARGET incontact)
  incontact_add_test(test_experiment_golden SOURCES test_experiment_golden.cpp LABELS "experiment;golden;slow")
  add_dependencies(test_experiment_golden incontact)
  target_compile_definitions(test_experiment_golden PRIVATE
    INCONTACT_CLI="$<TARGET_FILE:incontact>"
    SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
  # The FRI path: `incontact robot` as a second process, over loopback UDP, in real time.
  # One real-time pair at a time, with tests/port's end-to-end runs (RESOURCE_LOCK).
  incontact_add_test(test_experiment_fri SOURCES test_experiment_fri.cpp
                     LIBS incontact_experiment incontact_realtime_platform
                     LABELS "experiment;slow" RESOURCE_LOCK fri_realtime)
  add_dependencies(test_experiment_fri incontact)
  target_compile_definitions(test_experiment_fri PRIVATE INCONTACT_CLI="$<TARGET_FILE:incontact>"
                             SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# A short campaign (incontact campaign): bitwise, its outcomes, and GNU parallel on a job file.
if(TARGET incontact)
  add_test(NAME experiment_campaign
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign.sh $<TARGET_FILE:incontact> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/campaign)
  set_tests_properties(experiment_campaign PROPERTIES LABELS "experiment;golden;slow")
endif()
