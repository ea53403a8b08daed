# One place for the project's warning set and embedded-safe flags.
add_library(incontact_warnings INTERFACE)
target_compile_options(incontact_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wnull-dereference -Wdouble-promotion
    -Wformat=2 -Wimplicit-fallthrough>)
if(INCONTACT_WERROR)
  target_compile_options(incontact_warnings INTERFACE -Werror)
endif()
install(TARGETS incontact_warnings EXPORT incontactTargets)
