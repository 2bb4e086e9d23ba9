// ftsim._native: the C++ engine in-process for the Python package (python/ftsim). A thin layer:
// every function calls the library entry points the CLI uses (scenario/run_plan.hpp,
// scenario/manoeuvre_scenario.hpp, study/batch.hpp); the Python modules turn the results into
// pandas objects. Runs release the GIL. The trajectory is one row-major buffer of doubles
// (record/array_sink.hpp) handed to NumPy as is: the array owns the buffer, no value is copied.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/map.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>
#include <time.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "ftsim/analysis/grey_relational.hpp"
#include "ftsim/analysis/identification.hpp"
#include "ftsim/analysis/pid_tuning.hpp"
#include "ftsim/autopilot/metrics.hpp"
#include "ftsim/autopilot/pilots/heading_pilots.hpp"
#include "ftsim/core/blas_threads.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/core/output_error.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/manoeuvres/manoeuvre_spec.hpp"
#include "ftsim/planning/grid_map.hpp"
#include "ftsim/planning/planner.hpp"
#include "ftsim/record/array_sink.hpp"
#include "ftsim/scenario/manoeuvre_scenario.hpp"
#include "ftsim/scenario/run_plan.hpp"
#include "ftsim/scenario/run_to_folder.hpp"
#include "ftsim/scenario/scenario_reader.hpp"
#include "ftsim/shipfile/ship_loader.hpp"
#include "ftsim/study/batch.hpp"
#include "ftsim/study/runner.hpp"
#include "native_ship.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace ftsim_py {
void bind_steering(nb::module_& m);  // steering.cpp: Simulation, Controller, ship tables
void bind_mesh(nb::module_& m);      // mesh.cpp: point queries of mesh files (Environment)
}  // namespace ftsim_py

