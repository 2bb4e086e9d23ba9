// Tried as a new user would: a misspelt field (coeff name) or section tag anywhere in any shipped
// XML file -- ship and component files, scenarios with their environments, autopilot files,
// tracks, canal sections, the calibration spec -- fails with a message naming it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "ftsim/analysis/calibration.hpp"
#include "ftsim/autopilot/io/track.hpp"
#include "ftsim/environment/environment_loader.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/pilotfile/pilot_registry.hpp"
#include "ftsim/scenario/scenario.hpp"
#include "ftsim/shipfile/ship_loader.hpp"

namespace fs = std::filesystem;
using namespace ftsim;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A copy of the project's layout (config/<folders>, bathymetry, tracks as symlinks) where a
/// mutated file can be written at the same depth as the original, so relative paths resolve.
struct Sandbox {
  fs::path dir = fs::temp_directory_path() / ("ftsim_misspelt_" + std::to_string(getpid()));
  Sandbox() {
    fs::remove_all(dir);
    fs::create_directories(dir / "config" / "mutated");
    for (const auto& e : fs::directory_iterator("config"))
      if (e.is_directory())
        fs::create_directory_symlink(fs::absolute(e.path()), dir / "config" / e.path().filename());
    for (const char* s : {"bathymetry", "tracks"})
      fs::create_directory_symlink(fs::absolute(s), dir / s);
  }
  ~Sandbox() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path p = dir / "config" / "mutated" / name;
    std::ofstream(p) << text;
    return p;
  }
};

/// The positions of every coeff name and section tag in `text`, with the name.
std::vector<std::pair<std::size_t, std::string>> names(const std::string& text, bool sections) {
  std::vector<std::pair<std::size_t, std::string>> out;
  const std::regex coeff(R"(<coeff\s+name="([^"]+)\")");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), coeff);
       it != std::sregex_iterator(); ++it)
    out.emplace_back(static_cast<std::size_t>(it->position(1)), (*it)[1]);
  if (sections) {
    const std::regex tag(R"(<([a-zA-Z_]+)[\s>])");
    std::set<std::string> seen;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), tag);
         it != std::sregex_iterator(); ++it) {
      const std::string t = (*it)[1];
      if (t == "coeff" || t == "col" || t == "row" || t == "table" || !seen.insert(t).second)
        continue;
      if (it->position(0) == static_cast<long>(text.find('<' + t)))
        continue;  // the root: wrong-root test
      out.emplace_back(static_cast<std::size_t>(it->position(1)), t);
    }
  }
  return out;
}

/// `text` with the name at `pos` misspelt (a letter doubled), closing tag included.
std::string misspell(std::string text, std::size_t pos, const std::string& name, std::string& bad) {
  bad = name + name.back();
  text.replace(pos, name.size(), bad);
  if (text.compare(pos - 1, 1, "<") == 0) {  // a section: its closing tag too
    const auto close = text.find("</" + name + ">", pos);
    if (close != std::string::npos) text.replace(close + 2, name.size(), bad);
  }
  return text;
}

/// At most `n` entries spread evenly over `v`.
template <class T>
std::vector<T> spread(const std::vector<T>& v, std::size_t n) {
  if (v.size() <= n) return v;
  std::vector<T> out;
  for (std::size_t k = 0; k < n; ++k) out.push_back(v[k * v.size() / n]);
  return out;
}

/// The load fails naming the misspelt name, or (a required field) the name it should have had.
template <class F>
void expect_named(const std::string& file, const std::string& bad, F&& load) {
  const std::string good = bad.substr(0, bad.size() - 1);
  try {
    load();
    ADD_FAILURE() << file << ": misspelt '" << bad << "' was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    const auto has = [&](const std::string& s) { return what.find(s) != std::string::npos; };
    const bool names_good =
        has("'" + good + "'") || has("<" + good + ">") || has("\"" + good + "\"");
    const bool named = has("'" + bad + "'") || has("<" + bad + ">") ||
                       (names_good && (has("missing") || has("needs")));
    EXPECT_TRUE(named) << file << ": misspelt '" << bad << "' not named in: " << what;
  }
}

