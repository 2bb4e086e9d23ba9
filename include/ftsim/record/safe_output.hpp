#pragma once
// The one safe writer of ftsim's outputs (issue 24). Every file and folder ftsim writes (run and
// case folders through record/output_folder.hpp, batch and study folders through OutputDir, single
// files such as `mesh --nodes`, plots and reports through write_file / io::write_file_atomic) goes
// through here, which:
//  - resolves the target and refuses, with an OutputError naming the path (exit 3), a target that
//    exists and is not a regular file or a folder ftsim wrote: a device (/dev/null, /dev/full), a
//    FIFO, a socket, and a symbolic link unless Policy::follow_symlinks (`--follow-symlinks`: then
//    the file or folder it names is written, the link stays);
//  - refuses "", "/", "//", ".", ".." and "X/.." as output folders;
//  - writes beside the target ("<parent>/.<name>.part-<pid>-<n>", created exclusively) and
//    renames into place, so a target is whole or untouched;
//  - reports a failed write, close or rename with the path and the system's reason (ENOSPC
//    "No space left on device", EIO, EROFS "Read-only file system", ...);
//  - never writes outside the folder it was given: names inside a folder are plain names
//    (name_problem), case ids from scenario names are mapped to safe names (safe_name);
//  - marks the folders it makes with a file ".ftsim-output" (kMarker) and writes into an existing
//    non-empty folder only if it holds that marker (or, a run folder, nothing but ftsim's result
//    files), else refuses unless Policy::force (`--force`);
//  - locks an output target while it is written ("<parent>/.<name>.ftsim-lock", flock(2), the
//    holder's pid inside; released by the kernel if the process dies): a second ftsim on the same
//    target refuses at once naming the holder's pid;
//  - removes its temporary files and folders on SIGINT / SIGTERM / SIGHUP (the CLI calls
//    install_signal_cleanup(); SIGKILL cannot be caught: the next run on the folder removes what a
//    killed process left, see OutputDir).
#include <memory>
#include <string>
#include <string_view>

namespace ftsim::output {

/// Process-wide choices of the command line, set once before anything is written.
struct Policy {
  bool follow_symlinks = false;  // --follow-symlinks: write to what a symbolic link names
  bool force = false;            // --force: write into a non-empty folder ftsim did not make
};
Policy& policy();

/// The file ftsim puts into every output folder it makes (its content is fixed: outputs stay
/// byte-identical from run to run).
inline constexpr const char* kMarker = ".ftsim-output";
inline constexpr std::size_t kMaxNameBytes = 100;

/// Why `name` cannot be a file or folder name inside an output folder ("" if it can): empty, more
/// than kMaxNameBytes bytes, a path separator, '.' or '..', a leading '.', a control character,
/// or a reserved name (a Windows device name such as CON or NUL, or a file ftsim writes beside
/// case folders: batch.csv, plan.json, cases.csv, study.json, stats).
std::string name_problem(std::string_view name);
/// `name` if name_problem(name) is empty, else a safe name: every byte outside [A-Za-z0-9._+-]
/// becomes '_', a leading '.' becomes '_', a reserved name gets a leading '_', "" becomes
/// "unnamed", and at most 90 bytes are kept (room for a "_<k>" that tells duplicates apart).
std::string safe_name(std::string_view name);

/// The output folder `path` names, without trailing separators ("out/" -> "out"). OutputError
/// for "", the root folder ("/", "//"), "." and ".." and a path ending in them ("x/..").
std::string normalise_folder(const std::string& path);

/// The file a write to `path` lands on: `path`, or (follow_symlinks) the file its symbolic link
/// names. OutputError for a folder, device, FIFO or socket, or a symbolic link without
/// follow_symlinks.
std::string file_target(const std::string& path);

/// `dir`/`rel` where every component of `rel` is a plain name (name_problem but for the reserved
/// names, which are ftsim's own files; so the result stays inside `dir`); OutputError otherwise.
std::string inside(const std::string& dir, const std::string& rel);

/// Write `text` to `path` (file_target) through a temporary file beside it and a rename; creates
/// the parent folders. OutputError with the path and the reason on any failure (nothing is left).
void write_file(const std::string& path, std::string_view text);

/// What an existing folder target holds.
enum class FolderKind { absent, empty, ftsim, foreign };
/// absent / empty / ftsim (holds kMarker, or nothing but `result_files`, e.g. a run folder of an
/// ftsim before the marker) / foreign. OutputError if `dir` exists and is not a folder (a file, a
/// device, ..., a symbolic link without follow_symlinks). `first` gets a foreign entry's name.
FolderKind folder_kind(const std::string& dir, const char* const* result_files = nullptr,
                       std::string* first = nullptr);

/// The folder a symbolic link `dir` names (follow_symlinks), else `dir`.
std::string resolve_folder(const std::string& dir);

/// An exclusive lock on an output target for as long as the object lives. A target this process
/// has locked already, or one inside such a folder (a study's case folders), is not locked again.
class Lock {
 public:
  explicit Lock(const std::string& target);
  ~Lock();
  Lock(const Lock&) = delete;
  Lock& operator=(const Lock&) = delete;

 private:
  std::string file_, key_;
  int fd_ = -1;
};

/// An output folder written in place (a batch's or a study's: case folders, tables, stats): the
/// target is normalised and checked, locked, created if absent and marked; a non-empty folder
/// without the marker is refused unless Policy::force (then it is written into, not marked).
/// The temporary files and folders that a killed ftsim left in it (and in its sub-folders) are
/// removed, so a resumed study never mistakes them for results.
class OutputDir {
 public:
  explicit OutputDir(const std::string& dir);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;
  const std::string& path() const { return dir_; }
  std::string file(const std::string& rel) const { return inside(dir_, rel); }

 private:
  std::string dir_;
  std::unique_ptr<Lock> lock_;
};

/// Temporary paths (files, folders) to remove if the process is interrupted. make_temp_dir /
/// open_temp_file create and register in one step (under the lock the signal handler takes).
void make_temp_dir(const std::string& path);  // OutputError
int open_temp_file(const std::string& path);  // a write-only fd; OutputError
void forget_temp(const std::string& path);
/// create_directories under the TempGuard: never re-creates a temporary folder an interrupting
/// signal has just removed (a writer's parent). OutputError.
void create_folders(const std::string& dir);
/// Held around a commit (renames of temporaries into place): an interrupting signal waits for
/// it, so a commit is either whole or not begun when the temporaries are removed.
class TempGuard {
 public:
  TempGuard();
  ~TempGuard();
  TempGuard(const TempGuard&) = delete;
  TempGuard& operator=(const TempGuard&) = delete;
};
/// A temporary name beside `target`: "<parent>/.<name>.<tag>-<pid>-<n>".
std::string sibling(const std::string& target, const std::string& tag);
/// Whether a file name is one of the temporary names above of a process that is not running
/// (or of this process when `include_own`).
bool is_stale_temp(const std::string& name, bool include_own = false);

/// Block SIGINT, SIGTERM and SIGHUP in this and every later thread and wait for them on a
/// thread of their own: on one, every registered temporary path is removed, the locks are
/// released, and the process exits with 128 + the signal. Call first in main().
void install_signal_cleanup();

}  // namespace ftsim::output