namespace {

double thread_cpu() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// A loaded ship: the folder it came from and the model (constant, shared by every run).
using ftsim_py::Ship;

Ship load(const std::string& folder) {
  std::shared_ptr<const ftsim::ShipModel> m;
  {
    nb::gil_scoped_release unlocked;
    m = ftsim::load_ship(folder);
  }
  return Ship{folder, std::move(m), nullptr};
}

/// The results of one run as plain Python objects (the package wraps them).
nb::dict run_result(ftsim::RunOutput& out, ftsim::ArraySink& rows) {
  nb::dict d;
  nb::list cols;
  for (const auto& c : rows.columns()) cols.append(nb::make_tuple(c.name, c.unit));
  d["columns"] = cols;
  // The buffer moves to the heap and the NumPy array owns it (freed with the array).
  auto* buf = new std::vector<double>(std::move(rows.data()));
  nb::capsule owner(buf, [](void* p) noexcept { delete static_cast<std::vector<double>*>(p); });
  const std::size_t nc = rows.columns().size();
  const std::size_t nr = nc ? buf->size() / nc : 0;
  d["data"] = nb::cast(nb::ndarray<nb::numpy, double, nb::ndim<2>>(buf->data(), {nr, nc}, owner),
                       nb::rv_policy::reference);
  nb::list events;
  for (const auto& e : out.result.events)
    events.append(nb::make_tuple(e.t, e.kind, e.detail, e.x, e.y));
  d["events"] = events;
  d["summary"] = out.summary.dump();
  d["warnings"] = out.result.warnings;
  d["failure"] = out.result.failure;
  return d;
}

/// Run a scenario: in memory, or (out given) also writing the folder like `ftsim run --out`
/// (with the `extra` files, e.g. the generated autopilot.xml).
nb::dict run(const ftsim::Scenario& s, const std::optional<Ship>& ship,
             const std::optional<std::string>& out,
             const std::vector<std::pair<std::string, std::string>>& extra) {
  ftsim::ArraySink rows;
  ftsim::RunOutput o;
  {
    nb::gil_scoped_release unlocked;
    auto model = ship ? ship->model : nullptr;
    if (out)
      o = ftsim::run_to_folder(s, *out, model, &rows, extra);
    else
      o = ftsim::run_scenario(s, model, ftsim::RunRecording{&rows, false});
  }
  return run_result(o, rows);
}

/// One row of the batch table per case, in order (ftsim::run_batch: the code of `ftsim batch`).
nb::list run_batch(const std::vector<std::tuple<std::string, ftsim::Scenario, std::string>>& cases,
                   const std::map<std::string, Ship>& ships, int jobs) {
  std::vector<ftsim::BatchCase> bc;
  for (const auto& [id, s, err] : cases) bc.push_back(ftsim::BatchCase{id, s, err});
  ftsim::Resources resources;
  for (const auto& [k, v] : ships) resources.put_ship(k, v.model);
  std::vector<ftsim::BatchResult> res;
  {
    nb::gil_scoped_release unlocked;
    res = ftsim::run_batch(bc, jobs, "", resources);
  }
  nb::list rows;
  for (const auto& r : res) {
    nb::dict d;
    d["id"] = r.id;
    d["ok"] = r.ok;
    d["error"] = r.error;
    d["end_reason"] = r.end_reason;
    d["sailed_time"] = r.sailed_time;
    d["events"] = r.events;
    d["kpis"] = r.kpis.is_null() ? std::string("{}") : r.kpis.dump();
    rows.append(d);
  }
  return rows;
}

/// Run `work` on a thread of its own while Python's thread waits with the GIL released and, every
/// 20 ms, runs Python's signal handlers (PyErr_CheckSignals; `tick`, if given, runs there too,
/// with the GIL: progress callbacks). On KeyboardInterrupt (Ctrl-C) `cancel` is set: the runs,
/// which test it once per tick (SimConfig::cancel), end within a tick and keep their rows so far.
/// Returns whether it was interrupted; another exception of a handler is raised after the work
/// has stopped.
template <class Work>
bool interruptible(std::atomic<bool>& cancel, Work&& work,
                   const std::function<void()>* tick = nullptr) {
  std::mutex mu;
  std::condition_variable cv;
  bool done = false;
  std::exception_ptr failed;
  std::thread worker([&] {
    try {
      work();
    } catch (...) {
      failed = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(mu);
    done = true;
    cv.notify_all();
  });
  std::optional<nb::python_error> raised;
  for (;;) {
    bool finished;
    {
      nb::gil_scoped_release unlocked;
      std::unique_lock<std::mutex> lock(mu);
      finished = cv.wait_for(lock, std::chrono::milliseconds(20), [&] { return done; });
    }
    if (finished) break;
    if (raised) continue;
    try {
      if (PyErr_CheckSignals() != 0) throw nb::python_error();
      if (tick) (*tick)();
    } catch (nb::python_error& e) {
      cancel = true;
      raised.emplace(std::move(e));
    }
  }
  {
    nb::gil_scoped_release unlocked;
    worker.join();
  }
  if (raised && !raised->matches(PyExc_KeyboardInterrupt)) throw std::move(*raised);
  if (failed) std::rethrow_exception(failed);
  return raised.has_value();
}

/// ftsim.run's Ctrl-C-aware run (as run(), with d["interrupted"]).
nb::dict run_interruptible(const ftsim::Scenario& s, const std::optional<Ship>& ship,
                           const std::optional<std::string>& out,
                           const std::vector<std::pair<std::string, std::string>>& extra) {
  ftsim::ArraySink rows;
  ftsim::RunOutput o;
  std::atomic<bool> cancel{false};
  ftsim::Scenario sc = s;
  sc.cancel = &cancel;
  auto model = ship ? ship->model : nullptr;
  const bool stopped = interruptible(cancel, [&] {
    if (out)
      o = ftsim::run_to_folder(sc, *out, model, &rows, extra);
    else
      o = ftsim::run_scenario(sc, model, ftsim::RunRecording{&rows, false});
  });
  nb::dict d = run_result(o, rows);
  d["interrupted"] = stopped;
  return d;
}

/// The batch of ftsim::run_batch (the same rows: its on_run and on_failure), on study::run_pool
/// directly for what Python adds: Ctrl-C (the finished rows kept, the others marked), a progress
/// callback progress(done, total) on Python's thread, and optionally each case's trajectory.
nb::dict run_pool_cases(
    const std::vector<std::tuple<std::string, ftsim::Scenario, std::string>>& cases,
    const std::map<std::string, Ship>& ships, int jobs, std::optional<nb::callable> progress,
    bool trajectories) {
  std::atomic<bool> cancel{false};
  std::vector<ftsim::Scenario> scen;
  scen.reserve(cases.size());
  std::vector<ftsim::study::PoolCase> pool;
  std::vector<ftsim::BatchResult> res(cases.size());
  std::vector<ftsim::Trajectory> traj(cases.size());
  std::vector<char> finished(cases.size(), 0);
  for (const auto& [id, s, err] : cases) {
    scen.push_back(s);
    scen.back().cancel = &cancel;
  }
  for (std::size_t i = 0; i < cases.size(); ++i) {
    pool.push_back({std::get<0>(cases[i]), &scen[i], std::get<2>(cases[i])});
    res[i].id = std::get<0>(cases[i]);
  }
  ftsim::Resources resources;
  for (const auto& [k, v] : ships) resources.put_ship(k, v.model);
  std::atomic<std::size_t> done{0};
  ftsim::study::PoolHooks h;
  h.keep_trajectory = trajectories;
  h.on_run = [&](std::size_t i, const ftsim::RunOutput& out, const std::string&) {
    ftsim::BatchResult& r = res[i];
    r.ok = out.result.failure.empty();
    r.error = out.result.failure;
    if (trajectories) traj[i] = out.result.trajectory;
    finished[i] = out.result.end_reason != "interrupted";
    if (!r.ok) return;
    r.end_reason = out.result.end_reason;
    r.sailed_time = out.result.sailed_time;
    r.kpis = out.kpis;
    r.events = out.result.events.size();
  };
  h.on_failure = [&](std::size_t i, const std::string& error) {
    res[i].ok = false;
    res[i].error = error;
    finished[i] = 1;  // a case that could not run (not the interruption's doing)
  };
  h.on_done = [&](std::size_t, bool) { ++done; };
  std::size_t reported = 0;
  const std::function<void()> tick = [&] {
    const std::size_t n = done.load();
    if (progress && n != reported) (*progress)(n, cases.size());
    reported = n;
  };
  const bool stopped = interruptible(
      cancel, [&] { ftsim::study::run_pool(pool, jobs, "", resources, h); }, &tick);
  if (progress && reported != done.load()) (*progress)(done.load(), cases.size());
  nb::list rows;
  for (std::size_t i = 0; i < res.size(); ++i) {
    const auto& r = res[i];
    nb::dict d;
    d["id"] = r.id;
    d["ok"] = r.ok;
    d["error"] = r.error;
    d["end_reason"] = r.end_reason;
    d["sailed_time"] = r.sailed_time;
    d["events"] = r.events;
    d["kpis"] = r.kpis.is_null() ? std::string("{}") : r.kpis.dump();
    d["finished"] = finished[i] != 0;
    if (trajectories) {
      nb::list cols;
      for (const auto& c : traj[i].columns) cols.append(nb::make_tuple(c.name, c.unit));
      d["columns"] = cols;
      auto* buf = new std::vector<double>();
      for (const auto& row : traj[i].rows) buf->insert(buf->end(), row.begin(), row.end());
      nb::capsule owner(buf, [](void* p) noexcept { delete static_cast<std::vector<double>*>(p); });
      const std::size_t nc = traj[i].columns.size();
      const std::size_t nr = nc ? buf->size() / nc : 0;
      d["data"] =
          nb::cast(nb::ndarray<nb::numpy, double, nb::ndim<2>>(buf->data(), {nr, nc}, owner),
                   nb::rv_policy::reference);
    }
    rows.append(d);
  }
  nb::dict out;
  out["rows"] = rows;
  out["interrupted"] = stopped;
  return out;
}

/// A Trajectory (rows) from the columns and the row-major array of a Result.
ftsim::Trajectory trajectory(const std::vector<std::pair<std::string, std::string>>& columns,
                             const nb::ndarray<const double, nb::ndim<2>, nb::c_contig>& data) {
  ftsim::Trajectory t;
  for (const auto& [n, u] : columns) t.columns.push_back({n, u});
  if (data.shape(1) != columns.size())
    throw ftsim::InputError("trajectory: " + std::to_string(data.shape(1)) +
                            " columns of data for " + std::to_string(columns.size()) + " names");
  const double* p = data.data();
  for (std::size_t i = 0; i < data.shape(0); ++i)
    t.rows.emplace_back(p + i * columns.size(), p + (i + 1) * columns.size());
  return t;
}

/// The design functions (docs/design_workflow.md) on their library entry points.
void bind_design(nb::module_& m) {
  namespace an = ftsim::analysis;
  m.def(
      "identify",
      [](std::vector<double> t, std::vector<double> r, std::vector<double> delta,
         const std::string& model, const std::string& method) {
        const an::SteeringModel mm = an::parse_steering_model(model);
        const an::IdentMethod me = an::parse_ident_method(method);
        an::SteeringFit f;
        {
          nb::gil_scoped_release unlocked;
          f = an::identify_steering(
              an::SteeringRecord{std::move(t), std::move(r), std::move(delta)}, mm, me);
        }
        nb::dict d;
        d["model"] = an::to_string(mm);
        d["method"] = an::to_string(me);
        d["K"] = f.p.K;
        d["T"] = f.p.T;
        d["T1"] = f.p.T1;
        d["T2"] = f.p.T2;
        d["T3"] = f.p.T3;
        d["alpha"] = f.p.alpha;
        d["delta0"] = f.p.delta0;
        d["rmse"] = f.rmse;
        d["amplitude"] = f.amplitude;
        d["std_error"] = f.std_error;
        d["gamma"] = f.gamma;
        d["sigma"] = f.sigma;
        d["iterations"] = f.iterations;
        return d;
      },
      "t"_a, "r"_a, "delta"_a, "model"_a, "method"_a,
      "Steering model from t (s), r (rad/s), delta (rad, starboard > 0); SI results.");
  m.def(
      "read_steering_record",
      [](const std::string& csv, const std::string& time, const std::string& yaw_rate,
         const std::string& rudder, bool positive_port, double from, double to) {
        an::RecordColumns c;
        c.time = time;
        c.yaw_rate = yaw_rate;
        c.rudder = rudder;
        c.rudder_positive_port = positive_port;
        c.from = from;
        c.to = to;
        const an::SteeringRecord rec = an::read_steering_record(csv, c);
        return std::make_tuple(rec.t, rec.r, rec.delta);
      },
      "csv"_a, "time"_a, "yaw_rate"_a, "rudder"_a, "rudder_positive_port"_a, "t_from"_a, "t_to"_a);
  m.def("steering_to_full_scale", [](double K, double T, double T1, double T2, double T3,
                                     double alpha, double delta0, double lambda) {
    an::SteeringParams p{K, T, T1, T2, T3, alpha, delta0};
    const an::SteeringParams q = an::steering_to_full_scale(p, lambda);
    return std::make_tuple(q.K, q.T, q.T1, q.T2, q.T3, q.alpha, q.delta0);
  });
  m.def(
      "tune_heading_pid",
      [](const std::string& method, double K, double T, std::optional<double> beta,
         std::optional<double> scale, double zeta, std::optional<double> omega_n,
         std::optional<double> omega_b, std::optional<double> n) {
        an::PidTuningRequest q;
        q.method = method;
        q.K = K;
        q.T = T;
        q.beta = beta;
        q.scale = scale;
        q.zeta = zeta;
        q.omega_n = omega_n;
        q.omega_b = omega_b;
        q.n = n;
        return an::tune_heading_pid(q).values;
      },
      "method"_a, "K"_a, "T"_a, "beta"_a.none(), "scale"_a.none(), "zeta"_a, "omega_n"_a.none(),
      "omega_b"_a.none(), "n"_a.none());
  m.def("performance_metrics", [](const std::vector<std::pair<std::string, std::string>>& columns,
                                  const nb::ndarray<const double, nb::ndim<2>, nb::c_contig>& data,
                                  const std::string& rudder, double from, double to) {
    const auto pm =
        ftsim::autopilot::performance_metrics(trajectory(columns, data), rudder, from, to);
    return std::make_tuple(pm.mTEI_m, pm.MTE_m, pm.mRI_deg, pm.mRTV_deg, pm.mHEI_deg);
  });
  m.def("grey_relational_ranking", [](const std::vector<std::string>& names,
                                      const std::vector<std::vector<std::optional<double>>>& values,
                                      const std::vector<double>& weights) {
    std::vector<an::Alternative> alts;
    for (std::size_t i = 0; i < names.size(); ++i) alts.push_back({names[i], values.at(i)});
    const an::GreyRanking g = an::grey_relational_ranking(alts, weights);
    return std::make_tuple(g.degree, g.rank);
  });
  m.def("index_names", &an::index_names);
  m.def(
      "plan_on_map",
      [](const std::string& map_png, double resolution, int threshold, double sx, double sy,
         double gx, double gy, const std::string& method, double saturation,
         std::optional<double> heading_deg, double turning_deg, std::optional<double> range,
         double tolerance) {
        namespace pl = ftsim::planning;
        pl::PlanOptions po;
        po.method = pl::parse_method(method);
        po.saturation = saturation;
        po.tolerance = tolerance;
        if (po.method == pl::Method::atfms) {
          if (!heading_deg || !range)
            throw ftsim::InputError({"", 0, "--heading"},
                                    "--method atfms needs --heading DEG and --range M (and "
                                    "optionally --turning-angle DEG, default 30)");
          po.guidance.heading = ftsim::units::deg(*heading_deg);
          po.guidance.turning_angle = ftsim::units::deg(turning_deg);
          po.guidance.range = *range;
        }
        pl::PlanResult r;
        pl::GridMap map;
        {
          nb::gil_scoped_release unlocked;
          map = pl::load_image_map(map_png, resolution, threshold);
          r = pl::plan(map, {sx, sy}, {gx, gy}, po);
        }
        nb::dict d;
        d["method"] = pl::method_name(r.method);
        d["length_m"] = r.length;
        d["min_clearance_m"] = r.min_clearance;
        d["path_length_m"] = r.path_length;
        d["path_min_clearance_m"] = r.path_min_clearance;
        d["tolerance_m"] = r.tolerance;
        d["rows"] = map.rows;
        d["cols"] = map.cols;
        d["cell_m"] = map.cell;
        std::vector<std::tuple<double, double, double>> wp;
        for (const auto& w : r.waypoints) wp.emplace_back(w.x, w.y, w.radius);
        d["waypoints"] = wp;
        std::vector<std::tuple<double, double>> path;
        for (const auto& p : r.path) path.emplace_back(p.x, p.y);
        d["path"] = path;
        return d;
      },
      "map"_a, "resolution"_a, "threshold"_a, "sx"_a, "sy"_a, "gx"_a, "gy"_a, "method"_a,
      "saturation"_a, "heading_deg"_a.none(), "turning_deg"_a, "range"_a.none(), "tolerance"_a);
}

}  // namespace

NB_MODULE(_native, m) {
  m.doc() = "ftsim's C++ engine (use the ftsim package, not this module)";
  m.attr("__version__") = FTSIM_VERSION;
  ftsim::stop_idle_blas_threads();  // (core/blas_threads.hpp: ~0.1 s of spinning per import)
  // ftsim.Error: the base of the three (each also a subclass of the builtin it always was).
  const std::string error_name = nb::cast<std::string>(m.attr("__name__")) + ".Error";
  nb::object error = nb::steal(PyErr_NewExceptionWithDoc(
      error_name.c_str(), "The base of ftsim's errors (InputError, OutputError, SimulationError).",
      PyExc_Exception, nullptr));
  m.attr("Error") = error;
  nb::exception<ftsim::InputError>(m, "InputError",
                                   nb::make_tuple(error, nb::handle(PyExc_ValueError)));
  nb::exception<ftsim::OutputError>(m, "OutputError",
                                    nb::make_tuple(error, nb::handle(PyExc_OSError)));
  nb::exception<ftsim::SimulationError>(m, "SimulationError",
                                        nb::make_tuple(error, nb::handle(PyExc_RuntimeError)));

  nb::class_<Ship>(m, "Ship", "A ship model loaded from its folder (config/ships/<name>).")
      .def_static("load", &load, "folder"_a,
                  "Load a ship folder (with ship.xml) or a ship .xml file.")
      .def_ro("folder", &Ship::folder, "the folder it was loaded from, as given")
      .def_prop_ro("name", [](const Ship& s) { return s.model->particulars.name; })
      .def_prop_ro(
          "lpp", [](const Ship& s) { return s.model->particulars.lpp; }, "Lpp (m)")
      .def_prop_ro(
          "beam", [](const Ship& s) { return s.model->particulars.beam; }, "B (m)")
      .def_prop_ro(
          "draft", [](const Ship& s) { return s.model->particulars.draft; }, "T (m)")
      .def_prop_ro("scale", [](const Ship& s) { return s.model->particulars.scale; })
      .def_prop_ro("rudders", [](const Ship& s) { return s.model->rudders.size(); })
      .def_prop_ro("propellers", [](const Ship& s) { return s.model->propellers.size(); })
      .def("__getstate__", [](const Ship& s) { return std::make_tuple(s.folder); })
      .def("__setstate__",
           [](Ship& s, const std::tuple<std::string>& st) {
             new (&s) Ship{std::get<0>(st), ftsim::load_ship(std::get<0>(st)), nullptr};
           })
      .def("__repr__", [](const Ship& s) {
        return "Ship('" + s.folder + "': " + s.model->particulars.name + ", Lpp " +
               std::to_string(s.model->particulars.lpp) + " m)";
      });

  nb::class_<ftsim::Scenario>(m, "Scenario", "A scenario (a file read, or a manoeuvre built).")
      .def_ro("name", &ftsim::Scenario::name)
      .def_ro("file", &ftsim::Scenario::file)
      .def_ro("ship", &ftsim::Scenario::ship, "ship folder (resolved against the scenario file)")
      .def_ro("autopilot_file", &ftsim::Scenario::autopilot_file)
      .def_prop_ro("speed_kn",
                   [](const ftsim::Scenario& s) { return ftsim::units::to_kn(s.speed); })
      .def_prop_ro(
          "manoeuvre",
          [](const ftsim::Scenario& s) { return s.pilot ? s.pilot->type() : std::string(); })
      .def(
          "with_duration",
          [](const ftsim::Scenario& s, double duration) {
            if (!std::isfinite(duration))
              throw ftsim::InputError("--duration must be a finite number");
            if (!(duration > 0)) throw ftsim::InputError("--duration must be positive");
            ftsim::Scenario c = s;
            c.duration = duration;
            return c;
          },
          "duration"_a, "A copy with another time limit (s), as `ftsim run --duration`.")
      .def_prop_ro(
          "track",
          [](const ftsim::Scenario& s) -> std::optional<std::string> {
            // The autopilot's track (from the file or the input list), against the autopilot.
            const auto* cfg = s.pilot ? ftsim::autopilot::config_of(*s.pilot) : nullptr;
            if (!cfg || cfg->track_written.empty()) return std::nullopt;
            std::string track = cfg->track_written;
            if (!s.autopilot_file.empty() && track.front() != '/')
              track = (std::filesystem::path(s.autopilot_file).parent_path() / track).string();
            return track;
          },
          "the autopilot's track file (resolved against the autopilot file), or None")
      .def(
          "with_ship",
          [](const ftsim::Scenario& s, const std::string& folder) {
            ftsim::Scenario c = s;
            c.ship = folder;
            return c;
          },
          "folder"_a, "A copy sailing another ship (folder).")
      .def(
          "with_speed",
          [](const ftsim::Scenario& s, double speed_kn) {
            if (!std::isfinite(speed_kn) || speed_kn < 0)
              throw ftsim::InputError("speed_kn must be a finite number >= 0");
            ftsim::Scenario c = s;
            c.speed = ftsim::units::kn(speed_kn);
            return c;
          },
          "speed_kn"_a, "A copy with another approach speed (kn), as `ftsim run --speed-kn`.")
      .def("autopilot_xml", [](const ftsim::Scenario& s) { return ftsim::autopilot_xml(s); });

  nb::class_<ftsim::ManoeuvreRequest>(m, "ManoeuvreRequest")
      .def(nb::init<>())
      .def_rw("kind", &ftsim::ManoeuvreRequest::kind)
      .def_rw("ship", &ftsim::ManoeuvreRequest::ship)
      .def_rw("speed_kn", &ftsim::ManoeuvreRequest::speed_kn)
      .def_rw("rps", &ftsim::ManoeuvreRequest::rps)
      .def_rw("rpm", &ftsim::ManoeuvreRequest::rpm)
      .def_rw("depth", &ftsim::ManoeuvreRequest::depth)
      .def_rw("ukc", &ftsim::ManoeuvreRequest::ukc)
      .def_rw("initial_heading_deg", &ftsim::ManoeuvreRequest::initial_heading_deg)
      .def_rw("integrator", &ftsim::ManoeuvreRequest::integrator)
      .def_rw("dt", &ftsim::ManoeuvreRequest::dt)
      .def_rw("output_period", &ftsim::ManoeuvreRequest::output_period)
      .def_rw("duration", &ftsim::ManoeuvreRequest::duration)
      .def_rw("rudder", &ftsim::ManoeuvreRequest::rudder)
      .def_rw("heading", &ftsim::ManoeuvreRequest::heading)
      .def_rw("side", &ftsim::ManoeuvreRequest::side)
      .def_rw("executes", &ftsim::ManoeuvreRequest::executes)
      .def_rw("end_heading", &ftsim::ManoeuvreRequest::end_heading)
      .def_rw("end_speed", &ftsim::ManoeuvreRequest::end_speed);

  m.def("manoeuvre_scenario", &ftsim::manoeuvre_scenario, "request"_a, "autopilot_file"_a);
  m.def("load_scenario", &ftsim::load_scenario, "path"_a);
  m.def("parse_scenario", &ftsim::parse_scenario, "xml"_a, "name"_a, "base_dir"_a);
  m.def(
      "make_batch",
      [](const std::vector<std::string>& files, const std::vector<double>& speeds_kn,
         const std::vector<double>& ukcs) {
        std::vector<double> speeds;
        for (double k : speeds_kn) speeds.push_back(ftsim::units::kn(k));
        std::vector<std::tuple<std::string, ftsim::Scenario, std::string>> out;
        for (auto& c : ftsim::make_batch(files, speeds, ukcs))
          out.emplace_back(c.id, std::move(c.scenario), c.load_error);
        return out;
      },
      "files"_a, "speeds_kn"_a, "ukcs"_a,
      "The cases of `ftsim batch FILES --speed-kn ... --ukc ...`: (id, scenario, load error).");
  m.def("run", &run, "scenario"_a, "ship"_a.none(), "out"_a.none(), "extra"_a);
  m.def("run_batch", &run_batch, "cases"_a, "ships"_a, "jobs"_a);
  m.def("run_interruptible", &run_interruptible, "scenario"_a, "ship"_a.none(), "out"_a.none(),
        "extra"_a);
  m.def("run_pool_cases", &run_pool_cases, "cases"_a, "ships"_a, "jobs"_a, "progress"_a.none(),
        "trajectories"_a);
  m.def(
      "time_runs",
      [](const std::string& path, int repeats) {
        // The C++ side of the calling-overhead benchmark (python/bench/bench_overhead.py): what
        // ftsim.run(path) does in C++ (read the scenario, run it into an in-memory buffer),
        // timed here: (wall s, thread CPU s) per run.
        std::vector<std::pair<double, double>> secs;
        nb::gil_scoped_release unlocked;
        for (int k = 0; k < repeats; ++k) {
          const auto t0 = std::chrono::steady_clock::now();
          const double c0 = thread_cpu();
          ftsim::ArraySink rows;
          const ftsim::Scenario s = ftsim::load_scenario(path);
          ftsim::run_scenario(s, nullptr, ftsim::RunRecording{&rows, false});
          secs.emplace_back(
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
              thread_cpu() - c0);
        }
        return secs;
      },
      "path"_a, "repeats"_a);
  bind_design(m);
  ftsim_py::bind_steering(m);
  ftsim_py::bind_mesh(m);
}
