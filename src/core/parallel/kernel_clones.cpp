#include "parallel/kernel_clones.h"

#include <atomic>
#include <cstdlib>
#include <cstring>

namespace a3 {

namespace {
KernelClone initialClone() {
  constexpr KernelClone kBestFirst[] = {KernelClone::kV4, KernelClone::kV3, KernelClone::kBaseline};
  if (const char* env = std::getenv("A3_KERNEL"))
    for (KernelClone clone : kBestFirst)
      if (std::strcmp(env, kernelCloneName(clone)) == 0 && kernelCloneAvailable(clone))
        return clone;
  for (KernelClone clone : kBestFirst)
    if (kernelCloneAvailable(clone)) return clone;
  return KernelClone::kBaseline;
}

// Read by every kernel call, on any thread: relaxed loads, which cost a plain load.
std::atomic<KernelClone>& chosen() {
  static std::atomic<KernelClone> clone{initialClone()};
  return clone;
}
}  // namespace

const char* kernelCloneName(KernelClone clone) {
  switch (clone) {
    case KernelClone::kV4:
      return "v4";
    case KernelClone::kV3:
      return "v3";
    case KernelClone::kBaseline:
      break;
  }
  return "baseline";
}

bool kernelCloneAvailable(KernelClone clone) {
#if A3_KERNEL_CLONES_BUILT
  __builtin_cpu_init();
  switch (clone) {
    case KernelClone::kV4:
      return __builtin_cpu_supports("x86-64-v4");
    case KernelClone::kV3:
      return __builtin_cpu_supports("x86-64-v3");
    case KernelClone::kBaseline:
      break;
  }
  return true;
#else
  return clone == KernelClone::kBaseline;
#endif
}

KernelClone kernelClone() { return chosen().load(std::memory_order_relaxed); }

bool setKernelClone(KernelClone clone) {
  if (!kernelCloneAvailable(clone)) return false;
  chosen().store(clone, std::memory_order_relaxed);
  return true;
}

}  // namespace a3
