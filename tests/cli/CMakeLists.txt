# The CLI's contract: --help on every subcommand, usage errors exit 2, clear messages, and the
# subcommands listed that this build has (the simulator's only with INCONTACT_SIM).
if(NOT TARGET incontact)
  return()
endif()
set(with_sim OFF)
if(TARGET incontact_sim)
  set(with_sim ON)
endif()
add_test(NAME cli_contract COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_contract.sh $<TARGET_FILE:incontact>
         ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work ${with_sim})
set_tests_properties(cli_contract PROPERTIES LABELS cli)
