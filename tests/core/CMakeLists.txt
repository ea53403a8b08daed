# Core unit and property tests.
set(core_test_includes ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/tests/support)
incontact_add_test(core_forward_filter_test SOURCES forward_filter_test.cpp LIBS incontact::core LABELS core)
target_include_directories(core_forward_filter_test PRIVATE ${core_test_includes})
incontact_add_test(core_regression_test SOURCES regression_test.cpp LIBS incontact::core LABELS core)
target_include_directories(core_regression_test PRIVATE ${core_test_includes})
incontact_add_test(core_model_file_test SOURCES model_file_test.cpp LIBS incontact::core LABELS core)
target_include_directories(core_model_file_test PRIVATE ${core_test_includes})
