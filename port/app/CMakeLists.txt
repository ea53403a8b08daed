# The board application and the frame of the `incontact` executable, without the simulator:
#   incontact_app   the controller loop (controller.hpp) and the command-line parsing (args.hpp)
#   cli/            main.cpp and the subcommands that need no simulator: controller, export,
#                   train, replay, evaluate
# Every file cmd_<name>.cpp defines one subcommand:
#   extern const incontact::app::Command incontact_cmd_<name>;
# Folders hand theirs to incontact_add_subcommands() (sim/cli adds the simulator's), and
# incontact_add_cli(), called by the top-level CMakeLists.txt once every folder is in,
# generates the registry from the file names and builds build/<preset>/bin/incontact. Adding
# a subcommand touches no shared file.
add_library(incontact_app STATIC src/args.cpp src/controller.cpp)
target_include_directories(incontact_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(incontact_app PUBLIC incontact_any_skill incontact_host incontact::port incontact::core
                      PRIVATE incontact_warnings)

set_property(GLOBAL PROPERTY INCONTACT_APP_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# incontact_add_subcommands(SOURCES cmd_<name>.cpp... LIBS library...)
function(incontact_add_subcommands)
  cmake_parse_arguments(S "" "" "SOURCES;LIBS" ${ARGN})
  foreach(src ${S_SOURCES})
    get_filename_component(path ${src} ABSOLUTE)
    set_property(GLOBAL APPEND PROPERTY INCONTACT_SUBCOMMAND_SOURCES ${path})
  endforeach()
  set_property(GLOBAL APPEND PROPERTY INCONTACT_SUBCOMMAND_LIBS ${S_LIBS})
endfunction()

# The `incontact` executable with every registered subcommand, listed by name.
function(incontact_add_cli)
  get_property(app_dir GLOBAL PROPERTY INCONTACT_APP_DIR)
  get_property(sources GLOBAL PROPERTY INCONTACT_SUBCOMMAND_SOURCES)
  get_property(libs GLOBAL PROPERTY INCONTACT_SUBCOMMAND_LIBS)
  set(named "")
  foreach(src ${sources})
    get_filename_component(stem ${src} NAME_WE)
    string(REGEX REPLACE "^cmd_" "" name ${stem})
    list(APPEND named "${name}|${src}")
  endforeach()
  list(SORT named)
  set(decls "")
  set(entries "")
  set(sorted "")
  foreach(entry ${named})
    string(REPLACE "|" ";" pair "${entry}")
    list(GET pair 0 name)
    list(GET pair 1 src)
    list(APPEND sorted ${src})
    string(APPEND decls "extern const incontact::app::Command incontact_cmd_${name};\n")
    string(APPEND entries "    &incontact_cmd_${name},\n")
  endforeach()
  set(generated ${CMAKE_BINARY_DIR}/port/app/cli)
  configure_file(${app_dir}/cli/commands.inc.in ${generated}/commands.inc @ONLY)
  add_executable(incontact ${app_dir}/cli/main.cpp ${sorted})
  set_target_properties(incontact PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  target_include_directories(incontact PRIVATE ${generated})
  list(REMOVE_DUPLICATES libs)
  target_link_libraries(incontact PRIVATE ${libs} incontact_app incontact_warnings)
  install(TARGETS incontact RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

file(GLOB app_commands CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/cmd_*.cpp)
incontact_add_subcommands(SOURCES ${app_commands}
                          LIBS incontact_app incontact_any_skill incontact_model_export incontact_train incontact_evaluate
                               incontact_host)
