#pragma once
// A run's output folder that never mixes results of two runs: files are written into a fresh
// temporary folder next to the target ("<parent>/.<name>.part-<pid>-<n>") and commit() puts it
// in place of the target in one rename (an existing target is moved aside first and removed
// after). A folder destroyed without commit() (the run failed) is removed with everything in it.
// An existing target is replaced only if it holds nothing but ftsim result files
// (kResultFiles); otherwise commit() refuses with an OutputError, so `--out .` or a folder of
// the user's own files is never deleted. Every failure is an OutputError.
#include <string>
#include <vector>

namespace ftsim {

class OutputFolder {
 public:
  /// Files ftsim writes into a result folder; a target holding anything else is not replaced.
  static const std::vector<std::string> kResultFiles;

  explicit OutputFolder(std::string target);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::string& path() const { return tmp_; }  // write here
  std::string file(const std::string& name) const;  // path() / name
  const std::string& target() const { return target_; }
  void commit();

 private:
  std::string target_, tmp_;
  bool committed_ = false;
};

}  // namespace ftsim
