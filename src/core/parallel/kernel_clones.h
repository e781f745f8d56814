#pragma once
// A hot loop compiled for AVX-512 (x86-64-v4), AVX2 (x86-64-v3) and the baseline, called
// through the clone the process chose: the best the machine runs, or the one the A3_KERNEL
// environment variable names, or the one a test sets. No -march flag is needed. The kernels
// so built do element-wise arithmetic, or sums whose order the source fixes (lanes added up
// in a stated order), and a3_core is built with -ffp-contract=off, so every clone gives the
// same bits (tests/core/parallel/kernel_clones_test.cpp compares them).
//
// A kernel is written once, as a body marked A3_KERNEL_BODY (always inlined, so that it is
// compiled for the instruction set of each function it is inlined into); then
// A3_KERNEL_CLONES(name, body) defines the clones name##ForV4, name##ForV3 and
// name##ForBaseline (the body under those targets) and name(args…), which calls the chosen
// one. Clones for v4 and v3 are built by GCC on x86-64 Linux; elsewhere name calls the
// baseline alone.

namespace a3 {

enum class KernelClone { kBaseline, kV3, kV4 };

/// "baseline", "v3" or "v4": the values A3_KERNEL takes.
const char* kernelCloneName(KernelClone clone);
/// True if this build has the clone and this machine can run it (the baseline always).
bool kernelCloneAvailable(KernelClone clone);
/// The clone the kernels call. At first use: A3_KERNEL (v4, v3 or baseline) if it is set and
/// available, else the best available one; an unknown or unavailable value is ignored.
KernelClone kernelClone();
/// Makes the kernels call `clone` from now on (not while an evaluation runs on another
/// thread). Returns false, and changes nothing, when it is not available.
bool setKernelClone(KernelClone clone);

}  // namespace a3

namespace a3::detail {
// A kernel's parameter types as its clones take them: pointers __restrict, as in its body (the
// body's own __restrict does not survive every inlining, and without it some loops are not
// vectorized).
template <class T>
struct Restricted {
  using type = T;
};
template <class T>
struct Restricted<T*> {
  using type = T* __restrict;
};
}  // namespace a3::detail

// One clone: the body compiled with the given attributes (a target), a function of its own as
// target_clones would make it.
#define A3_KERNEL_CLONE(name, body, ...)                                                          \
  template <class... Args>                                                                        \
  __attribute__((__VA_ARGS__)) auto name(typename ::a3::detail::Restricted<Args>::type... args) { \
    return body(args...);                                                                         \
  }

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define A3_KERNEL_CLONES_BUILT 1
#define A3_KERNEL_BODY [[gnu::always_inline]] inline
#define A3_KERNEL_CLONES(name, body)                                     \
  A3_KERNEL_CLONE(name##ForV4, body, noinline, target("arch=x86-64-v4")) \
  A3_KERNEL_CLONE(name##ForV3, body, noinline, target("arch=x86-64-v3")) \
  A3_KERNEL_CLONE(name##ForBaseline, body, noinline)                     \
  template <class... Args>                                               \
  auto name(Args... args) {                                              \
    switch (::a3::kernelClone()) {                                       \
      case ::a3::KernelClone::kV4:                                       \
        return name##ForV4<Args...>(args...);                            \
      case ::a3::KernelClone::kV3:                                       \
        return name##ForV3<Args...>(args...);                            \
      case ::a3::KernelClone::kBaseline:                                 \
        break;                                                           \
    }                                                                    \
    return name##ForBaseline<Args...>(args...);                          \
  }
#else
#define A3_KERNEL_CLONES_BUILT 0
#define A3_KERNEL_BODY inline
#define A3_KERNEL_CLONES(name, body)                 \
  A3_KERNEL_CLONE(name##ForBaseline, body, noinline) \
  template <class... Args>                           \
  auto name(Args... args) {                          \
    return name##ForBaseline<Args...>(args...);      \
  }
#endif
