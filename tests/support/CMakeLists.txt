# Test support shared by every area: the counting heap interposer.
add_library(incontact_heap_counter STATIC heap_counter.cpp)
target_include_directories(incontact_heap_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(incontact_heap_counter PUBLIC ${CMAKE_DL_LIBS})
