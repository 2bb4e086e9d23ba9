// Outputs that stay where they belong (issue 24, items 1-3), on the built ftsim binary: the one
// safe writer (record/safe_output.hpp) refuses devices, FIFOs and symbolic links, reports a full
// file system with the path, never lets a scenario name become a path, answers every odd --out at
// once, locks a folder against a second ftsim, and leaves no temporary folder after SIGTERM or
// SIGINT. docs/bad_inputs.md ("Outputs") lists each case.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;

namespace {

struct Result {
  int rc = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string kBin = std::string(FTSIM_BINARY_DIR) + "/ftsim";

/// Run a shell command line (ftsim's path is put in for "FTSIM"); stdout and stderr captured.
Result sh(std::string cmd) {
  static int n = 0;
  for (std::size_t k = cmd.find("FTSIM"); k != std::string::npos; k = cmd.find("FTSIM", k + 1))
    cmd.replace(k, 5, kBin);
  const fs::path base =
      fs::temp_directory_path() /
      ("ftsim_outputs_io_" + std::to_string(getpid()) + "_" + std::to_string(++n));
  const std::string full =
      "{ " + cmd + " ; } >" + base.string() + ".out 2>" + base.string() + ".err";
  const int status = std::system(full.c_str());
  Result r;
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(base.string() + ".out");
  r.err = slurp(base.string() + ".err");
  fs::remove(base.string() + ".out");
  fs::remove(base.string() + ".err");
  return r;
}

fs::path scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("ftsim_outputs_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Every path under `root` with its size (a snapshot to compare).
std::map<std::string, std::uintmax_t> snapshot(const fs::path& root) {
  std::map<std::string, std::uintmax_t> s;
  for (const auto& e : fs::recursive_directory_iterator(root))
    s[fs::relative(e.path(), root).string()] = e.is_regular_file() ? e.file_size() : 0;
  return s;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// No ftsim temporary (".x.part-", ".x.old-") or lock file anywhere under root.
void expect_no_temporaries(const fs::path& root) {
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string n = e.path().filename().string();
    EXPECT_FALSE(has(n, ".part") || has(n, ".old-") || has(n, ".ftsim-lock")) << e.path();
  }
}

const std::string kRun = "FTSIM run config/scenarios/default.xml --duration 20 --out ";
const std::string kMersey =
    "FTSIM mesh ../shared/data/waterways/selafin/geo_mersey.slf --crs EPSG:27700 --nodes ";

}  // namespace

// Item 1: a device, a FIFO or a symbolic link is never written through or replaced.
TEST(Outputs, DevicesFifosAndLinksAreRefusedAndLeftAlone) {
  for (const char* dev : {"/dev/null", "/dev/full"}) {
    const Result r = sh(kMersey + dev);
    EXPECT_EQ(r.rc, 3) << r.err;
    EXPECT_TRUE(has(r.err, std::string(dev) + ": is a character device")) << r.err;
    struct stat st {};
    ASSERT_EQ(::stat(dev, &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode)) << dev << " was replaced";
    EXPECT_FALSE(fs::exists(std::string(dev) + ".part"));
    EXPECT_FALSE(fs::exists(std::string(dev) + ".triangles.csv"));
  }
  const fs::path d = scratch("devices");
  ASSERT_EQ(::mkfifo((d / "fifo").c_str(), 0600), 0);
  const Result fifo = sh(kMersey + (d / "fifo").string());
  EXPECT_EQ(fifo.rc, 3) << fifo.err;
  EXPECT_TRUE(has(fifo.err, "is a FIFO")) << fifo.err;
  const Result run_fifo = sh(kRun + (d / "fifo").string());  // a FIFO as a run folder
  EXPECT_EQ(run_fifo.rc, 3) << run_fifo.err;
  EXPECT_TRUE(has(run_fifo.err, "is not a folder")) << run_fifo.err;
  struct stat st {};
  ASSERT_EQ(::lstat((d / "fifo").c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  // A symbolic link: refused, unless --follow-symlinks (then the file it names is written and
  // the link stays a link).
  std::ofstream(d / "mine.csv") << "mine\n";
  fs::create_symlink(d / "mine.csv", d / "link.csv");
  const Result link = sh(kMersey + (d / "link.csv").string());
  EXPECT_EQ(link.rc, 3) << link.err;
  EXPECT_TRUE(has(link.err, "is a symbolic link")) << link.err;
  EXPECT_EQ(slurp(d / "mine.csv"), "mine\n");
  const Result follow = sh(kMersey + (d / "link.csv").string() + " --follow-symlinks");
  EXPECT_EQ(follow.rc, 0) << follow.err;
  EXPECT_TRUE(fs::is_symlink(d / "link.csv"));
  EXPECT_EQ(slurp(d / "mine.csv").rfind("x [m],y [m],bed_depth [m],cells\n", 0), 0u);
  // A link to a device is refused even with --follow-symlinks.
  fs::create_symlink("/dev/null", d / "null_link");
  const Result dev_link = sh(kMersey + (d / "null_link").string() + " --follow-symlinks");
  EXPECT_EQ(dev_link.rc, 3) << dev_link.err;
  EXPECT_TRUE(has(dev_link.err, "/dev/null: is a character device")) << dev_link.err;
  // A run folder that is a symbolic link to a folder.
  fs::create_directories(d / "real");
  fs::create_directory_symlink(d / "real", d / "run_link");
  const Result run_link = sh(kRun + (d / "run_link").string());
  EXPECT_EQ(run_link.rc, 3) << run_link.err;
  EXPECT_TRUE(has(run_link.err, "is a symbolic link")) << run_link.err;
  expect_no_temporaries(d);
  fs::remove_all(d);
}

// Item 1: a full file system is an output error naming the path; nothing half-written is left.
// As root a 64 KiB tmpfs is mounted; where mounting is not allowed, a file size limit
// (`ulimit -f`, EFBIG) stands in for it.
TEST(Outputs, FullFileSystemIsAnOutputErrorWithThePath) {
  const fs::path mnt = scratch("full");
  const bool mounted = ::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=64k") == 0;
  const std::string limit = mounted ? "" : "trap '' XFSZ; ulimit -f 64; ";
  const std::string reason = mounted ? "No space left on device" : "File too large";
  const Result run =
      sh(limit + "FTSIM run config/scenarios/default.xml --out " + (mnt / "run").string());
  EXPECT_EQ(run.rc, 3) << run.err;
  // (the file being written: trajectory.csv in the run's temporary folder beside mnt/run)
  EXPECT_TRUE(has(run.err, "output error: " + (mnt / ".run.part-").string())) << run.err;
  EXPECT_TRUE(has(run.err, "trajectory.csv: write failed: " + reason)) << run.err;
  EXPECT_FALSE(fs::exists(mnt / "run"));
  const Result nodes = sh(limit + kMersey + (mnt / "nodes.csv").string());
  EXPECT_EQ(nodes.rc, 3) << nodes.err;
  EXPECT_TRUE(has(nodes.err, (mnt / "nodes.csv").string() + ": write failed: " + reason))
      << nodes.err;
  EXPECT_FALSE(fs::exists(mnt / "nodes.csv"));
  expect_no_temporaries(mnt);
  if (mounted) {
    EXPECT_EQ(::umount(mnt.c_str()), 0);
  }
  fs::remove_all(mnt);
}

// Item 3: every odd --out is a named error at once (exit 3), not a hang or a raw exception.
TEST(Outputs, OddOutputFoldersAreNamedErrorsAtOnce) {
  const fs::path d = scratch("odd");
  // `timeout` turns a hang (`--out /` used to spin at 100 % CPU) into exit 124.
  const std::string src = FTSIM_SOURCE_DIR;
  for (const std::string& cmd :
       {"run " + src + "/config/scenarios/default.xml --duration 20",
        "zigzag --ship " + src +
            "/config/ships/kvlcc2 --speed-kn 10 --rudder 20 --heading 20 --duration 20"})
    for (const char* out : {"/", "//", ".", "..", "x/..", "./"}) {
      const Result r =
          sh("cd " + d.string() + " && timeout 60 FTSIM " + cmd + " --out " + out + "; echo rc=$?");
      EXPECT_TRUE(has(r.out, "rc=3")) << cmd << " --out " << out << ": " << r.out << r.err;
      EXPECT_TRUE(has(r.err, "output error")) << r.err;
      EXPECT_TRUE(has(r.err, "must be named")) << r.err;
    }
  // (cmd is run from the source tree for the others)
  std::ofstream(d / "file") << "mine";
  const Result file = sh(kRun + (d / "file").string());
  EXPECT_EQ(file.rc, 3) << file.err;
  EXPECT_TRUE(has(file.err, "exists and is not a folder")) << file.err;
  const Result study =
      sh("FTSIM study config/studies/western_scheldt_tidal.xml --out " + (d / "file").string());
  EXPECT_EQ(study.rc, 3) << study.err;
  EXPECT_TRUE(has(study.err, (d / "file").string() + ": exists and is not a folder")) << study.err;
  EXPECT_EQ(slurp(d / "file"), "mine");
  // A folder of another program: refused (run, batch, study), unless --force.
  fs::create_directories(d / "theirs");
  std::ofstream(d / "theirs" / "notes.txt") << "theirs";
  const Result run = sh(kRun + (d / "theirs").string());
  EXPECT_EQ(run.rc, 3) << run.err;
  EXPECT_TRUE(has(run.err, "holds 'notes.txt'") && has(run.err, "--force")) << run.err;
  const Result batch =
      sh("FTSIM batch config/scenarios/default.xml --out " + (d / "theirs").string());
  EXPECT_EQ(batch.rc, 3) << batch.err;
  EXPECT_TRUE(has(batch.err, "not an ftsim output folder")) << batch.err;
  const Result study2 =
      sh("FTSIM study config/studies/western_scheldt_tidal.xml --out " + (d / "theirs").string());
  EXPECT_EQ(study2.rc, 3) << study2.err;
  EXPECT_EQ(snapshot(d / "theirs").size(), 1u);
  const Result forced = sh(kRun + (d / "theirs").string() + " --force");
  EXPECT_EQ(forced.rc, 0) << forced.err;
  EXPECT_EQ(slurp(d / "theirs" / "notes.txt"), "theirs");
  EXPECT_TRUE(fs::exists(d / "theirs" / "summary.json"));
  EXPECT_FALSE(fs::exists(d / "theirs" / ".ftsim-output"));  // still not ftsim's folder
  // ftsim's own folder (the marker) is replaced by the next run.
  const Result first = sh(kRun + (d / "mine").string());
  ASSERT_EQ(first.rc, 0) << first.err;
  EXPECT_TRUE(fs::exists(d / "mine" / ".ftsim-output"));
  const Result again = sh(kRun + (d / "mine").string());
  EXPECT_EQ(again.rc, 0) << again.err;
  expect_no_temporaries(d);
  fs::remove_all(d);
}

// Item 3: a second ftsim on a folder being written refuses at once, naming the holder's pid.
TEST(Outputs, SecondRunOnALockedFolderNamesTheHolder) {
  const fs::path d = scratch("lock");
  // A lock held by this test (as another ftsim would hold it).
  const fs::path lock = d / ".run.ftsim-lock";
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  ASSERT_EQ(::write(fd, "4242\n", 5), 5);
  for (const std::string& cmd :
       {kRun + (d / "run").string(),
        "FTSIM batch config/scenarios/default.xml --out " + (d / "run").string(),
        "FTSIM study config/studies/western_scheldt_tidal.xml --out " + (d / "run").string()}) {
    const Result r = sh(cmd);
    EXPECT_EQ(r.rc, 3) << cmd << ": " << r.err;
    EXPECT_TRUE(has(r.err, "is being written by another ftsim (pid 4242")) << r.err;
  }
  EXPECT_FALSE(fs::exists(d / "run"));
  ::close(fd);  // released: the next run takes the lock and removes the file when done
  const Result ok = sh(kRun + (d / "run").string());
  EXPECT_EQ(ok.rc, 0) << ok.err;
  EXPECT_FALSE(fs::exists(lock));
  // Two real runs: the second refuses while the first (a long run) writes.
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execl(kBin.c_str(), kBin.c_str(), "run", "config/scenarios/default.xml", "--out",
          (d / "run").c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto t0 = std::chrono::steady_clock::now();
  while (!fs::exists(lock) && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  const Result second = sh(kRun + (d / "run").string());
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_EQ(second.rc, 3) << second.err;
  EXPECT_TRUE(has(second.err, "pid " + std::to_string(pid))) << second.err;
  EXPECT_EQ(WEXITSTATUS(status), 0);
  expect_no_temporaries(d);
  fs::remove_all(d);
}

// Item 3: SIGTERM and SIGINT leave no temporary folder (and no lock) behind; exit 128 + signal.
TEST(Outputs, SigtermAndSigintLeaveNoTemporaryFolder) {
  for (int sig : {SIGTERM, SIGINT}) {
    const fs::path d = scratch("signal" + std::to_string(sig));
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const int null = ::open("/dev/null", O_WRONLY);
      dup2(null, 1);
      dup2(null, 2);
      execl(kBin.c_str(), kBin.c_str(), "run", "config/scenarios/default.xml", "--out",
            (d / "run").c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    auto part = [&] {
      for (const auto& e : fs::directory_iterator(d))
        if (has(e.path().filename().string(), ".part-")) return true;
      return false;
    };
    const auto t0 = std::chrono::steady_clock::now();
    while (!part() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30))
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    ASSERT_TRUE(part()) << "the run wrote no temporary folder";
    kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 128 + sig);
    EXPECT_TRUE(fs::is_empty(d)) << snapshot(d).begin()->first;
    fs::remove_all(d);
  }
}

// Item 3: --json to a full stdout is an output error, not a silent 0.
TEST(Outputs, JsonToAFullStdoutFails) {
  const fs::path d = scratch("stdout");
  const Result r =
      sh("FTSIM zigzag --ship config/ships/kvlcc2 --speed-kn 10 --rudder 20 --heading 20 "
         "--duration 30 --out " +
         (d / "zz").string() + " --json > /dev/full; echo rc=$? >&2");
  EXPECT_TRUE(has(r.err, "rc=3")) << r.err;
  EXPECT_TRUE(has(r.err, "stdout: write failed: No space left on device")) << r.err;
  fs::remove_all(d);
}

// Item 2: scenario names are case names, never paths: a batch of hostile names writes nothing
// outside its folder (a snapshot of the parent folder before and after) and keeps the names in
// batch.csv.
TEST(Outputs, HostileScenarioNamesStayInsideTheBatchFolder) {
  const fs::path root = scratch("names");
  const fs::path in = root / "in", out = root / "batch";
  fs::create_directories(in);
  const std::string escaped_tmp = "/tmp/ftsim_escaped_" + std::to_string(getpid());
  const std::string cfg = fs::absolute("config").string();
  const std::vector<std::string> names = {"../escaped", escaped_tmp,          "",
                                          "CON",        "a/b/../../c",        ".hidden",
                                          "batch.csv",  std::string(300, 'n')};
  std::string files;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string s = "<scenario name=\"" + names[i] + "\">\n  <coeff name=\"ship\" " +
                          "type=\"string\" value=\"" + cfg + "/ships/kvlcc2\"/>\n" +
                          "  <coeff name=\"autopilot\" type=\"string\" value=\"" + cfg +
                          "/autopilots/zigzag_20_20.xml\"/>\n" +
                          "  <coeff name=\"speed\" unit=\"kn\" value=\"12\"/>\n" +
                          "  <coeff name=\"duration\" unit=\"s\" value=\"10\"/>\n</scenario>\n";
    const fs::path f = in / ("s" + std::to_string(i) + ".xml");
    std::ofstream(f) << s;
    files += " " + f.string();
  }
  const auto before = snapshot(root);
  const Result r = sh("FTSIM batch" + files + " --jobs 2 --out " + out.string());
  EXPECT_EQ(r.rc, 0) << r.err << r.out;
  auto after = snapshot(root);
  for (auto it = after.begin(); it != after.end();)
    it = it->first.rfind("batch", 0) == 0 ? after.erase(it) : std::next(it);
  EXPECT_EQ(after, before);  // nothing beside the batch folder
  EXPECT_FALSE(fs::exists(escaped_tmp));
  EXPECT_FALSE(fs::exists(root / "escaped"));
  EXPECT_FALSE(fs::exists(root / "c"));
  // One plain folder per case (+ batch.csv and the marker), each name at most 100 bytes.
  std::size_t folders = 0;
  for (const auto& e : fs::directory_iterator(out)) {
    const std::string n = e.path().filename().string();
    EXPECT_LE(n.size(), 100u) << n;
    if (e.is_directory()) {
      ++folders;
      EXPECT_NE(n[0], '.') << n;
      EXPECT_TRUE(fs::exists(e.path() / "summary.json")) << n;
    }
  }
  EXPECT_EQ(folders, names.size());
  const std::string csv = slurp(out / "batch.csv");
  for (const auto& n : {std::string("../escaped"), escaped_tmp, std::string("a/b/../../c")})
    EXPECT_TRUE(has(csv, "\"" + n + "\"")) << n << "\n" << csv;
  fs::remove_all(root);
}
