# Host side of the on-target tests: the golden generator, and `incontact export` end to end
# (bit-identical step from the exported header). The firmware itself is firmware/ (cross
# presets only); toolchain/target/make-golden.sh feeds it from this build.
set(target_models_dir ${PROJECT_SOURCE_DIR}/fixtures/golden/target)
# What `incontact experiment button` trains from fixtures/demos/button: the board firmware's skill.
set(button_model ${PROJECT_SOURCE_DIR}/fixtures/golden/experiments/button/button.model)

add_executable(target_golden golden_tool.cpp)
target_include_directories(target_golden PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/tests/core ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(target_golden PRIVATE incontact::core incontact::port incontact_warnings)

if(TARGET incontact)
  set(generated ${CMAKE_CURRENT_BINARY_DIR}/golden)
  add_custom_command(OUTPUT ${generated}/skill_n10_float.hpp ${generated}/skill_n15_float.hpp
                            ${generated}/skill_n15_double.hpp ${generated}/skill_n10_float.bin
                            ${generated}/skill_n15_float.bin ${generated}/skill_n15_double.bin
                            ${generated}/skill_n10_float.fri ${generated}/skill_n15_float.fri
                            ${generated}/skill_n15_double.fri
                            ${generated}/skill_n8f6_float.hpp ${generated}/skill_n8f6_double.hpp
                            ${generated}/skill_n8f6_float.bin ${generated}/skill_n8f6_double.bin
                            ${generated}/skill_button_float.hpp ${generated}/skill_button_double.hpp
                            ${generated}/skill_button.model
    COMMAND ${PROJECT_SOURCE_DIR}/toolchain/target/make-golden.sh $<TARGET_FILE:target_golden>
            $<TARGET_FILE:incontact> ${target_models_dir} ${generated} ${button_model}
    DEPENDS target_golden incontact ${PROJECT_SOURCE_DIR}/toolchain/target/make-golden.sh
            ${target_models_dir}/skill_n10.model ${target_models_dir}/skill_n15.model
            ${target_models_dir}/skill_n8f6.model ${button_model}
    COMMENT "incontact export + golden replays of the fixture models")
  add_custom_target(target_golden_files ALL DEPENDS ${generated}/skill_n15_float.hpp)

  incontact_add_test(target_export_test SOURCES export_test.cpp LIBS incontact::core LABELS target)
  add_dependencies(target_export_test target_golden_files)
  target_include_directories(target_export_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${generated})
  target_compile_definitions(target_export_test PRIVATE INCONTACT_MODELS_DIR="${target_models_dir}"
                                                         INCONTACT_GENERATED_DIR="${generated}")
endif()
