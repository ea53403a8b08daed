/* MPS2 (AN386 Cortex-M4, AN500 Cortex-M7) under QEMU: 4 MiB at 0x0 used as flash, 4 MiB at
   0x20000000 as RAM (docs/porting.md). The program stack (PSP) sits at the bottom
   of RAM above an MPU guard (startup.cpp), so an overflow faults instead of silently
   corrupting .bss; exceptions run on their own small handler stack (MSP).
   No heap section and no `end` symbol: nothing may allocate (see target.cmake, the link guard). */
ENTRY(Reset_Handler)

__stack_size = DEFINED(__stack_size) ? __stack_size : 0x4000;
__handler_stack_size = 0x800;

MEMORY
{
  FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 4M
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 4M
}

SECTIONS
{
  .isr_vector : { KEEP(*(.isr_vector)) } > FLASH

  .text : {
    *(.text .text.*)
    KEEP(*(.init)) KEEP(*(.fini))
  } > FLASH

  .rodata : { *(.rodata .rodata.*) } > FLASH

  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx : {
    __exidx_start = .;
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > FLASH

  .init_array : ALIGN(4) {
    __preinit_array_start = .; KEEP(*(.preinit_array)) __preinit_array_end = .;
    __init_array_start = .; KEEP(*(SORT(.init_array.*))) KEEP(*(.init_array)) __init_array_end = .;
    __fini_array_start = .; KEEP(*(SORT(.fini_array.*))) KEEP(*(.fini_array)) __fini_array_end = .;
  } > FLASH

  .stack (NOLOAD) : ALIGN(8) {
    __stack_bottom = .;
    . += __stack_size;
    . = ALIGN(8);
    __stack_top = .;
  } > RAM

  .handler_stack (NOLOAD) : ALIGN(8) {
    . += __handler_stack_size;
    __handler_stack_top = .;
  } > RAM

  .data : ALIGN(8) {
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(8);
    __data_end = .;
  } > RAM AT > FLASH
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(8) {
    __bss_start = .;
    *(.bss .bss.*) *(COMMON)
    . = ALIGN(8);
    __bss_end = .;
  } > RAM

  /DISCARD/ : { *(.note.GNU-stack) }
}
