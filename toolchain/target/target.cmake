# Firmware and on-target tests for the cross builds (toolchain/cross/*.cmake).
#   incontact_add_firmware(NAME SOURCES ... [LIBS ...] [NO_GUARD])
#   incontact_add_target_test(NAME FIRMWARE [ICOUNT] [EXPECT_EXIT N] [EXPECT_TEXT RE] [ARGS ...])
set(INCONTACT_TARGET_DIR ${CMAKE_CURRENT_LIST_DIR})

# Every heap entry point of newlib and libstdc++ (size_t = unsigned int on ARM). Linking with
# --wrap=SYM and no __wrap_SYM defined turns any reference into an undefined-symbol error
# (docs/porting.md, "Embedded recipes"). check-no-heap.sh checks the same list with nm.
set(INCONTACT_HEAP_SYMBOLS
  malloc free calloc realloc reallocf memalign aligned_alloc posix_memalign valloc pvalloc
  _malloc_r _free_r _calloc_r _realloc_r _memalign_r _valloc_r _pvalloc_r _sbrk _sbrk_r sbrk
  _Znwj _Znaj _ZdlPv _ZdaPv _ZdlPvj _ZdaPvj
  _ZnwjRKSt9nothrow_t _ZnajRKSt9nothrow_t _ZdlPvRKSt9nothrow_t _ZdaPvRKSt9nothrow_t
  _ZnwjSt11align_val_t _ZnajSt11align_val_t _ZdlPvSt11align_val_t _ZdaPvSt11align_val_t
  _ZdlPvjSt11align_val_t _ZdaPvjSt11align_val_t
  _ZnwjSt11align_val_tRKSt9nothrow_t _ZnajSt11align_val_tRKSt9nothrow_t
  __cxa_allocate_exception __cxa_throw)
list(JOIN INCONTACT_HEAP_SYMBOLS " " INCONTACT_HEAP_SYMBOLS_STRING)
# Linux (aarch64, static glibc: the heap exists): the same entry points (size_t = unsigned
# long) are wrapped by counters (heap_guard_linux.cpp) that a firmware reads around its steps.
set(INCONTACT_HEAP_SYMBOLS_LINUX
  malloc free calloc realloc aligned_alloc posix_memalign memalign valloc pvalloc
  _Znwm _Znam _ZdlPv _ZdaPv _ZdlPvm _ZdaPvm
  _ZnwmRKSt9nothrow_t _ZnamRKSt9nothrow_t _ZdlPvRKSt9nothrow_t _ZdaPvRKSt9nothrow_t
  _ZnwmSt11align_val_t _ZnamSt11align_val_t _ZdlPvSt11align_val_t _ZdaPvSt11align_val_t
  _ZdlPvmSt11align_val_t _ZdaPvmSt11align_val_t)

if(INCONTACT_TARGET_KIND STREQUAL "baremetal")
  add_library(incontact_target_platform OBJECT
    ${INCONTACT_TARGET_DIR}/startup.cpp
    ${INCONTACT_TARGET_DIR}/platform_mps2.cpp
    ${INCONTACT_TARGET_DIR}/arguments.cpp)
else()
  add_library(incontact_target_platform OBJECT
    ${INCONTACT_TARGET_DIR}/platform_linux.cpp
    ${INCONTACT_TARGET_DIR}/heap_guard_linux.cpp
    ${INCONTACT_TARGET_DIR}/arguments.cpp)
endif()
target_include_directories(incontact_target_platform PUBLIC ${INCONTACT_TARGET_DIR})
if(INCONTACT_TARGET_KIND STREQUAL "baremetal")
  target_compile_definitions(incontact_target_platform PUBLIC INCONTACT_TARGET_BAREMETAL=1)
endif()
target_link_libraries(incontact_target_platform PRIVATE incontact_warnings)
# The worst-case stack comes from these (toolchain/target/stack_report.py).
target_compile_options(incontact_target_platform PRIVATE -fcallgraph-info=su)

function(incontact_add_firmware name)
  cmake_parse_arguments(F "NO_GUARD;EXCLUDE_FROM_ALL" "" "SOURCES;LIBS" ${ARGN})
  if(F_EXCLUDE_FROM_ALL)
    add_executable(${name} EXCLUDE_FROM_ALL ${F_SOURCES})
  else()
    add_executable(${name} ${F_SOURCES})
    # `cmake --build DIR --target incontact_firmware` builds every firmware and nothing else.
    if(NOT TARGET incontact_firmware)
      add_custom_target(incontact_firmware)
    endif()
    add_dependencies(incontact_firmware ${name})
  endif()
  set_target_properties(${name} PROPERTIES SUFFIX .elf)
  target_link_libraries(${name} PRIVATE incontact_target_platform ${F_LIBS} incontact_warnings)
  target_compile_options(${name} PRIVATE -fcallgraph-info=su)
  target_link_options(${name} PRIVATE -Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map)
  if(INCONTACT_TARGET_KIND STREQUAL "baremetal")
    target_link_options(${name} PRIVATE -T${INCONTACT_TARGET_DIR}/mps2.ld)
    set_property(TARGET ${name} APPEND PROPERTY LINK_DEPENDS ${INCONTACT_TARGET_DIR}/mps2.ld)
    if(NOT F_NO_GUARD)
      foreach(sym ${INCONTACT_HEAP_SYMBOLS})
        target_link_options(${name} PRIVATE -Wl,--wrap=${sym})
      endforeach()
    endif()
  else()
    foreach(sym ${INCONTACT_HEAP_SYMBOLS_LINUX})
      target_link_options(${name} PRIVATE -Wl,--wrap=${sym})
    endforeach()
  endif()
endfunction()

function(incontact_add_target_test name firmware)
  cmake_parse_arguments(T "ICOUNT" "EXPECT_EXIT;EXPECT_TEXT;TIMEOUT" "ARGS;LABELS" ${ARGN})
  set(runner ${INCONTACT_TARGET_DIR}/run-qemu.sh --machine ${INCONTACT_QEMU_MACHINE})
  if(T_ICOUNT)
    list(APPEND runner --icount)
  endif()
  if(DEFINED T_EXPECT_EXIT)
    list(APPEND runner --expect-exit ${T_EXPECT_EXIT})
  endif()
  if(DEFINED T_EXPECT_TEXT)
    list(APPEND runner --expect-text ${T_EXPECT_TEXT})
  endif()
  add_test(NAME ${name} COMMAND ${runner} $<TARGET_FILE:${firmware}> ${T_ARGS})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT} LABELS "target;${T_LABELS}")
endfunction()

if(INCONTACT_TARGET_KIND STREQUAL "baremetal")
  set(INCONTACT_QEMU_MACHINE ${INCONTACT_BOARD})
else()
  set(INCONTACT_QEMU_MACHINE linux-aarch64)
endif()
