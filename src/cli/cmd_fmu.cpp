// ftsim fmu controller|ship: FMI 2.0 co-simulation units (docs/embedding.md, "FMUs"). A
// self-contained zip: modelDescription.xml (from the table of fmu/variables.hpp), resources/
// (the scenario, autopilot, track and ship files with their relative layout kept, and
// ftsim_fmu.cfg naming them), binaries/linux64/ (the FMU's binary, libftsim.so.0 and the
// libraries it needs beyond the base system, found next to this program: build/fmu/linux64 or
// <prefix>/lib/ftsim/fmu/linux64, made by tools/fmu_bundle.sh at build time).
#include <minizip/zip.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <set>
#include <sstream>

#include "command.hpp"
#include "ftsim/autopilot/pilots/heading_pilots.hpp"
#include "ftsim/c/ftsim.h"
#include "ftsim/core/error.hpp"
#include "ftsim/core/output_error.hpp"
#include "ftsim/fmu/variables.hpp"
#include "ftsim/io/xml_writer.hpp"
#include "ftsim/scenario/scenario.hpp"

namespace fs = std::filesystem;

namespace {

using namespace ftsim;
using fmu::Causality;
using fmu::Kind;
using fmu::Type;

struct FmuArgs {
  std::string autopilot, ship, scenario, track, out;
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Every file a file refers to by a relative (or absolute) path, and what those refer to: the
/// tokens of a text file (XML attribute values, input list fields) that name an existing file or
/// folder. A folder (a ship) is taken whole. The referring file's own folders are not taken.
class Crawl {
 public:
  std::set<fs::path> files;
  void add(const fs::path& p) {
    std::error_code ec;
    const fs::path c = fs::weakly_canonical(p, ec);
    if (ec || !fs::exists(c)) throw InputError(p.string() + ": no such file or folder");
    if (fs::is_directory(c)) {
      for (const auto& e : fs::recursive_directory_iterator(c))
        if (e.is_regular_file()) take(fs::weakly_canonical(e.path()));
    } else {
      take(c);
    }
  }

