/* QEMU's mps2-an386: 4 MB of SSRAM at 0 (QEMU loads the ELF's sections there, .data initialized). */
ENTRY(reset_handler)
MEMORY { RAM (rwx) : ORIGIN = 0x00000000, LENGTH = 0x00400000 }
SECTIONS {
  .vectors : { KEEP(*(.vectors)) } > RAM
  .text : { *(.text*) *(.rodata*) } > RAM
  .ARM.exidx : { *(.ARM.exidx*) } > RAM
  .data : { *(.data*) } > RAM
  .bss (NOLOAD) : { . = ALIGN(4); __bss_start__ = .; *(.bss*) *(COMMON) . = ALIGN(4); __bss_end__ = .; } > RAM
  end = .;
  __stack_top = ORIGIN(RAM) + LENGTH(RAM);
}
