#include "ftsim/record/safe_output.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "ftsim/core/output_error.hpp"

namespace ftsim::output {

namespace fs = std::filesystem;

Policy& policy() {
  static Policy p;
  return p;
}

namespace {

std::string reason(int err) { return std::strerror(err); }

/// The registry of temporary paths and held locks (the signal thread empties it).
struct Registry {
  std::recursive_mutex mu;               // recursive: forget_temp inside a TempGuard
  std::set<std::string> temps;           // files and folders to remove
  std::set<std::string> lock_files;      // lock files to unlink
  std::set<std::string> locked_targets;  // absolute, lexically normal
};
Registry& registry() {
  static Registry r;
  return r;
}

std::atomic<long> g_counter{0};

std::string kind_of(mode_t m) {
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISFIFO(m)) return "a FIFO (named pipe)";
  if (S_ISSOCK(m)) return "a socket";
  if (S_ISLNK(m)) return "a symbolic link";
  if (S_ISDIR(m)) return "a folder";
  return "not a regular file";
}

std::string absolute_key(const std::string& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  if (ec) a = p;
  std::string s = a.lexically_normal().string();
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return s;
}

bool ci_equal(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

bool reserved(std::string_view name) {
  static const char* const ftsim_names[] = {"batch.csv", "plan.json", "cases.csv", "study.json",
                                            "stats"};
  for (const char* n : ftsim_names)
    if (name == n) return true;
  // Windows device names, with or without an extension (CON, NUL.txt, com1, ...).
  const std::string_view stem = name.substr(0, name.find('.'));
  for (const char* n : {"CON", "PRN", "AUX", "NUL"})
    if (ci_equal(stem, n)) return true;
  if (stem.size() == 4 && stem[3] >= '1' && stem[3] <= '9' &&
      (ci_equal(stem.substr(0, 3), "COM") || ci_equal(stem.substr(0, 3), "LPT")))
    return true;
  return false;
}

}  // namespace

namespace {
/// name_problem without the reserved names (ftsim's own files pass).
std::string plain_problem(std::string_view name) {
  if (name.empty()) return "is empty";
  if (name.size() > kMaxNameBytes)
    return "is " + std::to_string(name.size()) + " bytes long (at most " +
           std::to_string(kMaxNameBytes) + ")";
  if (name.find('/') != std::string_view::npos || name.find('\\') != std::string_view::npos)
    return "contains a path separator";
  if (name == "." || name == "..") return "is '" + std::string(name) + "'";
  if (name.front() == '.') return "starts with '.' (hidden, and the prefix of ftsim's temporaries)";
  for (unsigned char c : name)
    if (c < 0x20 || c == 0x7f) return "contains a control character";
  return "";
}
}  // namespace

std::string name_problem(std::string_view name) {
  std::string why = plain_problem(name);
  if (why.empty() && reserved(name)) why = "is a reserved name";
  return why;
}

std::string safe_name(std::string_view name) {
  if (name_problem(name).empty()) return std::string(name);
  std::string s;
  for (unsigned char c : name)
    s += (std::isalnum(c) || c == '.' || c == '_' || c == '-' || c == '+') ? static_cast<char>(c)
                                                                           : '_';
  if (s.empty()) s = "unnamed";
  if (s.front() == '.') s.front() = '_';
  if (reserved(s)) s = "_" + s;
  if (s.size() > 90) s.resize(90);
  return s;
}

std::string normalise_folder(const std::string& path) {
  std::string s = path;
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  if (s.empty()) throw OutputError("\"\"", "no output folder named");
  if (s.find_first_not_of('/') == std::string::npos)
    throw OutputError(path, "the output folder must be named, not the root folder '/'");
  const fs::path p(s);
  if (p.filename() == "." || p.filename() == "..")
    throw OutputError(path, "the output folder must be named (not '.' or '..')");
  return s;
}

std::string resolve_folder(const std::string& dir) {
  struct stat st {};
  if (::lstat(dir.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return dir;
  if (!policy().follow_symlinks)
    throw OutputError(dir,
                      "is a symbolic link: ftsim does not write through it (give "
                      "--follow-symlinks to write into the folder it names)");
  std::error_code ec;
  const fs::path r = fs::weakly_canonical(dir, ec);
  if (ec) throw OutputError(dir, "cannot resolve the symbolic link: " + ec.message());
  return r.string();
}

std::string file_target(const std::string& path) {
  if (path.empty()) throw OutputError("\"\"", "no output file named");
  std::string p = path;
  struct stat st {};
  if (::lstat(p.c_str(), &st) != 0) return p;  // absent (or unreachable: the write says why)
  if (S_ISLNK(st.st_mode)) {
    if (!policy().follow_symlinks)
      throw OutputError(path,
                        "is a symbolic link: ftsim does not write through it (give "
                        "--follow-symlinks to write to the file it names)");
    std::error_code ec;
    p = fs::weakly_canonical(path, ec).string();
    if (ec) throw OutputError(path, "cannot resolve the symbolic link: " + ec.message());
    if (::lstat(p.c_str(), &st) != 0) return p;
  }
  if (S_ISREG(st.st_mode)) return p;
  if (S_ISDIR(st.st_mode)) throw OutputError(p, "is a folder, not a file");
  throw OutputError(p, "is " + kind_of(st.st_mode) +
                           ", not a regular file: ftsim writes regular files only and never "
                           "replaces a device, FIFO or socket");
}

std::string inside(const std::string& dir, const std::string& rel) {
  fs::path out(dir);
  const fs::path r(rel);
  if (rel.empty() || r.is_absolute())
    throw OutputError(dir + "/" + rel, "a file inside an output folder must be a relative name");
  for (const auto& part : r) {
    const std::string why = plain_problem(part.string());
    // ftsim's own files that start with '.' (the marker) are the one exception.
    if (!why.empty() && part.string() != kMarker)
      throw OutputError((fs::path(dir) / rel).string(),
                        "the name '" + part.string() + "' " + why +
                            ": ftsim writes only plain names inside its output folder");
    out /= part;
  }
  return out.string();
}

std::string sibling(const std::string& target, const std::string& tag) {
  const fs::path t(target);
  const fs::path parent = t.has_parent_path() ? t.parent_path() : fs::path(".");
  return (parent / ("." + t.filename().string() + "." + tag + "-" + std::to_string(::getpid()) +
                    "-" + std::to_string(g_counter++)))
      .string();
}

bool is_stale_temp(const std::string& name, bool include_own) {
  if (name.size() < 2 || name[0] != '.') return false;
  for (const char* tag : {".part-", ".old-"}) {
    const auto k = name.rfind(tag);
    if (k == std::string::npos || k < 2) continue;
    const std::string rest = name.substr(k + std::strlen(tag));
    const auto dash = rest.find('-');
    if (dash == std::string::npos || dash == 0) continue;
    const std::string pid_text = rest.substr(0, dash);
    if (pid_text.find_first_not_of("0123456789") != std::string::npos) continue;
    const long pid = std::stol(pid_text);
    if (pid == ::getpid()) return include_own;
    return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
  }
  return false;
}

void make_temp_dir(const std::string& path) {
  auto& r = registry();
  std::lock_guard<std::recursive_mutex> lock(r.mu);
  if (::mkdir(path.c_str(), 0777) != 0)
    throw OutputError(path, "cannot create folder: " + reason(errno));
  r.temps.insert(path);
}

int open_temp_file(const std::string& path) {
  auto& r = registry();
  std::lock_guard<std::recursive_mutex> lock(r.mu);
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) throw OutputError(path, "cannot write file: " + reason(errno));
  r.temps.insert(path);
  return fd;
}

TempGuard::TempGuard() { registry().mu.lock(); }
TempGuard::~TempGuard() { registry().mu.unlock(); }

void forget_temp(const std::string& path) {
  auto& r = registry();
  std::lock_guard<std::recursive_mutex> lock(r.mu);
  r.temps.erase(path);
}

void create_folders(const std::string& dir) {
  if (dir.empty()) return;
  const TempGuard hold;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw OutputError(dir, "cannot create folder: " + ec.message());
}

namespace {
void create_parent(const fs::path& p) {
  if (p.has_parent_path()) create_folders(p.parent_path().string());
}
}  // namespace

void write_file(const std::string& path, std::string_view text) {
  const std::string target = file_target(path);
  create_parent(target);
  const std::string tmp = sibling(target, "part");
  const int fd = open_temp_file(tmp);
  auto fail = [&](const std::string& what, int err) {
    ::unlink(tmp.c_str());
    forget_temp(tmp);
    throw OutputError(target, what + ": " + reason(err));
  };
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t k = ::write(fd, text.data() + done, text.size() - done);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) {
      const int err = k < 0 ? errno : EIO;
      ::close(fd);
      fail("write failed", err);
    }
    done += static_cast<std::size_t>(k);
  }
  if (::close(fd) != 0) fail("write failed", errno);
  const TempGuard commit;
  if (::rename(tmp.c_str(), target.c_str()) != 0) fail("cannot rename into place", errno);
  forget_temp(tmp);
}

