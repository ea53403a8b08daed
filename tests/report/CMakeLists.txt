# The report scripts (toolchain/report) with Debian's python3 and matplotlib, as `incontact
# campaign` runs them.
find_program(INCONTACT_REPORT_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT INCONTACT_REPORT_PYTHON)
  return()
endif()
add_test(NAME report_campaign_plots
         COMMAND ${INCONTACT_REPORT_PYTHON} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign_plots.py --basetemp=${CMAKE_CURRENT_BINARY_DIR}/tmp)
set_tests_properties(report_campaign_plots PROPERTIES LABELS report
                     ENVIRONMENT "INCONTACT_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
add_test(NAME report_demo_floor
         COMMAND ${INCONTACT_REPORT_PYTHON} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_demo_floor.py --basetemp=${CMAKE_CURRENT_BINARY_DIR}/floor)
set_tests_properties(report_demo_floor PROPERTIES LABELS report
                     ENVIRONMENT "INCONTACT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
add_test(NAME report_force_order
         COMMAND ${INCONTACT_REPORT_PYTHON} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_force_order.py --basetemp=${CMAKE_CURRENT_BINARY_DIR}/order)
set_tests_properties(report_force_order PROPERTIES LABELS report
                     ENVIRONMENT "INCONTACT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
