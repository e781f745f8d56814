// ThreadSanitizer's options for the tests of a ThreadSanitizer build (A3_TSAN), however they
// are run. The OpenMP runtime is not instrumented: Archer (loaded by the runtime, see
// CMakeLists.txt) tells the sanitizer about its synchronization, and the runtime's own memory
// accesses are left out, as Archer asks.

extern "C" const char* __tsan_default_options() { return "ignore_noninstrumented_modules=1"; }
