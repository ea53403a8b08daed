# incontact::port: the FRI 1.0 wire protocol, the remote-side session, transports. Codec,
# session and limits are pure (no heap, no exceptions, no RTTI); the POSIX UDP transport is
# the only part that touches sockets. port/host (the host runtime: AnySkill, model files,
# training, the flash-header writer) and port/app (the controller application and the
# `incontact` executable's frame) build on it, without the simulator.
add_library(incontact_port STATIC
  src/codec.cpp
  src/udp_transport.cpp
)
add_library(incontact::port ALIAS incontact_port)
set_target_properties(incontact_port PROPERTIES EXPORT_NAME port)
target_include_directories(incontact_port PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(incontact_port PUBLIC incontact::core PRIVATE $<BUILD_INTERFACE:incontact_warnings>)
target_compile_options(incontact_port PRIVATE -fno-exceptions -fno-rtti)
# The socket transport is host-only and polymorphic: it keeps RTTI so that callers built with
# RTTI (tests, the CLI; UBSan's vptr check) find its typeinfo. The pure parts stay without.
set_source_files_properties(src/udp_transport.cpp PROPERTIES COMPILE_OPTIONS -frtti)

include(GNUInstallDirs)
install(TARGETS incontact_port EXPORT incontactTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/incontact DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

if(INCONTACT_APP)
  add_subdirectory(host)
  add_subdirectory(app)
  add_subdirectory(python)  # the Python module over port/host, when Python and pybind11 are found
endif()
