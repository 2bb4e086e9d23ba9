#include "replay_common.hpp"

#include "ftsim/core/path_checks.hpp"
#include "ftsim/environment/environment_loader.hpp"
#include "ftsim/io/xml_dialect.hpp"

namespace ftsim::cli {

std::unique_ptr<Environment> replay_environment(const std::string& file, const ShipModel& ship) {
  if (file.empty()) return make_environment(EnvironmentSpec{}, ship.particulars);
  if (!paths::is_file(file)) throw InputError({file, 0, "--environment"}, "file not found");
  const io::XmlSection root = io::load_xml(file);
  io::expect_root(root, {"environment"});
  const auto dir = std::filesystem::path(file).parent_path().string();
  auto env = make_environment(read_environment(root, dir), ship.particulars);
  io::check_consumed(root);
  return env;
}

nlohmann::json errors_json(const analysis::ReplayErrors& e) {
  return {{"from_s", e.t_from},
          {"to_s", e.t_to},
          {"samples", e.samples},
          {"rmse_u_m_s", e.rmse_u_m_s},
          {"rmse_v_m_s", e.rmse_v_m_s},
          {"rmse_r_deg_s", e.rmse_r_deg_s},
          {"rmse_heading_deg", e.rmse_heading_deg},
          {"max_position_error_m", e.max_position_error_m},
          {"end_position_error_m", e.end_position_error_m}};
}

nlohmann::json replay_json(const analysis::ReplayResult& r, const std::string& record,
                           const std::string& ship) {
  nlohmann::json j = errors_json(r.errors);
  j["record"] = record;
  j["ship"] = ship;
  j["dt_s"] = r.dt;
  j["end_reason"] = r.end_reason;
  if (!r.failure.empty()) j["failure"] = r.failure;
  j["warnings"] = r.warnings;
  j["rudder"] = "recorded angle applied as the actual angle (orders lead by one tick + dead time)";
  if (r.window) j["window"] = errors_json(*r.window);
  return j;
}

}  // namespace ftsim::cli
