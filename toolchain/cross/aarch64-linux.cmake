# aarch64 Linux (Debian's g++-aarch64-linux-gnu), static programs run by qemu-aarch64.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_SIZE aarch64-linux-gnu-size CACHE FILEPATH "size tool of the target")
set(CMAKE_NM_TARGET aarch64-linux-gnu-nm CACHE FILEPATH "nm of the target")
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
# -ffp-contract=off and no SIMD, like the host's golden preset the results are compared with.
set(CMAKE_C_FLAGS_INIT "-ffp-contract=off -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT
  "-ffp-contract=off -DEIGEN_DONT_VECTORIZE -fno-exceptions -fno-rtti -ffunction-sections -fdata-sections")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-static -Wl,--gc-sections")
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64 CACHE STRING "runs the target's programs")
set(INCONTACT_TARGET_KIND linux CACHE STRING "baremetal (MPS2 under qemu-system-arm) or linux")
