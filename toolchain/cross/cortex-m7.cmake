# Cortex-M7 with the double-precision FPU (fpv5-d16), run on QEMU's mps2-an500.
set(INCONTACT_CPU_FLAGS "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
set(INCONTACT_BOARD mps2-an500)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