 private:
  std::uintmax_t bytes_ = 0;
  void take(const fs::path& f) {
    if (!files.insert(f).second) return;
    bytes_ += fs::file_size(f);
    if (bytes_ > (std::uintmax_t{1} << 30))
      throw InputError(f.string() + ": the FMU's resources would exceed 1 GiB");
    const std::string ext = f.extension().string();
    if (ext != ".xml" && ext != ".lst" && ext != ".txt") return;
    const std::string text = read_text(f);
    std::string token;
    const auto flush = [&] {
      if (token.size() > 1 && token.find_first_of("/.") != std::string::npos &&
          token.find_first_of("*?") == std::string::npos) {
        std::error_code ec;
        const fs::path p =
            fs::path(token).is_absolute() ? fs::path(token) : f.parent_path() / token;
        const fs::path c = fs::weakly_canonical(p, ec);
        if (!ec && fs::exists(c, ec) && c != f) {
          // not a folder that holds the referring file ("." / ".." would take a whole tree)
          const auto rel = fs::relative(f, c, ec);
          const bool ancestor = !ec && !rel.empty() && *rel.begin() != "..";
          if (!(fs::is_directory(c) && ancestor)) add(c);
        }
      }
      token.clear();
    };
    for (char ch : text) {
      if (std::isspace(static_cast<unsigned char>(ch)) || ch == '"' || ch == '\'' || ch == ',' ||
          ch == '<' || ch == '>' || ch == '=')
        flush();
      else
        token += ch;
    }
    flush();
  }
};

fs::path common_ancestor(const std::set<fs::path>& files) {
  fs::path base = files.begin()->parent_path();
  for (const auto& f : files) {
    while (fs::relative(f, base).begin()->string() == "..") base = base.parent_path();
  }
  return base;
}

std::string num(double x) {
  if (std::isinf(x)) return x > 0 ? "INF" : "-INF";  // xs:double
  std::ostringstream s;
  s << std::setprecision(17) << x;
  return s.str();
}

std::uint64_t fnv1a(const std::string& s, std::uint64_t h) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string guid_of(const std::string& content) {
  const std::uint64_t a = fnv1a(content, 0xcbf29ce484222325ULL);
  const std::uint64_t b = fnv1a(content + "ftsim", a ^ 0x9e3779b97f4a7c15ULL);
  std::ostringstream s;
  s << std::hex << std::setfill('0') << '{' << std::setw(8) << (a >> 32) << '-' << std::setw(4)
    << ((a >> 16) & 0xffff) << '-' << std::setw(4) << (a & 0xffff) << '-' << std::setw(4)
    << (b >> 48) << '-' << std::setw(12) << (b & 0xffffffffffffULL) << '}';
  return s.str();
}

/// The bundle of binaries made at build time (tools/fmu_bundle.sh).
fs::path binaries_folder() {
  if (const char* env = std::getenv("FTSIM_FMU_BINARIES")) return env;
  const fs::path exe = fs::read_symlink("/proc/self/exe").parent_path();
  for (const fs::path& p :
       {exe / "fmu" / "linux64", exe / ".." / "lib" / "ftsim" / "fmu" / "linux64"})
    if (fs::exists(p / "ftsim_fmu.so")) return p;
  throw InputError(
      "the FMU binaries (ftsim_fmu.so and its libraries) are not next to this "
      "program (" +
      (exe / "fmu" / "linux64").string() +
      "): build the target ftsim_fmu_bundle (it needs the shared C library, "
      "FTSIM_SHARED_C: not in a sanitizer build), or set FTSIM_FMU_BINARIES");
}

std::string model_description(Kind kind, const std::string& model_name, const std::string& guid,
                              const std::string& description,
                              const std::vector<fmu::Variable>& vars, double stop, double step) {
  const std::string id = kind == Kind::ship ? "ftsim_ship" : "ftsim_controller";
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"" << io::xml_escape(model_name)
    << "\" guid=\"" << guid << "\" description=\"" << io::xml_escape(description)
    << "\" generationTool=\"ftsim " << ftsim_version()
    << "\" variableNamingConvention=\"flat\" numberOfEventIndicators=\"0\">\n"
    << "  <CoSimulation modelIdentifier=\"" << id
    << "\" canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"false\" "
       "maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\" "
       "canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" "
       "canGetAndSetFMUstate=\"false\" canSerializeFMUstate=\"false\" "
       "providesDirectionalDerivative=\"false\"/>\n"
    << "  <UnitDefinitions>\n";
  for (const auto& u : fmu::unit_definitions()) {
    x << "    <Unit name=\"" << u.name << "\"><BaseUnit";
    if (u.m) x << " m=\"" << u.m << "\"";
    if (u.s) x << " s=\"" << u.s << "\"";
    if (u.rad) x << " rad=\"" << u.rad << "\"";
    x << "/></Unit>\n";
  }
  x << "  </UnitDefinitions>\n"
    << "  <LogCategories>\n"
    << "    <Category name=\"logStatusError\" description=\"a refused call: why\"/>\n"
    << "    <Category name=\"logEvents\" description=\"the run stopped, the autopilot "
       "finished\"/>\n"
    << "  </LogCategories>\n"
    << "  <DefaultExperiment startTime=\"0\" stopTime=\"" << num(stop) << "\" stepSize=\""
    << num(step) << "\"/>\n"
    << "  <ModelVariables>\n";
  std::vector<std::size_t> outputs;
  for (std::size_t k = 0; k < vars.size(); ++k) {
    const auto& v = vars[k];
    const bool real = v.type == Type::real;
    const bool discrete = !real || (kind == Kind::controller && v.causality == Causality::output);
    const char* causality = v.causality == Causality::input    ? "input"
                            : v.causality == Causality::output ? "output"
                                                               : "parameter";
    x << "    <!-- " << k + 1 << " --><ScalarVariable name=\"" << v.name << "\" valueReference=\""
      << v.value_reference << "\" description=\"" << io::xml_escape(v.description)
      << "\" causality=\"" << causality << "\" variability=\""
      << (v.causality == Causality::parameter ? "fixed"
          : discrete                          ? "discrete"
                                              : "continuous")
      << "\"";
    if (v.causality == Causality::parameter) x << " initial=\"exact\"";
    x << ">";
    if (v.causality == Causality::output) outputs.push_back(k + 1);
    const bool start = v.causality != Causality::output;
    if (real) {
      x << "<Real";
      if (!v.unit.empty()) x << " unit=\"" << v.unit << "\"";
      if (start) x << " start=\"" << num(v.start) << "\"";
      x << "/>";
    } else {
      x << "<Integer";
      if (start) x << " start=\"" << static_cast<int>(v.start) << "\"";
      x << "/>";
    }
    x << "</ScalarVariable>\n";
  }
  x << "  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n";
  for (auto i : outputs) x << "      <Unknown index=\"" << i << "\"/>\n";
  x << "    </Outputs>\n    <InitialUnknowns>\n";
  for (auto i : outputs) x << "      <Unknown index=\"" << i << "\"/>\n";
  x << "    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n";
  return x.str();
}

class Zip {
 public:
  explicit Zip(const std::string& path) : path_(path) {
    z_ = zipOpen64(path.c_str(), APPEND_STATUS_CREATE);
    if (!z_) throw OutputError(path, "cannot create the zip file");
  }
  ~Zip() {
    if (z_) zipClose(z_, nullptr);
  }
  void add(const std::string& name, const std::string& data) {
    zip_fileinfo info{};
    info.tmz_date.tm_mday = 1;  // 1980-01-01: the same bytes for the same inputs
    if (zipOpenNewFileInZip64(z_, name.c_str(), &info, nullptr, 0, nullptr, 0, nullptr, Z_DEFLATED,
                              1, data.size() >= 0xffffffffu) != ZIP_OK ||
        zipWriteInFileInZip(z_, data.data(), static_cast<unsigned>(data.size())) != ZIP_OK ||
        zipCloseFileInZip(z_) != ZIP_OK)
      throw OutputError(path_, "cannot write " + name + " into the zip file");
  }
  void close() {
    const int rc = zipClose(z_, nullptr);
    z_ = nullptr;
    if (rc != ZIP_OK) throw OutputError(path_, "cannot finish the zip file");
  }

