# Tests of the ODE simulator (sim/): physics, safety, determinism, CLI and fixtures.
if(NOT TARGET incontact_sim)
  return()
endif()
incontact_add_test(test_sim_physics SOURCES test_sim_physics.cpp LIBS incontact_sim LABELS sim)
