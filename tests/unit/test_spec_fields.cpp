// Typed edits of a pilot spec (PilotSpec::with_field, pilotfile/spec_fields.hpp): a study's
// coeff axis and autotune change a field of a copy of the spec read once from the file. The
// edit gives the spec that reading the file with that value gives; unknown names are errors
// with a "did you mean".
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "ftsim/analysis/autopilot_edit.hpp"
#include "ftsim/autopilot/pilots/heading_pilots.hpp"
#include "ftsim/core/input_file.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/manoeuvres/manoeuvre_spec.hpp"
#include "ftsim/scenario/scenario_reader.hpp"

namespace {

using namespace ftsim;

std::vector<double> numbers(const autopilot::AutopilotConfig& c) {
  return {c.heading.value_or(-1),
          c.vaarlengte.value_or(-1),
          c.c_look_ahead,
          c.waypoint_select,
          c.run_frequency.value_or(-1),
          static_cast<double>(c.controller),
          static_cast<double>(c.strategy),
          c.tuning_parameter,
          c.kp,
          c.ki,
          c.kd,
          c.fuzzy.max_main_error,
          c.fuzzy.max_derived_error,
          c.fuzzy.max_p_variation,
          c.pmtc.c_fore,
          c.pmtc.c_mid,
          c.pmtc.horizon,
          c.pmtc.rudder_step};
}

const std::string kDir = std::string(FTSIM_SOURCE_DIR) + "/config/autopilots/";

// Each (file, field, new value as text): the edited spec equals the file read with that text.
TEST(SpecFields, AnEditEqualsReadingTheEditedFile) {
  const std::vector<std::vector<std::string>> cases = {
      {"l7_course_pid.xml", "COURSECONTROL_P", "2.5"},
      {"l7_course_pid.xml", "Heading", "12.25"},
      {"l7_course_fuzzy.xml", "MaxMainError", "0.3"},
      {"l7_track_folding_adaptive_pid.xml", "cLookAhead", "1.75"},
      {"l7_track_folding_adaptive_pid.xml", "coursecontrol_d", "11.5"},
      {"l7_volg_baan_folding.xml", "PMTC_cF", "0.5"},
      {"l7_volg_baan_folding.xml", "PMTC_RudderStep", "3"}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c[0] + " " + c[1]);
    const std::string path = kDir + c[0];
    const PilotSpecPtr base = load_autopilot(path);
    const PilotSpecPtr edited = base->with_field(c[1], std::stod(c[2]));
    const std::string text =
        analysis::set_coeff_values(paths::read_input_file(path), {{c[1], c[2]}}, path);
    const auto tmp = std::filesystem::temp_directory_path() / ("ftsim_spec_fields_" + c[0]);
    { std::ofstream(tmp) << text; }
    const PilotSpecPtr read = read_autopilot(io::load_xml(tmp.string()), kDir);
    std::filesystem::remove(tmp);
    EXPECT_EQ(numbers(*autopilot::config_of(*edited)), numbers(*autopilot::config_of(*read)));
    EXPECT_NE(numbers(*autopilot::config_of(*edited)), numbers(*autopilot::config_of(*base)));
  }
}

TEST(SpecFields, UnknownNamesAndBadValuesAreNamedErrors) {
  const PilotSpecPtr s = load_autopilot(kDir + "l7_course_pid.xml");
  auto error = [&](const std::string& name, double v) {
    try {
      s->with_field(name, v);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("COURSECONTROL_PP", 1).find("did you mean 'COURSECONTROL_P'"), std::string::npos);
  EXPECT_NE(error("COURSECONTROL_P", -1).find("must be >= 0"), std::string::npos);
  EXPECT_NE(error("ControllerType", 15).find("unknown code 15"), std::string::npos);
  // A code whose settings the file does not give: the rule between fields, as the reader's.
  EXPECT_NE(error("ControllerType", 30).find("needs MaxMainError and MaxDerivedError"),
            std::string::npos);
  EXPECT_EQ(error("RunFreq", 5), "no error");
  EXPECT_NEAR(s->with_field("RunFreq", 5)->run_frequency()->hz, 5.0, 0);
  // The original is not changed.
  EXPECT_FALSE(s->run_frequency());
}

TEST(SpecFields, ManoeuvreFieldsInTheFileUnits) {
  const PilotSpecPtr z = load_autopilot(kDir + "zigzag_20_20.xml");
  // The edited copies are kept alive while their fields are read.
  const PilotSpecPtr edited = z->with_field("heading_change", 10.0);
  const auto* e = manoeuvres::as<manoeuvres::ZigzagSpec>(*edited);
  ASSERT_TRUE(e);
  EXPECT_DOUBLE_EQ(e->heading_change, units::deg(10.0));
  const PilotSpecPtr rudder = z->with_field("roerhoek", 0.1, "rad");
  const auto* r = manoeuvres::as<manoeuvres::ZigzagSpec>(*rudder);
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->rudder, 0.1);
  EXPECT_THROW(z->with_field("heading_change", 200.0), InputError);
  EXPECT_THROW(z->with_field("end_heading_change", 200.0), InputError);
}

}  // namespace
