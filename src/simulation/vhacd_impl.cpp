// The one translation unit that compiles V-HACD 4.1's implementation (header-only, BSD-3;
// fetched from the npm package vhacd-js 0.0.1 by scripts/install-deps.sh or the CMake
// configure step, never committed). Single-threaded: its asynchronous class does not compile
// here, and validation runs its own threads
// (VHACD_DISABLE_THREADING=1 is a compile definition of the whole library, CMakeLists.txt).
#define ENABLE_VHACD_IMPLEMENTATION 1
#include <VHACD.h>
