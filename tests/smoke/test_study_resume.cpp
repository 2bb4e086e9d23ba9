// Crash-safe, resumable studies (issue 24 item 4): `ftsim study MANIFEST --out DIR --resume`
// after a `kill -9` at any moment finishes the remaining cases and leaves outputs byte-identical
// to an uninterrupted run, with no case lost or run twice; a partial case folder is never taken
// for a finished one; the same for a Slurm shard that is re-queued. The light study: 8 cases of a
// 60 s KVLCC2 zigzag in 30 m of water (water-level offsets 0 .. 0.7 m); the kill points are drawn
// from a fixed seed over the length of an uninterrupted run.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;

namespace {

const std::string kSrc = FTSIM_SOURCE_DIR;
const std::string kBin = std::string(FTSIM_BINARY_DIR) + "/ftsim";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("ftsim_resume_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string write_manifest(const fs::path& d) {
  std::ofstream(d / "scenario.xml") << R"(<scenario name="zz">
  <coeff name="ship" type="string" value=")"
                                    << kSrc << R"(/config/ships/kvlcc2"/>
  <coeff name="autopilot" type="string" value=")"
                                    << kSrc << R"(/config/autopilots/zigzag_20_20.xml"/>
  <coeff name="speed" unit="kn" value="12"/>
  <coeff name="output_period" unit="s" value="2"/>
  <coeff name="duration" unit="s" value="60"/>
  <environment><coeff name="depth" unit="m" value="30"/></environment>
</scenario>)";
  std::ofstream(d / "study.xml") << R"(<study name="light">
  <coeff name="scenario" type="string" value="scenario.xml"/>
  <coeff name="ukc_min" unit="%" value="20"/>
  <axis kind="water_level_offset"><coeff name="from" unit="m" value="0"/>
    <coeff name="to" unit="m" value="0.7"/><coeff name="step" unit="m" value="0.1"/></axis>
</study>)";
  return (d / "study.xml").string();
}

/// Start `ftsim study MANIFEST --out OUT --jobs 2 [extra]`; stdout to `log`.
pid_t start(const std::string& manifest, const fs::path& out, const std::vector<std::string>& extra,
            const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int o = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(o, 1);
    dup2(null, 2);
    std::vector<std::string> args = {kBin, "study", manifest, "--out", out.string(), "--jobs", "2"};
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(kBin.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

int finish(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Every file under `d` (relative path -> bytes); temporaries and lock files included on purpose.
std::map<std::string, std::string> files(const fs::path& d) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(d))
    if (!e.is_directory()) m[fs::relative(e.path(), d).string()] = slurp(e.path());
  return m;
}

/// case id -> inode of its case.json (a case run again gets a new one: written aside, renamed).
std::map<std::string, ino_t> finished(const fs::path& d) {
  std::map<std::string, ino_t> m;
  for (int i = 0; i < 8; ++i) {
    char id[16];
    std::snprintf(id, sizeof id, "c%04d", i);
    struct stat st {};
    if (::stat((d / id / "case.json").c_str(), &st) == 0) m[id] = st.st_ino;
  }
  return m;
}

/// Kill at `points` moments drawn from `seed` (after k of the cases are finished, k uniform in
/// 0 .. all, plus a delay uniform in [0, the time of one case]: so kills land in every phase,
/// start-up, cases, statistics), resume each, and compare with the uninterrupted run.
void kill_and_resume(const std::vector<std::string>& extra, int points, unsigned seed,
                     const std::string& tag) {
  const fs::path d = scratch(tag);
  const std::string manifest = write_manifest(d);
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(finish(start(manifest, d / "ref", extra, d / "ref.log")), 0) << slurp(d / "ref.log");
  const double full = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto ref = files(d / "ref");
  ASSERT_GT(ref.size(), 8u);
  const int mine = ref.count("c0007/case.json") ? 8 : 4;  // cases of this run (or shard)
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> after_cases(0, mine);
  std::uniform_real_distribution<double> delay(0.0, full / mine);
  int killed = 0;
  for (int k = 0; k < points; ++k) {
    const fs::path out = d / ("k" + std::to_string(k));
    const std::size_t wait_for = static_cast<std::size_t>(after_cases(rng));
    const double at = delay(rng);
    const pid_t pid = start(manifest, out, extra, d / "kill.log");
    const auto t1 = std::chrono::steady_clock::now();
    while (finished(out).size() < wait_for &&
           std::chrono::steady_clock::now() - t1 < std::chrono::seconds(60))
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    std::this_thread::sleep_for(std::chrono::duration<double>(at));
    kill(pid, SIGKILL);
    const int rc = finish(pid);
    const auto before = finished(out.string());
    if (rc == -1) ++killed;
    if (k == 3 && ref.count("c0007/case.json") && fs::exists(out) && !before.count("c0007")) {
      // An old partial case folder (rows, no case.json) is never taken for a finished case.
      fs::create_directories(out / "c0007");
      std::ofstream(out / "c0007" / "trajectory.csv") << "partial\n";
    }
    std::vector<std::string> again = extra;
    again.push_back("--resume");
    ASSERT_EQ(finish(start(manifest, out, again, d / "resume.log")), 0)
        << "kill point " << k << " (" << wait_for << " cases + " << at
        << " s): " << slurp(d / "resume.log");
    // No case lost or run twice: the finished ones were skipped (same case.json), the rest run.
    const std::string log = slurp(d / "resume.log");
    const std::size_t expect_cases = static_cast<std::size_t>(mine);
    std::size_t own = 0;
    for (const auto& [id, ino] : before) own += ref.count(id + "/case.json");
    EXPECT_NE(log.find(std::to_string(expect_cases - own) + " run, " + std::to_string(own) +
                       " skipped, 0 failed"),
              std::string::npos)
        << "kill point " << k << ": " << log;
    const auto after = finished(out.string());
    for (const auto& [id, ino] : before)
      if (ref.count(id + "/case.json")) {
        EXPECT_EQ(after.at(id), ino) << id << " was run twice";
      }
    // Byte-identical to the uninterrupted run, nothing more, nothing less (no temporaries).
    const auto got = files(out);
    EXPECT_EQ(got.size(), ref.size()) << "kill point " << k;
    for (const auto& [rel, bytes] : ref) {
      const auto it = got.find(rel);
      if (it == got.end()) {
        ADD_FAILURE() << "kill point " << k << ": " << rel << " missing";
        continue;
      }
      EXPECT_TRUE(it->second == bytes) << "kill point " << k << ": " << rel << " differs";
    }
    for (const auto& [rel, bytes] : got)
      EXPECT_TRUE(ref.count(rel)) << "kill point " << k << ": extra " << rel;
    fs::remove_all(out);
  }
  EXPECT_GE(killed, points / 2) << "too few kills landed before the study ended";
  fs::remove_all(d);
}

}  // namespace

TEST(StudyResume, KilledAtTwentyRandomPointsResumesByteIdentical) {
  kill_and_resume({}, 20, 2412u, "whole");
}

TEST(StudyResume, RequeuedSlurmShardResumesByteIdentical) {
  kill_and_resume({"--shard", "1/2"}, 6, 77u, "shard");
}
