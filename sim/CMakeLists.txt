# incontact::sim: the ODE desktop simulator; sim/krc, sim/experiment and the simulator's
# subcommands of `incontact` (sim/cli) build on it.
# Debian's libode is double precision and links libccd (docs/simulator.md, "ODE settings").
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)

add_library(incontact_sim STATIC
  src/arm_model.cpp
  src/scene.cpp
  src/simulation.cpp
  src/krc_law.cpp
  src/scene_bodies.cpp
  src/button_scene.cpp
  src/handle_scene.cpp
  src/demonstrator.cpp
  src/recording.cpp
  src/playback.cpp)
add_library(incontact::sim ALIAS incontact_sim)
set_target_properties(incontact_sim PROPERTIES EXPORT_NAME sim)
target_include_directories(incontact_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(incontact_sim PUBLIC incontact::core incontact::port Eigen3::Eigen PkgConfig::ODE
                      PRIVATE incontact_warnings)
# Eigen's vectorisation changes the layout of the fixed-size members of Simulation & co.:
# a consumer of an installed golden build must compile with the same setting.
if(CMAKE_CXX_FLAGS MATCHES "EIGEN_DONT_VECTORIZE")
  target_compile_definitions(incontact_sim INTERFACE EIGEN_DONT_VECTORIZE)
endif()
install(TARGETS incontact_sim EXPORT incontactTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/incontact/sim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/incontact)
# The fuzz build runs the physics uninstrumented, as ODE itself is: the KRC fuzz target's
# coverage and sanitizers are on the KRC and the codec, the arm at full speed (docs/fri-port.md,
# "Fuzzing").
if(INCONTACT_FUZZ)
  target_compile_options(incontact_sim PRIVATE -fno-sanitize=all)
endif()
# Tells toolchain/cmake/incontactConfig.cmake.in to look for ODE (the root configures it).
set(INCONTACT_WITH_SIM ON PARENT_SCOPE)

# (the simulator library goes above this line)
# The experiments and the subcommands run the host runtime (INCONTACT_APP).
if(INCONTACT_APP AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/experiment/CMakeLists.txt)
  add_subdirectory(experiment)
endif()
# The KRC side of FRI (the simulated robot controller) has its own folder.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/krc/CMakeLists.txt)
  add_subdirectory(krc)
endif()
if(INCONTACT_APP)
  add_subdirectory(cli)
endif()