FolderKind folder_kind(const std::string& dir, const char* const* result_files,
                       std::string* first) {
  const std::string d = resolve_folder(dir);
  struct stat st {};
  if (::lstat(d.c_str(), &st) != 0) {
    if (errno == ENOENT) return FolderKind::absent;
    throw OutputError(d, "cannot inspect: " + reason(errno));
  }
  if (S_ISREG(st.st_mode)) throw OutputError(d, "exists and is not a folder (a file)");
  if (!S_ISDIR(st.st_mode))
    throw OutputError(d, "exists and is not a folder (" + kind_of(st.st_mode) +
                             "): ftsim writes only into folders");
  std::error_code ec;
  bool any = false, marked = false, only_results = true;
  for (const auto& e : fs::directory_iterator(d, ec)) {
    const std::string n = e.path().filename().string();
    if (is_stale_temp(n)) continue;  // what a killed ftsim left: removed by OutputDir
    any = true;
    if (n == kMarker) {
      marked = true;
      continue;
    }
    bool known = false;
    if (result_files && e.is_regular_file(ec) && !e.is_symlink(ec))
      for (const char* const* f = result_files; *f; ++f) known = known || n == *f;
    if (!known && only_results) {
      only_results = false;
      if (first) *first = n;
    }
  }
  if (ec) throw OutputError(d, "cannot list the folder: " + ec.message());
  if (!any) return FolderKind::empty;
  if (result_files) return only_results ? FolderKind::ftsim : FolderKind::foreign;
  return marked ? FolderKind::ftsim : FolderKind::foreign;
}

