#pragma once
// A run's output folder that never mixes results of two runs: files are written into a fresh
// temporary folder next to the target ("<parent>/.<name>.part-<pid>-<n>") and commit() puts it
// in place of the target in one rename (an existing target is moved aside first and removed
// after). A folder destroyed without commit() (the run failed) is removed with everything in it.
// The target is checked at once, before the run (record/safe_output.hpp): not "/", ".", "..",
// a file, a device or (without --follow-symlinks) a symbolic link; it is locked against a second
// ftsim for as long as the object lives. An existing target is replaced only if it holds nothing
// but ftsim result files (kResultFiles and the marker .ftsim-output); a folder of the user's own
// files is refused (so `--out ~` never deletes anything), unless output::policy().force
// (`--force`): then the run's files are moved into it one by one and its other files are kept.
// Every failure is an OutputError.
#include <memory>
#include <string>
#include <vector>

namespace ftsim {

namespace output {
class Lock;
}

class OutputFolder {
 public:
  /// Files ftsim writes into a result folder; a target holding anything else is not replaced.
  static const std::vector<std::string> kResultFiles;

  explicit OutputFolder(std::string target);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::string& path() const { return tmp_; }  // write here
  std::string file(const std::string& name) const;  // path() / name (a plain name: OutputError)
  const std::string& target() const { return target_; }
  void commit();

 private:
  std::string target_, tmp_;
  std::unique_ptr<output::Lock> lock_;
  bool committed_ = false;
};

}  // namespace ftsim
