#pragma once
// A3_KERNEL: compile a hot loop for AVX-512, AVX2 and the baseline; the loader picks the best
// one the machine has, so no -march flag is needed. The kernels marked with it do element-wise
// arithmetic, or sums whose order the source fixes (lanes added up in a stated order), and
// a3_core is built with -ffp-contract=off, so every version gives the same bits.

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define A3_KERNEL __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define A3_KERNEL
#endif
