#include "ftsim/record/output_folder.hpp"

#include <filesystem>

#include "ftsim/core/output_error.hpp"
#include "ftsim/record/safe_output.hpp"

namespace ftsim {

namespace fs = std::filesystem;

const std::vector<std::string> OutputFolder::kResultFiles = {
    "trajectory.csv", "summary.json", "events.csv", "plot.png", "trajectory.png",
    "autopilot.xml",  "case.json",    "failed.json"};  // the last two: a study's case folders

namespace {
constexpr const char* kResultList[] = {"trajectory.csv", "summary.json",   "events.csv",
                                       "plot.png",       "trajectory.png", "autopilot.xml",
                                       "case.json",      "failed.json",    nullptr};
constexpr const char* kMarkerText = "ftsim output folder (docs/bad_inputs.md, \"Outputs\")\n";

/// Refuse a target ftsim must not replace (OutputError); true if it is a foreign folder that
/// --force lets the run write into.
bool check_target(const std::string& target) {
  std::string first;
  const auto k = output::folder_kind(target, kResultList, &first);
  if (k != output::FolderKind::foreign) return false;
  if (output::policy().force) return true;
  throw OutputError(target, "holds '" + first +
                                "', which is not an ftsim result file: not replacing it "
                                "(choose an empty or new output folder, or give --force to "
                                "write the run's files into it and keep the others)");
}
}  // namespace

OutputFolder::OutputFolder(std::string target) {
  target_ = output::resolve_folder(output::normalise_folder(target));
  lock_ = std::make_unique<output::Lock>(target_);
  check_target(target_);  // at once, not after the run
  const fs::path t(target_);
  if (t.has_parent_path()) output::create_folders(t.parent_path().string());
  tmp_ = output::sibling(target_, "part");
  output::make_temp_dir(tmp_);
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(tmp_, ec);
  output::forget_temp(tmp_);
}

std::string OutputFolder::file(const std::string& name) const { return output::inside(tmp_, name); }

void OutputFolder::commit() {
  const output::TempGuard whole;  // an interrupting signal waits until the commit is done
  std::error_code ec;
  const fs::path t(target_);
  const bool merge = check_target(target_);
  if (merge) {  // --force into a folder of other files: move ours in, keep theirs
    for (const auto& e : fs::directory_iterator(tmp_, ec)) {
      const fs::path dst = t / e.path().filename();
      output::file_target(dst.string());  // never over a device, link or folder
      fs::rename(e.path(), dst, ec);
      if (ec) throw OutputError(dst.string(), "cannot rename into place: " + ec.message());
    }
    fs::remove_all(tmp_, ec);
    output::forget_temp(tmp_);
    committed_ = true;
    return;
  }
  output::write_file(file(output::kMarker), kMarkerText);
  fs::path old;
  if (fs::exists(fs::symlink_status(t, ec))) {
    old = output::sibling(target_, "old");
    fs::rename(t, old, ec);
    if (ec) throw OutputError(target_, "cannot move the previous results aside: " + ec.message());
  }
  fs::rename(tmp_, t, ec);
  if (ec) {
    std::error_code ec2;
    if (!old.empty()) fs::rename(old, t, ec2);  // put the previous results back
    throw OutputError(target_, "cannot rename the new results into place: " + ec.message());
  }
  committed_ = true;
  output::forget_temp(tmp_);
  if (!old.empty()) fs::remove_all(old, ec);
}

}  // namespace ftsim
