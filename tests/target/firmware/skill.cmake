# The skill's golden replay per configuration of this target (see skill_replay.cpp): the
# exported model header and the host's golden file, written from a host build by
# toolchain/target/make-golden.sh into INCONTACT_TARGET_GOLDEN_DIR (40-cross.sh does it).
set(INCONTACT_TARGET_GOLDEN_DIR "" CACHE PATH "make-golden.sh output: exported headers and golden replays")
set(golden_dir ${INCONTACT_TARGET_GOLDEN_DIR})
if(NOT EXISTS "${golden_dir}/skill_n15_float.hpp")
  message(STATUS "No skill firmware: configure with -DINCONTACT_TARGET_GOLDEN_DIR=DIR after "
                 "toolchain/target/make-golden.sh (see docs/porting.md)")
  return()
endif()
# n10/n15: the fixture models on random poses (a synthetic press in the middle); button/handle: the golden
# experiments' skills (N = 10 and 15) on their recorded reproductions, through contact with the
# measured wrench (make-golden.sh).
if(INCONTACT_BOARD STREQUAL "mps2-an386")
  set(skill_configs n10_float n15_float button_float handle_float)  # Cortex-M4F: single precision only
elseif(INCONTACT_BOARD STREQUAL "mps2-an500")
  set(skill_configs n15_float n15_double handle_float handle_double)  # Cortex-M7: double FPU
else()
  set(skill_configs n15_float n15_double handle_float handle_double)  # aarch64 Linux
endif()
# The configurations the instruction budget holds for: N = 15, float.
set(budgeted_configs n15_float handle_float)

# Budgets: <= 25k guest instructions per step at N = 15, float, on the M4F (issue 27: the
# worst step of the replays, the handle's through contact included); the painted stack of the
# step loop within INCONTACT_STEP_STACK_BUDGET bytes everywhere.
set(INCONTACT_STEP_STACK_BUDGET 4096 CACHE STRING "bytes of stack the control step may use")
set(INCONTACT_STEP_INSTRUCTION_BUDGET 25000 CACHE STRING "instructions per step, N=15 float on M4F")

# The skill firmware of one configuration (fw_skill_<cfg>, or NAME with the extra definitions).
function(incontact_add_skill_firmware fw cfg)
  incontact_add_firmware(${fw} SOURCES skill_replay.cpp ${PROJECT_SOURCE_DIR}/port/src/codec.cpp
                         LIBS incontact::core)
  target_include_directories(${fw} PRIVATE ${golden_dir} ${PROJECT_SOURCE_DIR}/tests/target ${PROJECT_SOURCE_DIR}/port/include)
  target_compile_definitions(${fw} PRIVATE INCONTACT_EXPORTED_HEADER="skill_${cfg}.hpp"
                                           INCONTACT_EXPORTED_NAME=skill_${cfg} ${ARGN})
  if(INCONTACT_TARGET_KIND STREQUAL "baremetal")
    # Boot copies the flash model through the stack once (load_from_flash): 64 KiB of stack.
    target_link_options(${fw} PRIVATE -Wl,--defsym=__stack_size=0x10000)
  endif()
endfunction()

foreach(cfg ${skill_configs})
  set(fw fw_skill_${cfg})
  # The FRI codec and session of port/ (incontact_port itself is a host library: it has the
  # POSIX UDP transport); the session and the skill client are header-only.
  incontact_add_skill_firmware(${fw} ${cfg})
  set(budget max_step_stack=${INCONTACT_STEP_STACK_BUDGET})
  if(INCONTACT_BOARD STREQUAL "mps2-an386" AND cfg IN_LIST budgeted_configs)
    list(APPEND budget max_instructions=${INCONTACT_STEP_INSTRUCTION_BUDGET})
  endif()
  incontact_add_target_test(target.skill_${cfg} ${fw} ICOUNT EXPECT_EXIT 0
    EXPECT_TEXT "skill_${cfg}: golden replay passed"
    ARGS ${golden_dir}/skill_${cfg}.bin fri=${golden_dir}/skill_${cfg}.fri ${budget})
  incontact_add_no_heap_test(${fw})
endforeach()

# Linux has a heap (static glibc): the replay counts every call into it during the steps and
# fails on any. The same firmware with a step that allocates must fail on exactly that.
if(NOT INCONTACT_TARGET_KIND STREQUAL "baremetal")
  incontact_add_skill_firmware(fw_heap_step_violation n15_float INCONTACT_ALLOCATE_IN_STEP)
  incontact_add_target_test(target.heap_counter_catches_an_allocating_step fw_heap_step_violation EXPECT_EXIT 1
    EXPECT_TEXT "BUDGET heap calls during the steps [0-9]+ > 0"
    ARGS ${golden_dir}/skill_n15_float.bin fri=${golden_dir}/skill_n15_float.fri)
endif()
