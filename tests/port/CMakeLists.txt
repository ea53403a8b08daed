# incontact::port tests: codec, wire mapping, limits, session, UDP transport; bench_fri.
incontact_add_test(test_port_codec SOURCES test_codec.cpp LIBS incontact::port LABELS port)
incontact_add_test(test_port_wire_map SOURCES test_wire_map.cpp LIBS incontact::port LABELS port)
incontact_add_test(test_port_limits SOURCES test_limits.cpp LIBS incontact::port LABELS port)
incontact_add_test(test_port_session SOURCES test_session.cpp LIBS incontact::port LABELS port)
incontact_add_test(test_port_no_heap SOURCES test_no_heap.cpp LIBS incontact::port incontact_heap_counter LABELS "port;heap")
incontact_add_test(test_port_udp SOURCES test_udp.cpp LIBS incontact::port LABELS port)

if(INCONTACT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(bench_fri bench_fri.cpp)
  target_link_libraries(bench_fri PRIVATE incontact::port benchmark::benchmark incontact_warnings)
endif()
