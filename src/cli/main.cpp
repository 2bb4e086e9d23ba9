// The ftsim command line. Subcommands register themselves (see command.hpp).
#include <algorithm>
#include <iostream>

#include "command.hpp"
#include "ftsim/core/blas_threads.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/core/output_error.hpp"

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

int main(int argc, char** argv) {
  ftsim::stop_idle_blas_threads();  // (core/blas_threads.hpp: ~0.1 s of spinning otherwise)
  CLI::App app{"ftsim - fast-time ship manoeuvring simulator"};
  app.require_subcommand(1);
  auto& reg = ftsim::cli::command_registry();
  std::sort(reg.begin(), reg.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  for (auto& c : reg) c.setup(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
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
  return ftsim::cli::exit_code();
}
