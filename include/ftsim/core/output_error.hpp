#pragma once
// An output failure: a file or folder that cannot be created, written or renamed. Distinct from
// InputError (the user's input is fine; the disk, permissions or path are not): the CLI reports
// it as "output error" with its own exit code (3).
#include <stdexcept>
#include <string>

namespace ftsim {

class OutputError : public std::runtime_error {
 public:
  OutputError(const std::string& path, const std::string& what)
      : std::runtime_error(path + ": " + what), path_(path) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace ftsim
