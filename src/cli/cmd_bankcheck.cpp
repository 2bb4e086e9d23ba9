// `ftsim bankcheck [--data DIR] [--json]`: the bank-interaction and squat models against the
// Lataire, Vantorre & Eloot (2009) open data (see docs/bank_model.md).
#include <cstdio>
#include <iostream>
#include <sstream>

#include "command.hpp"
#include "ftsim/environment/bank_open_data.hpp"

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

void run(const std::string& dir, bool json) {
  using namespace ftsim::bankdata;
  const DataSet d = load(dir);
  const Summary s = check(d);
  const auto& c = s.coeff;
  std::ostringstream o;
  if (json) {
    o << "{\n  \"coefficients\": {\"a_y0\": " << c.a_y0 << ", \"a_y1\": " << c.a_y1
      << ", \"a_yT\": " << c.a_yT << ", \"a_n0\": " << c.a_n0 << ", \"a_n1\": " << c.a_n1
      << ", \"a_nT\": " << c.a_nT << "},\n  \"tests\": [\n";
    for (std::size_t i = 0; i < s.rows.size(); ++i) {
      const Row& r = s.rows[i];
      o << "    {\"test\": \"" << r.test << "\", \"drift\": " << (r.drift ? "true" : "false")
        << ", \"chi\": " << r.p.bank.chi << ", \"Y_meas\": " << r.t->y_meas
        << ", \"Y_pred\": " << r.p.y << ", \"Y_loo\": " << r.y_loo
        << ", \"N_meas\": " << r.t->n_meas << ", \"N_pred\": " << r.p.n
        << ", \"N_loo\": " << r.n_loo << ", \"zF_meas_mm\": " << r.t->zf_meas * 1e3
        << ", \"zF_pred_mm\": " << r.p.zf * 1e3 << ", \"zA_meas_mm\": " << r.t->za_meas * 1e3
        << ", \"zA_pred_mm\": " << r.p.za * 1e3 << "}" << (i + 1 < s.rows.size() ? "," : "")
        << "\n";
    }
    o << "  ],\n  \"summary\": {\"sign_Y\": " << s.sign_y_ok << ", \"sign_N\": " << s.sign_n_ok
      << ", \"sign_Y_loo\": " << s.sign_y_loo_ok << ", \"sign_N_loo\": " << s.sign_n_loo_ok
      << ", \"tests\": " << s.n_tests << ", \"rms_Y\": " << s.rms_y << ", \"rms_N\": " << s.rms_n
      << ", \"rms_Y_loo\": " << s.rms_y_loo << ", \"rms_N_loo\": " << s.rms_n_loo
      << ", \"rms_Y_meas\": " << s.rms_y_meas << ", \"rms_N_meas\": " << s.rms_n_meas
      << ", \"rms_z_tests_mm\": " << s.rms_z_tests * 1e3
      << ", \"rms_z_subset1_mm\": " << s.rms_z_subset1 * 1e3 << "}\n}\n";
  } else {
    o << "Bank model (B1)-(B5) fitted to the 8 zero-drift tests (least squares):\n"
      << "  a_y0 " << c.a_y0 << "  a_y1 " << c.a_y1 << "  a_yT " << c.a_yT << "\n"
      << "  a_n0 " << c.a_n0 << "  a_n1 " << c.a_n1 << "  a_nT " << c.a_nT << "\n"
      << "test bank UKC   chi   | Y meas  pred   LOO [N] | N meas  pred   LOO [Nm] | zF meas pred "
         "| zA meas pred [mm]\n";
    for (const Row& r : s.rows) {
      const auto& t = *r.t;
      o << "  " << r.test << (r.drift ? "*" : " ") << "  " << t.bank
        << std::string(4 - t.bank.size(), ' ') << fmt("%4.0f", 100 * (t.depth - t.draft) / t.draft)
        << fmt(" %6.3f", r.p.bank.chi) << " |" << fmt(" %6.2f", t.y_meas) << fmt(" %6.2f", r.p.y)
        << fmt(" %6.2f", r.y_loo) << "     |" << fmt(" %7.2f", t.n_meas) << fmt(" %7.2f", r.p.n)
        << fmt(" %7.2f", r.n_loo) << "   |" << fmt(" %5.2f", t.zf_meas * 1e3)
        << fmt(" %5.2f", r.p.zf * 1e3) << "  |" << fmt(" %5.2f", t.za_meas * 1e3)
        << fmt(" %5.2f", r.p.za * 1e3) << "\n";
    }
    o << "  (* drift test: includes the Clarke (1983) hull drift force; not in the fit)\n"
      << "signs right: Y " << s.sign_y_ok << "/" << s.n_tests << ", N " << s.sign_n_ok << "/"
      << s.n_tests << " (leave-one-out: Y " << s.sign_y_loo_ok << ", N " << s.sign_n_loo_ok << ")\n"
      << "rms error, zero-drift tests: Y " << fmt("%.2f", s.rms_y) << " N (LOO "
      << fmt("%.2f", s.rms_y_loo) << ") of rms measured " << fmt("%.2f", s.rms_y_meas) << "; N "
      << fmt("%.2f", s.rms_n) << " Nm (LOO " << fmt("%.2f", s.rms_n_loo) << ") of "
      << fmt("%.2f", s.rms_n_meas) << "\n"
      << "subset 1 (bank V, h 0.243 m, T 0.180 m, propeller stopped): speed y0 | zF zA meas | s "
         "pred [mm]\n";
    for (const auto& [pt, sq] : s.subset1)
      o << fmt("  %5.3f", pt.speed) << fmt(" %6.3f", pt.y0) << " |" << fmt(" %5.2f", pt.zf * 1e3)
        << fmt(" %5.2f", pt.za * 1e3) << " |" << fmt(" %5.2f", sq.sinkage * 1e3)
        << fmt("  (K_s %.2f)", sq.k_s) << "\n";
    o << "sinkage rms error: tests " << fmt("%.2f", s.rms_z_tests * 1e3) << " mm (mean measured "
      << fmt("%.2f", s.mean_z_meas_tests * 1e3) << "), subset 1 "
      << fmt("%.2f", s.rms_z_subset1 * 1e3) << " mm (mean measured "
      << fmt("%.2f", s.mean_z_meas_subset1 * 1e3) << ")\n";
  }
  std::cout << o.str();
}

const ftsim::cli::Registrar reg("bankcheck", [](CLI::App& app) {
  auto* s = app.add_subcommand("bankcheck",
                               "bank and squat models vs the Lataire et al. (2009) open data");
  auto dir = std::make_shared<std::string>(std::string(FTSIM_SOURCE_DIR) +
                                           "/../shared/data/bank_open_data");
  auto json = std::make_shared<bool>(false);
  s->add_option("--data", *dir, "folder of the open data set (with csv/)");
  s->add_flag("--json", *json, "JSON output");
  s->callback([dir, json] { run(*dir, *json); });
});

}  // namespace
