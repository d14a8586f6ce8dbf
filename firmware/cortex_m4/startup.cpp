// SPDX-License-Identifier: MIT
// Reset handler and vector table of the bare-metal program: initialise .data and .bss, run
// static constructors, enable the FPU (the code is built for -mfloat-abi=hard), then run the
// control loop (firmware_main). Linked with -nostartfiles: this replaces newlib's crt0.
#include <cstdint>

extern "C" {
// Provided by cortex_m4.ld.
extern std::uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
using InitFunction = void (*)();
extern InitFunction __init_array_start[], __init_array_end[];

[[noreturn]] void firmware_main();
void reset_handler();
void default_handler();
}

namespace {
using Handler = void (*)();

// The first 16 entries of the Cortex-M vector table (the device interrupts that follow are
// unused here and left out).
struct VectorTable {
    const void* initial_stack;
    Handler handlers[15];
};

volatile std::uint32_t& cpacr() { return *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u); }
}  // namespace

extern "C" void default_handler() {
    for (;;) {
    }
}

extern "C" void reset_handler() {
    // The FPU must be on before any floating-point instruction: grant CP10/CP11 full access.
    cpacr() = cpacr() | (0xFu << 20);
    asm volatile("dsb\n\tisb" ::: "memory");

    const std::uint32_t* src = &_sidata;
    for (std::uint32_t* dst = &_sdata; dst < &_edata;) *dst++ = *src++;
    for (std::uint32_t* dst = &_sbss; dst < &_ebss;) *dst++ = 0;
    for (InitFunction* f = __init_array_start; f < __init_array_end; ++f) (*f)();

    firmware_main();
}

// Reset, NMI, HardFault, MemManage, BusFault, UsageFault, 4 reserved, SVCall, DebugMonitor,
// reserved, PendSV, SysTick.
[[gnu::section(".isr_vector"), gnu::used]] const VectorTable vector_table{
    &_estack,
    {reset_handler, default_handler, default_handler, default_handler, default_handler, default_handler, nullptr,
     nullptr, nullptr, nullptr, default_handler, default_handler, nullptr, default_handler, default_handler}};
