# The desktop CLI `incontact`. Every file cmd_<name>.cpp defines one subcommand:
#   extern const incontact::cli::Command incontact_cmd_<name>;
# The registry is generated from the file names, so adding a subcommand touches no shared file.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
list(SORT command_sources)
set(decls "")
set(entries "")
foreach(src ${command_sources})
  get_filename_component(stem ${src} NAME_WE)
  string(REGEX REPLACE "^cmd_" "" name ${stem})
  string(APPEND decls "extern const incontact::cli::Command incontact_cmd_${name};\n")
  string(APPEND entries "    &incontact_cmd_${name},\n")
endforeach()
configure_file(commands.inc.in ${CMAKE_CURRENT_BINARY_DIR}/commands.inc @ONLY)

add_library(incontact_cli_support STATIC args.cpp csv.cpp)
target_include_directories(incontact_cli_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(incontact_cli_support PUBLIC incontact::core PRIVATE incontact_warnings)

add_executable(incontact main.cpp ${command_sources})
target_include_directories(incontact PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(incontact PRIVATE incontact_cli_support incontact::core incontact_warnings)
foreach(lib incontact_port incontact_sim incontact_learn)
  if(TARGET ${lib})
    target_link_libraries(incontact PRIVATE ${lib})
  endif()
endforeach()
install(TARGETS incontact RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
