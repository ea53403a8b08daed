# incontact::port tests: codec, wire mapping, limits, session, UDP transport, the board's
# Ethernet UDP/IPv4; bench_fri.
incontact_add_test(test_port_codec SOURCES test_codec.cpp LIBS incontact::port LABELS port)
incontact_add_test(test_port_wire_map SOURCES test_wire_map.cpp LIBS incontact::port LABELS port)
incontact_add_test(test_port_limits SOURCES test_limits.cpp LIBS incontact::port LABELS port)
incontact_add_test(test_port_session SOURCES test_session.cpp LIBS incontact::port LABELS port)
target_compile_definitions(test_port_session PRIVATE
  INCONTACT_KRL_PROGRAM="${PROJECT_SOURCE_DIR}/port/krl/incontact_fri.src")
incontact_add_test(test_port_session_link SOURCES test_session_link.cpp LIBS incontact::port LABELS port)
incontact_add_test(test_port_skill_rate SOURCES test_skill_rate.cpp LIBS incontact::port LABELS port)
incontact_add_test(test_port_no_heap SOURCES test_no_heap.cpp LIBS incontact::port incontact_heap_counter LABELS "port;heap")
incontact_add_test(test_port_udp SOURCES test_udp.cpp LIBS incontact::port LABELS port)
incontact_add_test(test_port_remote_loop SOURCES test_remote_loop.cpp LIBS incontact::port LABELS port)
incontact_add_test(test_port_ethernet_udp SOURCES test_ethernet_udp.cpp LIBS incontact::port LABELS port)

if(INCONTACT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(bench_fri bench_fri.cpp)
  target_link_libraries(bench_fri PRIVATE incontact::port benchmark::benchmark incontact_warnings)
endif()

# The simulated KRC side (sim/krc) and the end-to-end runs, when the simulator is built.
if(TARGET incontact_krc)
  incontact_add_test(test_port_krc SOURCES test_krc.cpp LIBS incontact_krc LABELS port)
endif()
if(TARGET incontact_krc AND TARGET incontact)
  # Two real processes over loopback UDP (`incontact robot` and `incontact controller`), in
  # real time: one such pair at a time (the lock is shared with tests/experiment's FRI path).
  incontact_add_test(test_port_end_to_end SOURCES test_end_to_end.cpp
                     LIBS incontact_host incontact::port incontact_realtime_platform
                     LABELS "port;slow" RESOURCE_LOCK fri_realtime)
  target_compile_definitions(test_port_end_to_end PRIVATE
    INCONTACT_CLI="$<TARGET_FILE:incontact>"
    INCONTACT_FIXTURE_MODEL="${PROJECT_SOURCE_DIR}/fixtures/models/button.model"
    INCONTACT_BROAD_MODEL="${PROJECT_SOURCE_DIR}/fixtures/models/button_broad.model")
  add_dependencies(test_port_end_to_end incontact)
endif()
if(TARGET incontact_krc)
  incontact_add_test(test_port_krc_commands SOURCES test_krc_commands.cpp LIBS incontact_krc LABELS port)
endif()
if(TARGET incontact_krc)
  incontact_add_test(test_port_krc_handshake SOURCES test_krc_handshake.cpp LIBS incontact_krc LABELS port)
endif()
if(TARGET incontact_krc)
  incontact_add_test(test_port_krc_strategies SOURCES test_krc_strategies.cpp LIBS incontact_krc LABELS port)
endif()
if(TARGET incontact_krc AND TARGET incontact)
  # The project's KUKA-like remotes against `incontact robot`, two processes over loopback UDP;
  # one end-to-end pair at a time (RESOURCE_LOCK fri_realtime, shared with the other pairs).
  add_executable(sample_remote sample_remote.cpp)
  target_link_libraries(sample_remote PRIVATE incontact::port incontact_warnings)
  add_executable(test_port_sample_remotes test_sample_remotes.cpp)
  target_link_libraries(test_port_sample_remotes PRIVATE incontact_host GTest::gtest GTest::gtest_main incontact_warnings)
  target_compile_definitions(test_port_sample_remotes PRIVATE
    INCONTACT_CLI="$<TARGET_FILE:incontact>" INCONTACT_SAMPLE_REMOTE="$<TARGET_FILE:sample_remote>")
  add_dependencies(test_port_sample_remotes incontact sample_remote)
  gtest_discover_tests(test_port_sample_remotes DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "port+slow" RESOURCE_LOCK fri_realtime)
endif()
