// Mutation fuzzing of the file readers: every shipped XML file, damaged in many seeded random
// ways, must either load or fail with an InputError — never crash, hang, or throw anything else.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "ftsim/autopilot/io/autopilot_config.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/shipfile/ship_loader.hpp"

namespace fs = std::filesystem;
using namespace ftsim;

namespace {

std::vector<fs::path> shipped_xml() {
  std::vector<fs::path> out;
  for (const char* dir : {"config", "bathymetry", "tracks"}) {
    const fs::path root = fs::path(FTSIM_SOURCE_DIR) / dir;
    if (!fs::exists(root)) continue;
    for (const auto& e : fs::recursive_directory_iterator(root))
      if (e.is_regular_file() && e.path().extension() == ".xml") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string mutate(std::string s, std::mt19937& rng) {
  static const std::vector<std::string> tokens = {"<",
                                                  ">",
                                                  "\"",
                                                  ";",
                                                  "nan",
                                                  "inf",
                                                  "-1e308",
                                                  "1e999",
                                                  "</coeff>",
                                                  "<row>",
                                                  "<col name=\"x\"/>",
                                                  "&",
                                                  "\x00",
                                                  "\xff",
                                                  "=",
                                                  "  ",
                                                  "\n",
                                                  "-",
                                                  "0",
                                                  "type=\"integer\"",
                                                  "unit=\"furlong\""};
  const int n = 1 + static_cast<int>(rng() % 4);
  for (int k = 0; k < n && !s.empty(); ++k) {
    const std::size_t pos = rng() % s.size();
    switch (rng() % 4) {
      case 0:  // delete a range
        s.erase(pos, 1 + rng() % 40);
        break;
      case 1:  // insert a token
        s.insert(pos, tokens[rng() % tokens.size()]);
        break;
      case 2: {  // duplicate a range
        const std::string part = s.substr(pos, 1 + rng() % 80);
        s.insert(rng() % s.size(), part);
        break;
      }
      default:  // replace a digit
        for (std::size_t i = pos; i < s.size(); ++i)
          if (std::isdigit(static_cast<unsigned char>(s[i]))) {
            s[i] = "0123456789.-e"[rng() % 13];
            break;
          }
    }
  }
  return s;
}

}  // namespace

TEST(ParserFuzz, ShippedFilesMutatedGiveInputErrorsOnly) {
  const auto files = shipped_xml();
  ASSERT_FALSE(files.empty());
  std::mt19937 rng(20261213);
  const fs::path tmp = fs::temp_directory_path() / "ftsim_fuzz";
  fs::create_directories(tmp);
  int parsed = 0, rejected = 0;
  for (const auto& f : files) {
    const std::string text = read(f);
    const bool is_ship = f.filename() == "ship.xml";
    for (int i = 0; i < 60; ++i) {
      const std::string m = mutate(text, rng);
      try {
        if (is_ship) {
          // Load as a ship folder: the mutated ship.xml next to copies of its other files.
          for (const auto& e : fs::directory_iterator(f.parent_path()))
            if (e.path().filename() != "ship.xml")
              fs::copy_file(e.path(), tmp / e.path().filename(),
                            fs::copy_options::overwrite_existing);
          std::ofstream(tmp / "ship.xml", std::ios::binary) << m;
          load_ship(tmp.string());
        } else {
          const io::XmlSection sec = io::parse_xml(m, f.string());
          // Autopilot files (thesis 10.2) also go through their typed reader.
          if (f.parent_path().filename() == "autopilots" && sec.has("type_auto")) {
            const std::string type = sec.string("type_auto");
            if (type == "COURSECONTROL" || type == "TRACKCONTROL" || type == "VOLG_BAAN")
              autopilot::read_autopilot_config(sec, f.parent_path().string());
          }
        }
        ++parsed;
      } catch (const InputError&) {
        ++rejected;
      } catch (const std::exception& e) {
        ADD_FAILURE() << f << " mutation " << i << ": not an InputError: " << e.what();
      }
    }
  }
  EXPECT_GT(rejected, 0);
  RecordProperty("parsed", parsed);
  RecordProperty("rejected", rejected);
}
