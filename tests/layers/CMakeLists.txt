# The layer rule (docs/architecture.md): no include from a lower layer to a higher one, checked
# on the source tree by grep; and the check itself must catch planted violations.
add_test(NAME layers_includes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh ${PROJECT_SOURCE_DIR})
add_test(NAME layers_check_catches_violations
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/selftest.sh ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh
                 ${CMAKE_CURRENT_BINARY_DIR}/selftest)
set_tests_properties(layers_includes layers_check_catches_violations PROPERTIES LABELS layers)
