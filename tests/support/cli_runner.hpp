#pragma once
// Runs the built ftsim binary for CLI tests: stdout, stderr and the exit code.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace ftsim::test {

struct CliResult {
  int rc = -1;
  std::string out, err;
};

inline std::string slurp_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline CliResult run_ftsim(const std::string& args) {
  static int n = 0;
  const auto err = std::filesystem::temp_directory_path() /
                   ("ftsim_design_err_" + std::to_string(getpid()) + "_" + std::to_string(++n));
  const std::string cmd = std::string(FTSIM_BINARY_DIR) + "/ftsim " + args + " 2>" + err.string();
  CliResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  std::size_t k;
  while ((k = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), k);
  const int status = pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = slurp_file(err);
  std::filesystem::remove(err);
  return r;
}

/// A fresh temporary folder, removed when the guard goes out of scope.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& name)
      : path(std::filesystem::temp_directory_path() /
             ("ftsim_design_" + std::to_string(getpid()) + "_" + name)) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string str() const { return path.string(); }
};

}  // namespace ftsim::test
