#pragma once
// A shared library opened on first use (dlopen) instead of at program start: for dependencies
// that only a few inputs need (NetCDF meshes, PROJ coordinate systems), whose own dependencies
// (HDF5, curl, TLS, sqlite, ICU, ...) would otherwise be loaded and relocated by every ftsim
// command (issue 9: start-up in a few milliseconds).
#include <cstring>
#include <mutex>
#include <string>

namespace ftsim {

class SharedLibrary {
 public:
  /// `file` as dlopen takes it (a soname such as "libnetcdf.so.19"); `what` names it in errors.
  SharedLibrary(std::string file, std::string what);
  SharedLibrary(const SharedLibrary&) = delete;
  SharedLibrary& operator=(const SharedLibrary&) = delete;
  /// Address of `name`, the library opened on the first call; InputError naming the library if
  /// it or the symbol cannot be loaded.
  void* symbol(const char* name) const;
  /// The function `name` with the type F of its declaration (e.g. decltype(&::nc_open)).
  template <class F>
  F function(const char* name) const {
    void* p = symbol(name);
    F f;
    static_assert(sizeof f == sizeof p);
    std::memcpy(&f, &p, sizeof f);
    return f;
  }

 private:
  std::string file_, what_;
  mutable std::once_flag once_;
  mutable void* handle_ = nullptr;
  mutable std::string error_;
};

}  // namespace ftsim

/// Inside a reader's namespace: `name` resolved from `lib` (a SharedLibrary&) on its first call,
/// with the signature of the C declaration ::name, so calls read as they would with the library
/// linked (unqualified lookup finds this wrapper before the global declaration).
#define FTSIM_LAZY_FUNCTION(lib, name)                              \
  template <class... Args>                                          \
  auto name(Args... args) {                                         \
    static const auto f = (lib).function<decltype(&::name)>(#name); \
    return f(args...);                                              \
  }
