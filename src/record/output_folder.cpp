#include "ftsim/record/output_folder.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>

#include "ftsim/core/output_error.hpp"

namespace ftsim {

namespace fs = std::filesystem;

const std::vector<std::string> OutputFolder::kResultFiles = {
    "trajectory.csv", "summary.json", "events.csv", "plot.png", "trajectory.png",
    "autopilot.xml",  "case.json",    "failed.json"};  // the last two: a study's case folders

namespace {
std::atomic<long> g_counter{0};

fs::path sibling(const fs::path& target, const std::string& tag) {
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  return parent / ("." + target.filename().string() + "." + tag + "-" + std::to_string(::getpid()) +
                   "-" + std::to_string(g_counter++));
}
}  // namespace

OutputFolder::OutputFolder(std::string target) : target_(std::move(target)) {
  fs::path t(target_);
  while (!t.empty() && !t.has_filename()) t = t.parent_path();  // "out/" -> "out"
  if (t.empty() || t.filename() == "." || t.filename() == "..")
    throw OutputError(target_, "the output folder must be named (not '.' or '..')");
  target_ = t.string();
  std::error_code ec;
  if (t.has_parent_path()) fs::create_directories(t.parent_path(), ec);
  if (ec) throw OutputError(t.parent_path().string(), "cannot create folder: " + ec.message());
  const fs::path tmp = sibling(t, "part");
  if (!fs::create_directory(tmp, ec) || ec)
    throw OutputError(tmp.string(), "cannot create folder" + (ec ? ": " + ec.message() : ""));
  tmp_ = tmp.string();
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(tmp_, ec);
}

std::string OutputFolder::file(const std::string& name) const {
  return (fs::path(tmp_) / name).string();
}

void OutputFolder::commit() {
  std::error_code ec;
  const fs::path t(target_);
  fs::path old;
  if (fs::exists(fs::symlink_status(t, ec))) {
    if (!fs::is_directory(fs::symlink_status(t, ec)))
      throw OutputError(target_, "exists and is not a folder");
    for (const auto& e : fs::directory_iterator(t, ec)) {
      const std::string n = e.path().filename().string();
      if (!e.is_regular_file() ||
          std::find(kResultFiles.begin(), kResultFiles.end(), n) == kResultFiles.end())
        throw OutputError(target_, "holds '" + n +
                                       "', which is not an ftsim result file: not replacing it "
                                       "(choose an empty or new output folder)");
    }
    old = sibling(t, "old");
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
  if (!old.empty()) fs::remove_all(old, ec);
}

}  // namespace ftsim
