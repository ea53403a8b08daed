# The simulator's subcommands of `incontact` (teach, simulate, experiment, robot): each
# cmd_<name>.cpp defines `extern const incontact::app::Command incontact_cmd_<name>;`. The
# executable and the rest of its subcommands come from port/app (incontact_add_cli).
file(GLOB sim_commands CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
incontact_add_subcommands(SOURCES ${sim_commands}
                          LIBS incontact_experiment incontact_krc incontact_sim incontact_app incontact_host)
