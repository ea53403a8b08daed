# Cortex-M4F, single-precision FPU (fpv4-sp-d16), run on QEMU's mps2-an386.
set(INCONTACT_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(INCONTACT_BOARD mps2-an386)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
