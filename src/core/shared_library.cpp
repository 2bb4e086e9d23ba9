#include "ftsim/core/shared_library.hpp"

#include <dlfcn.h>
#include <link.h>

#include "ftsim/core/error.hpp"

namespace ftsim {

namespace {

/// The path of an already loaded object that is `soname` renamed by a wheel repair tool
/// (auditwheel: libnetcdf.so.19 -> libnetcdf-<hash>.so.19, loaded by the Python module from the
/// wheel's own folder ftsim_ship.libs/, where dlopen by the soname does not look); empty if none
/// is loaded. Only ftsim's own folder counts: another package's renamed copy (pyproj.libs/ holds a
/// newer PROJ whose database layout differs) is not the library ftsim was built against.
std::string loaded_renamed(const std::string& soname) {
  const auto dot = soname.find(".so");
  if (dot == std::string::npos) return {};
  struct Search {
    std::string stem, suffix, found;
  } s{soname.substr(0, dot) + "-", soname.substr(dot), {}};
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* data) {
        auto* q = static_cast<Search*>(data);
        const std::string path = info->dlpi_name ? info->dlpi_name : "";
        const std::string base = path.substr(path.find_last_of('/') + 1);
        if (path.find("/ftsim_ship.libs/") == std::string::npos) return 0;
        // libproj.so.25 -> libproj-<hash>.so.25.9.1.1: the soname's suffix, then the end or
        // more of the version.
        const auto at =
            base.starts_with(q->stem) ? base.find(q->suffix, q->stem.size()) : std::string::npos;
        const auto end = at + q->suffix.size();
        if (at != std::string::npos && (end == base.size() || base[end] == '.')) {
          q->found = path;
          return 1;
        }
        return 0;
      },
      &s);
  return s.found;
}

}  // namespace

SharedLibrary::SharedLibrary(std::string file, std::string what)
    : file_(std::move(file)), what_(std::move(what)) {}

void* SharedLibrary::symbol(const char* name) const {
  std::call_once(once_, [this] {
    // A copy bundled with the Python module comes first: it is the one the module was built
    // for, and a machine with the wheel may have no such library (or another build of it).
    const std::string renamed = loaded_renamed(file_);
    handle_ = dlopen((renamed.empty() ? file_ : renamed).c_str(), RTLD_NOW | RTLD_LOCAL);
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
