# Test support shared by every area: the counting heap interposer.
add_library(incontact_heap_counter STATIC heap_counter.cpp)
target_include_directories(incontact_heap_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(incontact_heap_counter PUBLIC ${CMAKE_DL_LIBS})

# The platform check of the real-time tests (realtime_platform.hpp).
find_package(Threads REQUIRED)
add_library(incontact_realtime_platform INTERFACE)
target_include_directories(incontact_realtime_platform INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(incontact_realtime_platform INTERFACE Threads::Threads)