Lock::Lock(const std::string& target) {
  auto& r = registry();
  const std::string key = absolute_key(target);
  {
    std::lock_guard<std::recursive_mutex> lock(r.mu);
    for (fs::path p = fs::path(key).parent_path(); !p.empty() && p != p.parent_path();
         p = p.parent_path())
      if (r.locked_targets.count(p.string())) return;  // inside a folder this process writes
    if (r.locked_targets.count(key)) return;           // (held already: re-entrant)
  }
  create_parent(key);
  const std::string file =
      (fs::path(key).parent_path() / ("." + fs::path(key).filename().string() + ".ftsim-lock"))
          .string();
  for (int attempt = 0; attempt < 20; ++attempt) {
    const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) throw OutputError(file, "cannot create the lock file: " + reason(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      char buf[32] = {};
      const ssize_t k = ::pread(fd, buf, sizeof buf - 1, 0);
      ::close(fd);
      if (err != EWOULDBLOCK) throw OutputError(file, "cannot lock: " + reason(err));
      std::string pid = k > 0 ? std::string(buf, static_cast<std::size_t>(k)) : "";
      while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
      throw OutputError(target, "is being written by another ftsim (pid " +
                                    (pid.empty() ? std::string("unknown") : pid) + ", lock file " +
                                    file + "): wait for it to finish or choose another output");
    }
    // The holder before us may have removed the file between our open and flock: retry.
    struct stat a {
    }, b{};
    if (::fstat(fd, &a) != 0 || ::stat(file.c_str(), &b) != 0 || a.st_ino != b.st_ino ||
        a.st_dev != b.st_dev) {
      ::close(fd);
      continue;
    }
    const std::string pid = std::to_string(::getpid()) + "\n";
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) < 0) {
      const int err = errno;
      ::close(fd);
      throw OutputError(file, "cannot write the lock file: " + reason(err));
    }
    std::lock_guard<std::recursive_mutex> lock(r.mu);
    r.locked_targets.insert(key);
    r.lock_files.insert(file);
    fd_ = fd;
    file_ = file;
    key_ = key;
    return;
  }
  throw OutputError(file, "cannot take the lock (it keeps changing)");
}

