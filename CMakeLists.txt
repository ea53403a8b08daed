cmake_minimum_required(VERSION 3.25)
project(incontact VERSION 0.1.0 LANGUAGES C CXX)

# C++17 without GNU extensions: with gnu++17 Eigen's blocked paths use alloca
# (docs/porting.md, "Embedded recipes").
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(INCONTACT_HOST "Build the host parts (port, the application, sim); OFF: cross builds" ON)
option(INCONTACT_BUILD_TESTS "Build the tests" ON)
option(INCONTACT_BUILD_BENCH "Build the benchmarks" ON)
# INCONTACT_SIM=OFF: core, learn, port, the host runtime and the application (controller,
# export, train, replay) without ODE: no find of ODE, no simulator test (preset nosim).
option(INCONTACT_SIM "Build the ODE simulator, the experiments and their subcommands" ON)
# INCONTACT_APP=OFF: not even the host runtime (the sanitizer presets: core, learn, port only;
# with INCONTACT_SIM the simulator and the simulated KRC without the experiments and their
# subcommands: preset fuzz, for the KRC's fuzz target).
option(INCONTACT_APP "Build the host runtime and the incontact executable (port/host, port/app)" ON)
option(INCONTACT_FUZZ "Build the libFuzzer targets (clang only)" OFF)

include(GNUInstallDirs)  # before any target uses CMAKE_INSTALL_INCLUDEDIR in its install interface
include(toolchain/cmake/warnings.cmake)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_subdirectory(core)
if(INCONTACT_HOST)
  add_subdirectory(port)
  if(INCONTACT_SIM)
    add_subdirectory(sim)
  endif()
  if(INCONTACT_APP)
    incontact_add_cli()  # the `incontact` executable, once every folder has added its subcommands
  endif()
endif()
if(INCONTACT_BUILD_TESTS OR INCONTACT_FUZZ OR INCONTACT_BUILD_BENCH)
  include(CTest)
  add_subdirectory(tests)
endif()
# Cross builds (toolchain/cross/, presets m4f, m7, aarch64): test firmware run under QEMU.
if(CMAKE_CROSSCOMPILING)
  enable_testing()
  add_subdirectory(tests/target/firmware)
endif()

# Install and package config: find_package(incontact) from an install prefix.
include(CMakePackageConfigHelpers)
install(EXPORT incontactTargets NAMESPACE incontact::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/incontact)
configure_package_config_file(toolchain/cmake/incontactConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/incontactConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/incontact)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/incontactConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/incontactConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/incontactConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/incontact)
