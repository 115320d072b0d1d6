/* Linker script of the dangerzone target images on the Arm MPS2+ AN500 (Cortex-M7), the board
 * qemu-system-arm -M mps2-an500 emulates: code memory (read as flash) 4 MiB at 0x00000000, SRAM
 * 4 MiB at 0x20000000. Image budget (docs/target-build.md): <= 1 MiB flash, <= 256 KiB RAM; the
 * regions below are the budget, not the board, so an over-budget image fails to link.
 * RAM layout: .data, .bss, then the main stack (.stack, DZ_STACK_SIZE, painted by the start-up
 * code and read back for the high-water mark). No heap: there is no heap section and no _sbrk. */
ENTRY(dz_reset_handler)

DZ_STACK_SIZE = DEFINED(DZ_STACK_SIZE) ? DZ_STACK_SIZE : 0x4000;   /* 16 KiB: static bound ~10.7 KiB */

MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 1024K
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 256K
}

SECTIONS
{
  .isr_vector : ALIGN(4)
  {
    KEEP(*(.isr_vector))
  } > FLASH

  .text : ALIGN(4)
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    *(.glue_7) *(.glue_7t) *(.eh_frame)
    . = ALIGN(4);
  } > FLASH

  /* -fno-exceptions: no unwind tables are needed; libgcc's may still bring an index. */
  .ARM.exidx : ALIGN(4)
  {
    __exidx_start = .;
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > FLASH

  .init_array : ALIGN(4)
  {
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH

  .data : ALIGN(8)
  {
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(8);
    __data_end = .;
  } > RAM AT > FLASH
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(8)
  {
    __bss_start = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(8);
    __bss_end = .;
  } > RAM

  .stack (NOLOAD) : ALIGN(8)
  {
    __stack_bottom = .;
    . = . + DZ_STACK_SIZE;
    . = ALIGN(8);
    __stack_top = .;
  } > RAM

  /DISCARD/ : { *(.ARM.attributes.discard) }
}

ASSERT(__stack_top <= ORIGIN(RAM) + LENGTH(RAM), "RAM budget (256 KiB) exceeded")