Lock::~Lock() {
  if (fd_ < 0) return;
  auto& r = registry();
  std::lock_guard<std::recursive_mutex> lock(r.mu);
  ::unlink(file_.c_str());  // before the unlock: a waiting process then retries on a new file
  ::close(fd_);
  r.locked_targets.erase(key_);
  r.lock_files.erase(file_);
}

namespace {
void remove_stale(const fs::path& dir, int depth) {
  std::error_code ec;
  std::vector<fs::path> stale, sub;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (is_stale_temp(n))
      stale.push_back(e.path());
    else if (depth > 0 && e.is_directory(ec) && !e.is_symlink(ec))
      sub.push_back(e.path());
  }
  for (const auto& p : stale) fs::remove_all(p, ec);
  for (const auto& p : sub) remove_stale(p, depth - 1);
}
}  // namespace

OutputDir::OutputDir(const std::string& dir) {
  dir_ = resolve_folder(normalise_folder(dir));
  lock_ = std::make_unique<Lock>(dir_);
  std::string first;
  const FolderKind k = folder_kind(dir_, nullptr, &first);
  if (k == FolderKind::foreign && !policy().force)
    throw OutputError(dir_, "holds '" + first + "' and is not an ftsim output folder (no " +
                                kMarker +
                                "): not writing into it (choose a new or empty folder, or give "
                                "--force)");
  const char* text = "ftsim output folder (docs/bad_inputs.md, \"Outputs\")\n";
  if (k == FolderKind::absent) {  // made whole with its marker, then renamed into place
    const std::string tmp = sibling(dir_, "part");
    make_temp_dir(tmp);
    write_file(inside(tmp, kMarker), text);
    const TempGuard commit;
    if (::rename(tmp.c_str(), dir_.c_str()) != 0) {
      const int err = errno;
      std::error_code ec;
      fs::remove_all(tmp, ec);
      forget_temp(tmp);
      throw OutputError(dir_, "cannot create folder: " + reason(err));
    }
    forget_temp(tmp);
  }
  if (k == FolderKind::empty || k == FolderKind::ftsim) remove_stale(dir_, 1);
  if (k == FolderKind::empty) write_file(inside(dir_, kMarker), text);
}

OutputDir::~OutputDir() = default;

void install_signal_cleanup() {
  sigset_t set;
  sigemptyset(&set);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&set, s);
  if (pthread_sigmask(SIG_BLOCK, &set, nullptr) != 0) return;
  std::thread([set] {
    int sig = 0;
    if (sigwait(&set, &sig) != 0) return;
    auto& r = registry();
    r.mu.lock();  // held until _exit: no thread makes a new temporary after this
    // Other threads may still be adding files inside a temporary folder (a sink's stream):
    // remove until none of the registered paths exists (bounded, ~0.5 s).
    for (int pass = 0; pass < 250; ++pass) {
      bool left = false;
      for (const auto& p : r.temps) {
        std::error_code ec;
        fs::remove_all(p, ec);
        struct stat st {};
        left = left || ::lstat(p.c_str(), &st) == 0;
      }
      if (!left) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    for (const auto& f : r.lock_files) ::unlink(f.c_str());
    const std::string msg = "ftsim: interrupted by signal " + std::to_string(sig) +
                            ": temporary outputs removed, nothing half-written left\n";
    (void)!::write(2, msg.data(), msg.size());
    ::_exit(128 + sig);
  }).detach();
}

}  // namespace ftsim::output
