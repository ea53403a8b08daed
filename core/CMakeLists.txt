# incontact::core: the no-heap library (Eigen fixed-size only, no exceptions, no RTTI).
add_library(incontact_core STATIC
  src/model_text.cpp
  src/model_text_write.cpp
)
add_library(incontact::core ALIAS incontact_core)
set_target_properties(incontact_core PROPERTIES EXPORT_NAME core)
target_include_directories(incontact_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(incontact_core PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:incontact_warnings>)
target_compile_features(incontact_core PUBLIC cxx_std_17)
target_compile_options(incontact_core PRIVATE -fno-exceptions -fno-rtti)

install(TARGETS incontact_core EXPORT incontactTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/incontact DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# Offline learning (host-side, caller-provided fixed-capacity storage) in its own library.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/learn/CMakeLists.txt)
  add_subdirectory(learn)
endif()
