// The ftsim command line. Subcommands register themselves (see command.hpp).
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "command.hpp"
#include "ftsim/core/blas_threads.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/core/output_error.hpp"
#include "ftsim/record/safe_output.hpp"

namespace ftsim::cli {
std::vector<CommandEntry>& command_registry() {
  static std::vector<CommandEntry> r;
  return r;
}
int& exit_code() {
  static int code = 0;
  return code;
}
}  // namespace ftsim::cli

namespace {
/// Every number option (CLI11 type FLOAT, also in vectors) takes finite values only: NaN and inf
/// parse as doubles and would be dropped or misread by the command (`mesh --origin-lat nan`).
void finite_numbers_only(CLI::App& app) {
  const CLI::Validator finite(
      [](std::string& s) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (end == s.c_str() || *end != '\0' || std::isfinite(v)) return {};  // (CLI11 converts)
        return "value '" + s + "' is not a finite number";
      },
      "", "finite");
  for (CLI::Option* o : app.get_options())
    if (o->get_type_name().find("FLOAT") != std::string::npos) o->check(finite);
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    finite_numbers_only(*sub);
}

/// --force and --follow-symlinks on every subcommand that writes (record/safe_output.hpp).
void add_output_flags(CLI::App& app) {
  auto& p = ftsim::output::policy();
  for (CLI::App* s : app.get_subcommands({})) {
    bool writes = false;
    for (const char* o : {"--out", "--nodes", "--output", "--write-autopilot"})
      writes = writes || s->get_option_no_throw(o) != nullptr;
    if (!writes) continue;
    s->add_flag("--force", p.force,
                "write into an existing non-empty folder that is not an ftsim output (its other "
                "files are kept; docs/bad_inputs.md, Outputs)");
    s->add_flag("--follow-symlinks", p.follow_symlinks,
                "write to the file or folder a symbolic link output names (refused by default)");
  }
}

/// Whatever is still buffered for stdout is written: a failure (a full disk, `> /dev/full`) is
/// an output error, exit 3, not a silent 0.
int finish_stdout(int code) {
  std::cout.flush();
  const bool ok = static_cast<bool>(std::cout) && std::fflush(stdout) == 0 && !std::ferror(stdout);
  if (ok) return code;
  std::cerr << "ftsim: output error: stdout: write failed: " << std::strerror(errno) << "\n";
  return code == 0 ? 3 : code;
}
}  // namespace

int main(int argc, char** argv) {
  ftsim::output::install_signal_cleanup();  // SIGINT/SIGTERM leave no temporary outputs
  ftsim::stop_idle_blas_threads();          // (core/blas_threads.hpp: ~0.1 s of spinning otherwise)
  CLI::App app{"ftsim - fast-time ship manoeuvring simulator"};
  app.require_subcommand(1);
  auto& reg = ftsim::cli::command_registry();
  std::sort(reg.begin(), reg.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  for (auto& c : reg) c.setup(app);
  finite_numbers_only(app);
  add_output_flags(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; a misspelt, missing or malformed option is an input error
    // (exit 2, as documented), not CLI11's own codes 100-120. The message names the option.
    // CLI11 reports a missing required option before an unknown one: name the unknown first
    // (`zigzag --speed-knn 5` said only "--ship is required").
    const std::vector<std::string> extra = app.remaining(true);
    if (e.get_exit_code() != 0 && !extra.empty() && !dynamic_cast<const CLI::ExtrasError*>(&e)) {
      std::string list;
      for (const auto& x : extra) list += " " + x;
      std::cerr << "The following arguments were not expected:" << list << "\n";
    }
    return finish_stdout(app.exit(e) == 0 ? 0 : 2);
  } catch (const ftsim::InputError& e) {
    std::cerr << "ftsim: input error: " << e.what() << "\n";
    return 2;
  } catch (const ftsim::OutputError& e) {
    std::cerr << "ftsim: output error: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "ftsim: error: " << e.what() << "\n";
    return 1;
  }
  return finish_stdout(ftsim::cli::exit_code());
}
