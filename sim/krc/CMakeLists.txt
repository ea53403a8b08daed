# incontact::krc: the KRC side of FRI (the simulated robot controller) over the ODE arm.
# Needs the simulator library; without it (e.g. INCONTACT_SIM off) nothing is built.
if(NOT TARGET incontact_sim OR NOT TARGET incontact_port)
  return()
endif()
add_library(incontact_krc STATIC
  src/link_statistics.cpp
  src/krc_interface.cpp
  src/fault_injector.cpp
  src/krc_cell.cpp
  src/krl_program.cpp
  src/simulated_robot.cpp)
add_library(incontact::krc ALIAS incontact_krc)
set_target_properties(incontact_krc PROPERTIES EXPORT_NAME krc)
target_include_directories(incontact_krc PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(incontact_krc PUBLIC incontact::port incontact::sim PRIVATE incontact_warnings)
# host::format (header only: also where the host runtime is not built, preset fuzz).
target_include_directories(incontact_krc PRIVATE ${PROJECT_SOURCE_DIR}/port/host/include)
install(TARGETS incontact_krc EXPORT incontactTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/incontact/krc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/incontact)
