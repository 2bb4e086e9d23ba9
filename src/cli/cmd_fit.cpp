// ftsim fit SPEC.xml [--out DIR] [--json]: fit a ship's coefficients to free-running records by
// multiple shooting (docs/fit.md); writes the fitted ship with fit_report.md / .json.
#include <iostream>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "ftsim/analysis/fit.hpp"
#include "ftsim/core/error.hpp"

namespace {

struct FitArgs {
  std::string spec, out;
  bool json = false, quiet = false, no_loo = false;
  int threads = 2;
};

const ftsim::cli::Registrar kFit("fit", [](CLI::App& app) {
  auto a = std::make_shared<FitArgs>();
  auto* s = app.add_subcommand(
      "fit", "Fit a ship's coefficients to free-running records (multiple shooting, Ceres)");
  s->add_option("spec", a->spec, "fit spec (e.g. config/fits/esso_osaka.xml)")->required();
  s->add_option("--out", a->out,
                "folder of the fitted ship and its report (default: the spec's "
                "output_ship)");
  s->add_flag("--json", a->json, "print fit_report.json to stdout (else the markdown report)");
  s->add_flag("--quiet", a->quiet, "no progress log on stderr");
  s->add_flag("--no-leave-one-out", a->no_loo, "skip the leave-one-record-out refits");
  s->add_option("--threads", a->threads, "threads over segments (default 2)");
  s->callback([a] {
    using namespace ftsim::analysis;
    const FitSpec spec = read_fit_spec(a->spec);
    FitOptions o;
    o.progress = a->quiet ? nullptr : &std::cerr;
    o.threads = a->threads;
    o.leave_one_out = !a->no_loo;
    const FitResult r = fit(spec, o);
    const std::string out = a->out.empty() ? spec.output_ship : a->out;
    write_fit(spec, r, out);
    if (a->json)
      std::cout << fit_report_json(spec, r).dump(2) << "\n";
    else
      std::cout << fit_report_markdown(spec, r) << "\nwrote " << out
                << " (ship, fit_report.md, fit_report.json)\n";
  });
});

}  // namespace
