# The Python module `incontact` (docs/python.md): pybind11 over the host runtime (port/host),
# built when Python 3 with numpy and pybind11 are found (Debian: python3-dev, python3-numpy,
# pybind11-dev), installed by `cmake --install` into INCONTACT_PYTHON_INSTALL_DIR (default the
# interpreter's platlib). In the build tree it is build/<preset>/python/incontact*.so with its
# stub incontact.pyi beside it: PYTHONPATH=build/<preset>/python.
# INCONTACT_PYTHON: AUTO (default) builds it when they are found, ON requires them (the golden
# preset: its tests are part of the test command), OFF never.
set(INCONTACT_PYTHON AUTO CACHE STRING "Build the Python module: AUTO, ON (required) or OFF")
set_property(CACHE INCONTACT_PYTHON PROPERTY STRINGS AUTO ON OFF)
if(NOT INCONTACT_PYTHON OR INCONTACT_PYTHON STREQUAL "OFF")
  return()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
if(Python3_FOUND)
  find_package(pybind11 CONFIG)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  if(INCONTACT_PYTHON STREQUAL "AUTO")
    message(STATUS "Python module: not built (needs Python 3 with numpy, and pybind11)")
    return()
  endif()
  message(FATAL_ERROR "INCONTACT_PYTHON=ON needs Python 3 with numpy (python3-dev, python3-numpy) and pybind11 "
                      "(pybind11-dev): toolchain/dev deps; Python3_EXECUTABLE picks the interpreter")
endif()
set(INCONTACT_PYTHON_INSTALL_DIR "${Python3_SITEARCH}" CACHE PATH "Where cmake --install puts the Python module")
message(STATUS "Python module: ${Python3_EXECUTABLE} (${Python3_VERSION}), installs to ${INCONTACT_PYTHON_INSTALL_DIR}")

# The static libraries it wraps go into a shared object: position-independent code (the same
# instructions otherwise, so the executable's results do not move).
set_target_properties(incontact_core incontact_learn incontact_port incontact_host incontact_any_skill
                      incontact_model_export incontact_train incontact_evaluate PROPERTIES POSITION_INDEPENDENT_CODE ON)

# No link-time optimisation: the module runs the libraries' objects exactly as the executable does.
pybind11_add_module(incontact_python MODULE NO_EXTRAS module.cpp arrays.cpp options.cpp)
set_target_properties(incontact_python PROPERTIES OUTPUT_NAME incontact
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(incontact_python PRIVATE incontact_evaluate incontact_any_skill incontact_model_export
                      incontact_train incontact_host incontact_warnings)
target_include_directories(incontact_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_custom_command(TARGET incontact_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/incontact.pyi ${CMAKE_BINARY_DIR}/python/incontact.pyi)
set_property(GLOBAL PROPERTY INCONTACT_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
set_property(GLOBAL PROPERTY INCONTACT_PYTHON_EXECUTABLE ${Python3_EXECUTABLE})

# A component of its own, left out of a plain `cmake --install` (whose --prefix an absolute
# site-packages would ignore): `cmake --install build/golden --component python`.
install(TARGETS incontact_python LIBRARY DESTINATION ${INCONTACT_PYTHON_INSTALL_DIR} COMPONENT python EXCLUDE_FROM_ALL)
install(FILES incontact.pyi DESTINATION ${INCONTACT_PYTHON_INSTALL_DIR} COMPONENT python EXCLUDE_FROM_ALL)
