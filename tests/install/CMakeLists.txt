# find_package(incontact) from an install prefix: install this build, then configure, build
# and run a tiny consumer project against it.
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND} -E env bash ${CMAKE_CURRENT_SOURCE_DIR}/run.sh
          ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_CURRENT_BINARY_DIR}/work
          ${CMAKE_CXX_COMPILER})
set_tests_properties(install_consumer PROPERTIES LABELS "install;slow" TIMEOUT 600)
