# Host side of the on-target tests: the golden generator, and `incontact export` end to end
# (bit-identical step from the exported header). The firmware itself is firmware/ (cross
# presets only); toolchain/target/make-golden.sh feeds it from this build.
set(target_models_dir ${PROJECT_SOURCE_DIR}/fixtures/golden/target)
# What `incontact experiment button|handle` trains and reproduces (toolchain/golden.sh): the
# skills replayed through contact on target, the button's also the board firmware's skill.
set(experiments_dir ${PROJECT_SOURCE_DIR}/fixtures/golden/experiments)

add_executable(target_golden golden_tool.cpp)
target_include_directories(target_golden PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/tests/core ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(target_golden PRIVATE incontact::core incontact::port incontact_warnings)

if(TARGET incontact)
  set(generated ${CMAKE_CURRENT_BINARY_DIR}/golden)
  set(golden_outputs)
  foreach(cfg n10_float n15_float n15_double n8f6_float n8f6_double button_float button_double handle_float
              handle_double)
    list(APPEND golden_outputs ${generated}/skill_${cfg}.hpp ${generated}/skill_${cfg}.bin ${generated}/skill_${cfg}.fri)
  endforeach()
  add_custom_command(OUTPUT ${golden_outputs} ${generated}/skill_button.model ${generated}/skill_handle.model
    COMMAND ${PROJECT_SOURCE_DIR}/toolchain/target/make-golden.sh $<TARGET_FILE:target_golden>
            $<TARGET_FILE:incontact> ${target_models_dir} ${generated} ${experiments_dir}
    DEPENDS target_golden incontact ${PROJECT_SOURCE_DIR}/toolchain/target/make-golden.sh
            ${target_models_dir}/skill_n10.model ${target_models_dir}/skill_n15.model
            ${target_models_dir}/skill_n8f6.model ${experiments_dir}/button/button.model
            ${experiments_dir}/button/3_default.csv ${experiments_dir}/handle/handle.model
            ${experiments_dir}/handle/handle_default.csv
    COMMENT "incontact export + golden replays of the fixture models and the experiments' reproductions")
  add_custom_target(target_golden_files ALL DEPENDS ${generated}/skill_n15_float.hpp)

  incontact_add_test(target_export_test SOURCES export_test.cpp LIBS incontact::core LABELS target)
  add_dependencies(target_export_test target_golden_files)
  target_include_directories(target_export_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${generated})
  target_compile_definitions(target_export_test PRIVATE INCONTACT_MODELS_DIR="${target_models_dir}"
                                                         INCONTACT_GENERATED_DIR="${generated}")
endif()
