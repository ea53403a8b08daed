# incontact::port: the FRI 1.0 wire protocol, the remote-side session, transports, the
# board-side controller application.
