# The no-exceptions / no-RTTI rule for the header-only code: one translation unit instantiating
# every pure header (pure_headers.cpp) compiled with -fno-exceptions -fno-rtti, and its object
# checked with nm for heap, exception and RTTI symbols (check_symbols.sh).
add_library(pure_headers OBJECT pure_headers.cpp)
target_link_libraries(pure_headers PRIVATE incontact::learn incontact::port incontact_warnings)
target_compile_options(pure_headers PRIVATE -fno-exceptions -fno-rtti)
# SYSTEM: port/'s limits.hpp warns (-Wfloat-conversion) when instantiated with float.
target_include_directories(pure_headers SYSTEM PRIVATE ${PROJECT_SOURCE_DIR}/port/include)
add_test(NAME pure_headers_no_heap_no_exceptions
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.sh ${CMAKE_NM} $<TARGET_OBJECTS:pure_headers>)
set_tests_properties(pure_headers_no_heap_no_exceptions PROPERTIES LABELS "core;heap")
