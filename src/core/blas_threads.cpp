#include "ftsim/core/blas_threads.hpp"

#include <dlfcn.h>

namespace ftsim {

void stop_idle_blas_threads() {
  // Looked up at run time: present only when the BLAS that was loaded is OpenBLAS.
  using Shutdown = int (*)();
  if (void* f = dlsym(RTLD_DEFAULT, "blas_thread_shutdown_")) {
    Shutdown shutdown = nullptr;
    static_assert(sizeof shutdown == sizeof f);
    __builtin_memcpy(&shutdown, &f, sizeof f);
    shutdown();
  }
}

}  // namespace ftsim
