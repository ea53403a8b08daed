# On-target tests of the cross presets (m4f, m7, aarch64): firmware run under QEMU by ctest.
# Added by the top-level CMakeLists.txt when cross-compiling; the host side is ../CMakeLists.txt.
include(${PROJECT_SOURCE_DIR}/toolchain/target/target.cmake)
set(RUN ${PROJECT_SOURCE_DIR}/toolchain/target/run-qemu.sh)

# --- Toolchain probe: startup, FPU, semihosting, exit codes, fault paths -----------------
incontact_add_firmware(fw_probe SOURCES probe.cpp LIBS incontact::core)
incontact_add_target_test(target.probe fw_probe EXPECT_EXIT 0 EXPECT_TEXT "probe: all checks passed")
incontact_add_target_test(target.probe.exit_code fw_probe EXPECT_EXIT 37 ARGS exit 37)
incontact_add_target_test(target.probe.copy_file fw_probe EXPECT_EXIT 0
  EXPECT_TEXT "copied [0-9]+ bytes, read back"
  ARGS copy ${CMAKE_CURRENT_SOURCE_DIR}/probe.cpp ${CMAKE_CURRENT_BINARY_DIR}/probe_copy.txt)
if(INCONTACT_TARGET_KIND STREQUAL "baremetal")
  incontact_add_target_test(target.probe.fault fw_probe EXPECT_EXIT 124
    EXPECT_TEXT "FAULT UsageFault CFSR=0x02000000" ARGS fault)
  incontact_add_target_test(target.probe.assert fw_probe EXPECT_EXIT 126
    EXPECT_TEXT "ASSERT probe.cpp" ARGS assert)
  incontact_add_target_test(target.probe.stack_overflow fw_probe EXPECT_EXIT 122
    EXPECT_TEXT "FAULT MemManage" ARGS overflow)

  # --- No heap: the guard must reject a deliberate allocation (malloc and operator new) ----
  incontact_add_firmware(fw_heap_violation_malloc EXCLUDE_FROM_ALL SOURCES heap_violation.cpp)
  incontact_add_firmware(fw_heap_violation_new EXCLUDE_FROM_ALL SOURCES heap_violation.cpp)
  target_compile_definitions(fw_heap_violation_new PRIVATE INCONTACT_VIOLATE_WITH_NEW)
  foreach(kind malloc new)
    set(sym malloc)
    if(kind STREQUAL "new")
      set(sym _Znwj)
    endif()
    add_test(NAME target.heap_guard_rejects_${kind}
      COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target fw_heap_violation_${kind})
    # Passes only on the guard's own error (an undefined __wrap_ symbol), not on any failure.
    set_tests_properties(target.heap_guard_rejects_${kind} PROPERTIES LABELS target
      RESOURCE_LOCK build_tree PASS_REGULAR_EXPRESSION "undefined reference to `__wrap_${sym}'")
  endforeach()
endif()

# nm on every firmware that must be heap-free.
function(incontact_add_no_heap_test firmware)
  if(INCONTACT_TARGET_KIND STREQUAL "baremetal")
    add_test(NAME target.no_heap_symbols.${firmware}
      COMMAND ${PROJECT_SOURCE_DIR}/toolchain/target/check-no-heap.sh ${CMAKE_NM_TARGET}
              $<TARGET_FILE:${firmware}> ${INCONTACT_HEAP_SYMBOLS})
    set_tests_properties(target.no_heap_symbols.${firmware} PROPERTIES LABELS target)
  endif()
endfunction()
incontact_add_no_heap_test(fw_probe)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/skill.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/skill.cmake)
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/fri_board.cmake)