 private:
  std::string path_;
  zipFile z_ = nullptr;
};

void ship_state(const std::string& scenario, ftsim_ship_info& info, ftsim_measurement& m) {
  ftsim_ship* h = nullptr;
  char msg[1024] = "";
  if (ftsim_ship_open_scenario(scenario.c_str(), &h, msg, sizeof msg) != FTSIM_OK)
    throw InputError(msg);
  ftsim_ship_get_info(h, &info);
  ftsim_ship_get_state(h, &m);
  ftsim_ship_close(&h);
}

void make_fmu(Kind kind, const FmuArgs& a) {
  std::string autopilot = a.autopilot, ship = a.ship, track = a.track;
  std::string model_name, description;
  if (!a.scenario.empty()) {
    const Scenario s = load_scenario(a.scenario);
    model_name = s.name;
    if (kind == Kind::controller) {
      if (autopilot.empty()) autopilot = s.autopilot_file;
      if (ship.empty()) ship = s.ship;
      if (track.empty())
        if (const auto* cfg = s.pilot ? autopilot::config_of(*s.pilot) : nullptr) {
          track = cfg->track_written;
          if (!track.empty() && !s.autopilot_file.empty() && track.front() != '/')
            track = (fs::path(s.autopilot_file).parent_path() / track).string();
        }
      if (autopilot.empty())
        throw InputError(a.scenario + ": the scenario names no autopilot file (give --autopilot)");
    }
  } else if (kind == Kind::ship) {
    throw InputError("ftsim fmu ship needs --scenario");
  } else if (autopilot.empty() || ship.empty()) {
    throw InputError("ftsim fmu controller needs --autopilot and --ship, or --scenario");
  }
  if (kind == Kind::controller && model_name.empty()) model_name = fs::path(autopilot).stem();

  // The layout and start values, as the FMU's binary will find them.
  fmu::Layout l;
  double stop = 0, step = 0;
  if (kind == Kind::ship) {
    ftsim_ship_info info;
    ftsim_measurement m;
    ship_state(a.scenario, info, m);
    l.n_rudders = info.n_rudders;
    l.n_propellers = info.n_propellers;
    l.has_pitch = info.has_pitch != 0;
    fmu::layout_from_state(m, l);
    stop = info.duration;
    step = info.control_period;
    description = "ftsim's ship model of scenario " + a.scenario +
                  " (inputs: orders; outputs: state and environment at the ship)";
  } else {
    ftsim_controller_options o;
    ftsim_controller_options_init(&o);
    ftsim_ship_info info{};
    if (!a.scenario.empty()) {
      ftsim_measurement m;
      ship_state(a.scenario, info, m);
      fmu::layout_from_state(m, l);
      o.control_period = info.control_period;
      o.environment_scenario = a.scenario.c_str();
    }
    if (!track.empty()) o.track_file = track.c_str();
    ftsim_controller* h = nullptr;
    char msg[1024] = "";
    if (ftsim_controller_open(autopilot.c_str(), ship.c_str(), &o, &h, msg, sizeof msg) != FTSIM_OK)
      throw InputError(msg);
    ftsim_controller_status st;
    ftsim_controller_status_get(h, &st);
    ftsim_controller_close(&h);
    l.n_rudders = st.n_rudders;
    l.n_propellers = st.n_propellers;
    l.has_pitch = st.has_pitch != 0;
    l.control_period = o.control_period;
    step = st.control_period;
    stop = a.scenario.empty() ? 600.0 : info.duration;
    description = "ftsim's track controller " + autopilot + " on ship " + ship +
                  " (inputs: the ship's state; outputs: orders and track errors)";
  }
  const auto vars = fmu::variables(kind, l);

  // Resources: the files with their relative layout.
  Crawl crawl;
  std::vector<std::pair<std::string, fs::path>> named;
  if (!a.scenario.empty()) named.emplace_back("scenario", a.scenario);
  if (kind == Kind::controller) {
    named.emplace_back("autopilot", autopilot);
    named.emplace_back("ship", ship);
    if (!track.empty()) named.emplace_back("track", track);
  }
  for (const auto& [key, p] : named) crawl.add(p);
  const fs::path base = common_ancestor(crawl.files);
  std::ostringstream cfg;
  cfg << "# ftsim FMU configuration (ftsim fmu): paths relative to resources/\n"
      << "kind " << (kind == Kind::ship ? "ship" : "controller") << "\n"
      << "control_period " << num(l.control_period) << "\n";
  for (const auto& [key, p] : named)
    cfg << key << " files/" << fs::relative(fs::weakly_canonical(p), base).generic_string() << "\n";
  std::string all = cfg.str();
  for (const auto& f : crawl.files) all += f.generic_string() + read_text(f);
  const std::string guid =
      guid_of(all + model_description(kind, model_name, "", description, vars, stop, step));
  cfg << "guid " << guid << "\n";

  const fs::path bin = binaries_folder();
  const std::string out = a.out + ".part";
  try {
    Zip z(out);
    z.add("modelDescription.xml",
          model_description(kind, model_name, guid, description, vars, stop, step));
    z.add("resources/ftsim_fmu.cfg", cfg.str());
    for (const auto& f : crawl.files)
      z.add("resources/files/" + fs::relative(f, base).generic_string(), read_text(f));
    const std::string id = kind == Kind::ship ? "ftsim_ship" : "ftsim_controller";
    std::vector<fs::path> libs;
    for (const auto& e : fs::directory_iterator(bin))
      if (e.is_regular_file()) libs.push_back(e.path());
    std::sort(libs.begin(), libs.end());
    for (const auto& p : libs) {
      const std::string name = p.filename() == "ftsim_fmu.so" ? id + ".so" : p.filename().string();
      z.add("binaries/linux64/" + name, read_text(p));
    }
    z.close();
  } catch (...) {
    std::error_code ignored;
    fs::remove(out, ignored);
    throw;
  }
  std::error_code ec;
  fs::rename(out, a.out, ec);
  if (ec) throw OutputError(a.out, "cannot rename " + out + ": " + ec.message());
  std::cout << a.out << ": FMI 2.0 co-simulation FMU "
            << (kind == Kind::ship ? "ftsim_ship" : "ftsim_controller") << ", " << vars.size()
            << " variables, " << crawl.files.size() << " resource files\n";
}

const ftsim::cli::Registrar kFmu("fmu", [](CLI::App& app) {
  auto* f = app.add_subcommand("fmu", "FMI 2.0 co-simulation units (docs/embedding.md)");
  f->require_subcommand(1);
  auto c = std::make_shared<FmuArgs>();
  auto* sc = f->add_subcommand("controller", "the track controller of an autopilot file as an FMU");
  sc->add_option("--autopilot", c->autopilot, "autopilot XML (default: the scenario's)");
  sc->add_option("--ship", c->ship, "the controller's ship folder (default: the scenario's)");
  sc->add_option("--scenario", c->scenario,
                 "a scenario: its autopilot, ship, track, environment and control period");
  sc->add_option("--track", c->track, "a track file instead of the autopilot's own");
  sc->add_option("--out", c->out, "the .fmu file to write")->required();
  sc->callback([c] { make_fmu(Kind::controller, *c); });
  auto s = std::make_shared<FmuArgs>();
  auto* ss = f->add_subcommand("ship", "the ship model of a scenario as an FMU");
  ss->add_option("--scenario", s->scenario, "scenario XML (ship, environment, initial state)")
      ->required();
  ss->add_option("--out", s->out, "the .fmu file to write")->required();
  ss->callback([s] { make_fmu(Kind::ship, *s); });
});

}  // namespace
