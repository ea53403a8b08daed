# The Python module's tests (pytest, Debian python3-pytest): bit identity with the `incontact`
# executable, bad input, the GIL, reference counts, `incontact evaluate` and its plot. Only where
# the module is built.
if(NOT TARGET incontact_python OR NOT TARGET incontact)
  return()
endif()
get_property(python_dir GLOBAL PROPERTY INCONTACT_PYTHON_DIR)
get_property(python GLOBAL PROPERTY INCONTACT_PYTHON_EXECUTABLE)
execute_process(COMMAND ${python} -c "import pytest" RESULT_VARIABLE no_pytest OUTPUT_QUIET ERROR_QUIET)
if(no_pytest)
  message(FATAL_ERROR "${python} has no pytest: apt-get install python3-pytest (toolchain/dev deps)")
endif()
set(env "PYTHONPATH=${python_dir}" "INCONTACT_CLI=$<TARGET_FILE:incontact>" "INCONTACT_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
        "MPLBACKEND=Agg")
# One ctest entry per file, so that ctest -j runs them side by side.
foreach(file test_bit_identity test_bad_input test_gil_and_references test_model test_evaluate)
  add_test(NAME python_${file}
           COMMAND ${python} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${file}.py
                   --basetemp=${CMAKE_CURRENT_BINARY_DIR}/${file})
  set_tests_properties(python_${file} PROPERTIES ENVIRONMENT "${env}" LABELS python)
endforeach()
# The example of docs/python.md writes its figure.
add_test(NAME python_example_inspect_skill
         COMMAND ${python} ${PROJECT_SOURCE_DIR}/docs/examples/inspect_skill.py ${CMAKE_CURRENT_BINARY_DIR}/inspect_skill.png)
set_tests_properties(python_example_inspect_skill PROPERTIES ENVIRONMENT "${env}" LABELS python)
# `cmake --install --component python` puts an importable module and its stubs in
# INCONTACT_PYTHON_INSTALL_DIR (here under a DESTDIR, not into the system).
add_test(NAME python_install
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install
                 ${INCONTACT_PYTHON_INSTALL_DIR} ${python})
set_tests_properties(python_install PROPERTIES LABELS python)
