// The ftsim command line. Subcommands register themselves (see command.hpp).
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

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
  add_output_flags(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return finish_stdout(app.exit(e));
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
