// The test program's main. Debian 12's OpenBLAS 0.3.21 crashes now and then in its AVX-512
// (SKYLAKEX) zgemv kernel inside LAPACKE_zheev on this kind of virtual machine (README, Limits; seen
// in the finite-body tests even with one BLAS thread). OpenBLAS picks its kernels when it is loaded,
// before main, so the program runs itself again with the AVX2 (Haswell) kernels chosen, unless the
// caller chose a core type already.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <cstdlib>
#include <unistd.h>

int main(int argc, char* argv[]) {
  if (!std::getenv("OPENBLAS_CORETYPE")) {
    ::setenv("OPENBLAS_CORETYPE", "Haswell", 1);
    ::execv("/proc/self/exe", argv); // returns only on failure: then run as we are
  }
  return Catch::Session().run(argc, argv);
}
