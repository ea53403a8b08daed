# Figures of README.md and the docs against the committed records that hold them
# (tests/docs/figures.txt), and the check itself catching a changed record and a new figure.
find_program(INCONTACT_DOCS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT INCONTACT_DOCS_PYTHON)
  return()
endif()
add_test(NAME docs_figures COMMAND ${INCONTACT_DOCS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_figures.py ${PROJECT_SOURCE_DIR})
add_test(NAME docs_figures_check_catches_changes
         COMMAND ${INCONTACT_DOCS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_figures.py ${PROJECT_SOURCE_DIR}
                 --selftest ${CMAKE_CURRENT_BINARY_DIR}/selftest)
set_tests_properties(docs_figures docs_figures_check_catches_changes PROPERTIES LABELS docs)
