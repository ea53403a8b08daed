# Tests of the ODE simulator (sim/): physics, safety, determinism, reproduction, CLI and fixtures.
if(NOT TARGET incontact_sim)
  return()
endif()
incontact_add_test(test_sim_physics SOURCES test_sim_physics.cpp LIBS incontact_sim LABELS sim)
incontact_add_test(test_sim_safety SOURCES test_sim_safety.cpp LIBS incontact_sim LABELS sim)
incontact_add_test(test_sim_demonstrator SOURCES test_sim_demonstrator.cpp LIBS incontact_sim LABELS sim)
incontact_add_test(test_sim_reproduction SOURCES test_sim_reproduction.cpp LIBS incontact_sim LABELS "sim;slow")

if(INCONTACT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(bench_sim bench_sim.cpp)
  target_link_libraries(bench_sim PRIVATE incontact_sim benchmark::benchmark incontact_warnings)
endif()

# End to end through the CLI (separate processes). The fixture tests are golden: bits depend
# on the build flags (golden preset) and the ODE version.
if(TARGET incontact)
  incontact_add_test(test_sim_cli SOURCES test_sim_cli.cpp LABELS sim)
  incontact_add_test(test_sim_fixtures SOURCES test_sim_fixtures.cpp LABELS "sim;golden")
  foreach(t test_sim_cli test_sim_fixtures)
    add_dependencies(${t} incontact)
    target_compile_definitions(${t} PRIVATE
      INCONTACT_CLI="$<TARGET_FILE:incontact>"
      SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
  endforeach()
endif()
