# One place for the project's warning set and embedded-safe flags.
add_library(incontact_warnings INTERFACE)
target_compile_options(incontact_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wnull-dereference -Wdouble-promotion
    -Wformat=2 -Wimplicit-fallthrough>)
# GCC 12 reports maybe-uninitialized inside Eigen's fixed-size expression templates that are
# false positives (fully assigned vectors); clang and -fsanitize=undefined still check reads.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(incontact_warnings INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-Wno-maybe-uninitialized>)
endif()
if(INCONTACT_WERROR)
  target_compile_options(incontact_warnings INTERFACE -Werror)
endif()
install(TARGETS incontact_warnings EXPORT incontactTargets)
