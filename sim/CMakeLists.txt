# incontact::sim: the ODE desktop simulator, and the desktop CLI `incontact` (sim/cli).

# (the simulator library goes above this line)
# The KRC side of FRI (the simulated robot controller) has its own folder.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/krc/CMakeLists.txt)
  add_subdirectory(krc)
endif()
add_subdirectory(cli)
