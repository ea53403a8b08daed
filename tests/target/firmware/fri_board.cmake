# Hardware in the loop without hardware (docs/porting.md, "Hardware in the loop"): the FRI
# remote on the target closes the loop with `incontact robot` on the host. On the boards the
# firmware fri_board.cpp (the button model exported into flash, the board's Ethernet); on
# aarch64 Linux the board's own `incontact controller` under qemu-aarch64. Test hil.press (label
# hil, stage toolchain/test.d/45-hil.sh) presses the button once; `toolchain/dev hil` compares
# a few seeds with the host controller. INCONTACT_HOST_CLI: the host's `incontact` (robot).
set(INCONTACT_HOST_CLI "" CACHE FILEPATH "the host's incontact executable, for `incontact robot` in the hil tests")
set(hil_dir ${INCONTACT_TARGET_GOLDEN_DIR})
set(hil_model ${hil_dir}/skill_button.model)
set(hil_press ${PROJECT_SOURCE_DIR}/toolchain/target/hil-press.sh)

function(incontact_add_hil_test name)
  if(INCONTACT_HOST_CLI STREQUAL "")
    return()
  endif()
  add_test(NAME ${name} COMMAND ${hil_press} ${INCONTACT_HOST_CLI} ${hil_model} ${ARGN})
  # Real time: one at a time, never beside another closed loop; 77 = the platform did not hold.
  set_tests_properties(${name} PROPERTIES LABELS "target;hil" TIMEOUT 180 SKIP_RETURN_CODE 77
                       RUN_SERIAL TRUE RESOURCE_LOCK realtime_loop
                       ENVIRONMENT HIL_RESULT=${CMAKE_BINARY_DIR}/hil/${name}.txt)  # proof_table.py --closed-loop
endfunction()

if(NOT EXISTS ${hil_model})
  return()
endif()
if(INCONTACT_TARGET_KIND STREQUAL "baremetal")
  if(INCONTACT_BOARD STREQUAL "mps2-an500")
    set(scalar double)   # the M7's FPU is double precision, as the host controller
  else()
    set(scalar float)    # the M4F: single precision only
  endif()
  set(fw fw_fri_board_button_${scalar})
  incontact_add_firmware(${fw} SOURCES fri_board.cpp ${PROJECT_SOURCE_DIR}/port/src/codec.cpp
                         ${INCONTACT_TARGET_DIR}/lan9118.cpp LIBS incontact::core)
  target_include_directories(${fw} PRIVATE ${hil_dir} ${PROJECT_SOURCE_DIR}/port/include)
  if(INCONTACT_BOARD STREQUAL "mps2-an500")
    target_compile_definitions(${fw} PRIVATE INCONTACT_MPS2_AN500)  # lan9118.cpp: where the NIC is
  endif()
  target_compile_definitions(${fw} PRIVATE INCONTACT_EXPORTED_HEADER="skill_button_${scalar}.hpp"
                                           INCONTACT_EXPORTED_NAME=skill_button_${scalar})
  target_link_options(${fw} PRIVATE -Wl,--defsym=__stack_size=0x10000)  # load_from_flash, as skill.cmake
  incontact_add_no_heap_test(${fw})
  # Beside the firmware: the model it was exported from (board-remote.sh checks --model against
  # it) and its launcher, a remote command line for `incontact experiment --remote`.
  add_custom_command(TARGET ${fw} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy ${hil_model} $<TARGET_FILE:${fw}>.model)
  set(launcher ${CMAKE_BINARY_DIR}/bin/fri-board-button)
  file(CONFIGURE OUTPUT ${launcher} CONTENT
    "#!/bin/sh\n# ${fw} on ${INCONTACT_BOARD} as the FRI remote (toolchain/target/board-remote.sh).\nexec ${PROJECT_SOURCE_DIR}/toolchain/target/board-remote.sh --machine ${INCONTACT_BOARD} ${CMAKE_CURRENT_BINARY_DIR}/${fw}.elf \"$@\"\n")
  file(CHMOD ${launcher} PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  incontact_add_hil_test(hil.press ${launcher})
elseif(TARGET incontact)
  incontact_add_hil_test(hil.press ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:incontact> controller)
endif()
