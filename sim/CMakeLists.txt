# incontact::sim: the ODE desktop simulator, and the desktop CLI `incontact` (sim/cli).

# (the simulator library goes above this line)
add_subdirectory(cli)
