# incontact_experiment: the closed loop (skill at the command rate driving the simulated robot,
# lockstep, deterministic) and the reproduction metrics of the paper's experiments.
add_library(incontact_experiment STATIC src/campaign.cpp src/closed_loop.cpp src/fri_faults.cpp src/fri_loop.cpp src/metrics.cpp
                                       src/paper_experiment.cpp)
target_include_directories(incontact_experiment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# incontact_krc is defined in sim/krc (configured after this folder; CMake resolves the names
# at generation time).
target_link_libraries(incontact_experiment PUBLIC incontact_sim incontact_port incontact_any_skill incontact_host
                      PRIVATE incontact_krc incontact_warnings)
