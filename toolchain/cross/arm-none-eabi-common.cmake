# Shared by the bare-metal Cortex-M toolchain files (docs/porting.md, "Embedded recipes").
# The including file sets INCONTACT_CPU_FLAGS and INCONTACT_BOARD before including this one.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_AR arm-none-eabi-ar)
set(CMAKE_RANLIB arm-none-eabi-ranlib)
set(CMAKE_SIZE arm-none-eabi-size CACHE FILEPATH "size tool of the target")
set(CMAKE_NM_TARGET arm-none-eabi-nm CACHE FILEPATH "nm of the target")
# try_compile links a static library: there is no startup code before toolchain/target/.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# -ffp-contract=off and no SIMD, like the host's golden preset: the on-target results are
# compared with the host's golden outputs.
set(INCONTACT_TARGET_FLAGS
  "${INCONTACT_CPU_FLAGS} -ffp-contract=off -DEIGEN_DONT_VECTORIZE -ffunction-sections -fdata-sections -fno-common")
# No exceptions, no RTTI, no guard variables, no atexit registration: nothing that needs a heap.
set(CMAKE_C_FLAGS_INIT "${INCONTACT_TARGET_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT
  "${INCONTACT_TARGET_FLAGS} -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit")
set(CMAKE_ASM_FLAGS_INIT "${INCONTACT_CPU_FLAGS}")
# -O2, not -Os: with Eigen -Os doubled the instructions per step (docs/porting.md).
set(CMAKE_C_FLAGS_RELEASE_INIT "-O2 -DNDEBUG")
set(CMAKE_CXX_FLAGS_RELEASE_INIT "-O2 -DNDEBUG")
set(CMAKE_EXE_LINKER_FLAGS_INIT
  "${INCONTACT_CPU_FLAGS} --specs=nano.specs -nostartfiles -Wl,--gc-sections")

# Headers (Eigen) come from the host; libraries and programs never do.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)

set(INCONTACT_TARGET_KIND baremetal CACHE STRING "baremetal (MPS2 under qemu-system-arm) or linux")
set(INCONTACT_BOARD ${INCONTACT_BOARD} CACHE STRING "QEMU machine the firmware runs on")
