#include "ftsim/core/shared_library.hpp"

#include <dlfcn.h>

#include "ftsim/core/error.hpp"

namespace ftsim {

SharedLibrary::SharedLibrary(std::string file, std::string what)
    : file_(std::move(file)), what_(std::move(what)) {}

void* SharedLibrary::symbol(const char* name) const {
  std::call_once(once_, [this] {
    handle_ = dlopen(file_.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle_) {
      const char* e = dlerror();
      error_ = e ? e : "unknown error";
    }
  });
  if (!handle_) throw InputError("cannot load the " + what_ + " library " + file_ + ": " + error_);
  void* p = dlsym(handle_, name);
  if (!p) throw InputError("the " + what_ + " library " + file_ + " has no function " + name);
  return p;
}

}  // namespace ftsim