std::vector<fs::path> xml_files(const std::string& dir, bool recursive = false) {
  std::vector<fs::path> out;
  if (recursive) {
    for (const auto& e : fs::recursive_directory_iterator(dir))
      if (e.path().extension() == ".xml") out.push_back(e.path());
  } else {
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".xml") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(MisspeltFields, ShipAndComponentFiles) {
  Sandbox sb;
  int checked = 0;
  for (const auto& f : xml_files("config/ships", true)) {
    const fs::path folder = f.parent_path();
    const std::string text = slurp(f);
    for (const auto& [pos, name] : spread(names(text, true), 10)) {
      std::string bad;
      const std::string mutated = misspell(text, pos, name, bad);
      const fs::path copy = sb.dir / "ship";
      fs::remove_all(copy);
      fs::create_directories(copy);
      for (const auto& e : fs::directory_iterator(folder))
        if (e.is_regular_file()) fs::copy_file(e.path(), copy / e.path().filename());
      std::ofstream(copy / f.filename()) << mutated;
      if (f.filename() != "ship.xml" && !fs::exists(copy / "ship.xml")) continue;
      expect_named(f.string(), bad, [&] { load_ship(copy.string()); });
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(MisspeltFields, ScenariosAndTheirEnvironments) {
  Sandbox sb;
  int checked = 0;
  for (const auto& f : xml_files("config/scenarios")) {
    const std::string text = slurp(f);
    for (const auto& [pos, name] : spread(names(text, true), 12)) {
      std::string bad;
      const auto p = sb.write(f.filename().string(), misspell(text, pos, name, bad));
      expect_named(f.string(), bad, [&] {
        // An inline <autopilot> section is read with the scenario, strictly.
        const Scenario s = load_scenario(p.string());
        const auto ship = load_ship(s.ship);
        PilotContext ctx;
        ctx.model = ship.get();
        ctx.base_dir = p.parent_path().string();
        ctx.approach_speed = s.speed;
        ctx.approach_rps = 1.0;
        const PilotSpecPtr on_ship = s.pilot->for_ship(*ship);
        (on_ship ? on_ship : s.pilot)->make(ctx);
      });
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(MisspeltFields, AutopilotFiles) {
  Sandbox sb;
  int checked = 0;
  const auto l7 = load_ship("config/ships/kvlcc2_l7");
  const auto lng = load_ship("config/ships/qflex_lng");
  const auto kv = load_ship("config/ships/kvlcc2");
  for (const auto& f : xml_files("config/autopilots")) {
    const std::string stem = f.stem().string();
    const auto& ship = stem.rfind("l7_", 0) == 0 ? l7 : stem.rfind("qflex_", 0) == 0 ? lng : kv;
    const std::string text = slurp(f);
    for (const auto& [pos, name] : names(text, true)) {
      std::string bad;
      const auto p = sb.write(f.filename().string(), misspell(text, pos, name, bad));
      expect_named(f.string(), bad, [&] {
        const auto file = io::load_xml(p.string());
        PilotContext ctx;
        ctx.model = ship.get();
        ctx.base_dir = (fs::absolute("config/autopilots")).string();
        ctx.approach_speed = 1.0;
        ctx.approach_rps = 1.0;
        make_pilot(file, ctx);
        io::check_consumed(file);
      });
      ++checked;
    }
  }
  EXPECT_GT(checked, 200);
}

TEST(MisspeltFields, TracksCanalSectionsAndCalibration) {
  Sandbox sb;
  int checked = 0;
  for (const auto& f : xml_files("tracks")) {
    const std::string text = slurp(f);
    for (const auto& [pos, name] : names(text, true)) {
      std::string bad;
      const std::string m = misspell(text, pos, name, bad);
      expect_named(f.string(), bad, [&] { autopilot::parse_track_xml(m, f.string()); });
      ++checked;
    }
  }
  for (const auto& f : xml_files("bathymetry")) {
    const std::string text = slurp(f);
    for (const auto& [pos, name] : names(text, true)) {
      std::string bad;
      const auto p = sb.write(f.filename().string(), misspell(text, pos, name, bad));
      expect_named(f.string(), bad, [&] {
        const auto env = io::parse_xml(
            "<environment><bathymetry type=\"canal\" file=\"" + p.string() + "\"/></environment>",
            "environment");
        read_environment(env, ".");
      });
      ++checked;
    }
  }
  for (const auto& f : xml_files("config/calibration")) {
    const std::string text = slurp(f);
    for (const auto& [pos, name] : spread(names(text, true), 15)) {
      std::string bad;
      const auto p = sb.write(f.filename().string(), misspell(text, pos, name, bad));
      expect_named(f.string(), bad, [&] { analysis::read_calibration_spec(p.string()); });
      ++checked;
    }
  }
  EXPECT_GT(checked, 10);
}
