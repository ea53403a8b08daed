# Tests by area; each area owns its folder.
find_package(GTest REQUIRED)
include(GoogleTest)

# incontact_add_test(NAME SOURCES... [LIBS ...] [LABELS ...]): one GoogleTest executable.
function(incontact_add_test name)
  cmake_parse_arguments(T "" "RESOURCE_LOCK" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main incontact_warnings)
  # gtest_discover_tests passes properties on a command line that splits lists, so several
  # labels travel as one joined by '+' ("core+heap"): ctest -L/-LE match it by regex.
  string(REPLACE ";" "+" labels "${T_LABELS}")
  # RESOURCE_LOCK L: no two tests holding L run at once under ctest -j (the real-time runs).
  if(T_RESOURCE_LOCK)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${labels}" RESOURCE_LOCK "${T_RESOURCE_LOCK}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${labels}")
  endif()
endfunction()

# The fuzz preset builds only the fuzz targets (INCONTACT_BUILD_TESTS off).
if(NOT INCONTACT_BUILD_TESTS)
  if(INCONTACT_FUZZ)
    add_subdirectory(fuzz)
  endif()
  return()
endif()

# The simulator's areas only with INCONTACT_SIM (their tests need ODE); the other areas skip
# their simulator tests themselves (e.g. port's KRC and end-to-end tests).
set(areas support layers docs core cli learn host python report port target fuzz bench install golden pure)
if(INCONTACT_SIM)
  list(APPEND areas sim experiment)
endif()
foreach(area ${areas})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
