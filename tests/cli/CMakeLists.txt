# The CLI's contract: --help on every subcommand, usage errors exit 2, clear messages.
if(NOT TARGET incontact)
  return()
endif()
add_test(NAME cli_contract COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_contract.sh $<TARGET_FILE:incontact>
         ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(cli_contract PROPERTIES LABELS cli)
