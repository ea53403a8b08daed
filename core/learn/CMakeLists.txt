# incontact::learn: offline training from demonstrations (host-side, but core rules: no heap,
# no exceptions, caller-provided fixed-capacity storage, fixed-size Eigen only).
add_library(incontact_learn STATIC
  src/demo_csv.cpp
  src/duration_fit.cpp
  src/contact_em.cpp
)
add_library(incontact::learn ALIAS incontact_learn)
set_target_properties(incontact_learn PROPERTIES EXPORT_NAME learn)
target_include_directories(incontact_learn PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(incontact_learn PUBLIC incontact_core PRIVATE $<BUILD_INTERFACE:incontact_warnings>)
target_compile_features(incontact_learn PUBLIC cxx_std_17)
target_compile_options(incontact_learn PRIVATE -fno-exceptions -fno-rtti)

include(GNUInstallDirs)
install(TARGETS incontact_learn EXPORT incontactTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/incontact DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
