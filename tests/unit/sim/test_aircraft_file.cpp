// The aircraft-file loader refuses bad input naming file, line and field (docs/specification.md §1,
// docs/architecture.md "Behaviour under trouble").
#include <gtest/gtest.h>
#include <unistd.h>

#include "landsim/core/units.hpp"
#include "landsim/sim/aircraft_file.hpp"
#include "landsim/sim/input_error.hpp"
#include "sim/temp_files.hpp"

using namespace landsim;

namespace {

const std::string kFile = "deploy/aircraft/b747-100.yaml";

struct BadCase {
  const char* name;
  const char* from;
  const char* to;
  const char* field;    // reported field
  const char* at_line;  // a text on the reported line, in the edited file
  const char* says;     // part of the message
};

class BadAircraftFile : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadAircraftFile, IsRefusedWithFileLineAndField) {
  const BadCase& c = GetParam();
  const std::string text = edited(source_file(kFile), c.from, c.to);
  const std::string path = write_temp("aircraft.yaml", text);
  try {
    sim::load_aircraft(path);
    FAIL() << "accepted a file with " << c.name;
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.field(), c.field) << e.what();
    EXPECT_EQ(e.line(), line_of(text, c.at_line)) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(path + ":" + std::to_string(e.line()) + ": field '", 0), 0u) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadAircraftFile,
    ::testing::Values(
        BadCase{"a missing field", "  span: 195.68 ft          # l\n", "", "geometry.span", "geometry:", "missing"},
        BadCase{"a wrong unit", "span: 195.68 ft", "span: 195.68 kg", "geometry.span", "span:", "is a mass"},
        BadCase{"no unit", "span: 195.68 ft", "span: 195.68", "geometry.span", "span:", "needs a unit"},
        BadCase{"an unknown unit", "span: 195.68 ft", "span: 195.68 furlong", "geometry.span", "span:",
                "unknown unit"},
        BadCase{"NaN", "mass: 564032 lb", "mass: nan lb", "mass", "mass:", "not a finite number"},
        BadCase{"a negative mass", "mass: 564032 lb", "mass: -564032 lb", "mass", "mass:", "must be positive"},
        BadCase{"a negative inertia", "Ix: 14.2e6 slug*ft2", "Ix: -14.2e6 slug*ft2", "inertia.Ix", "Ix:",
                "must be positive"},
        BadCase{"an impossible inertia tensor", "Ixy: -870050 slug*ft2", "Ixy: -40e6 slug*ft2", "inertia.Ixy",
                "Ixy:", "positive definite"},
        BadCase{"an unknown key", "  cg: 25 ", "  cg_position: 25 ", "geometry.cg_position", "cg_position:",
                "unknown key"},
        BadCase{"an unknown coefficient", "      mz_alpha: -1.26", "      mz_alfa: -1.26",
                "configurations.approach_flaps20.coefficients.mz_alfa", "mz_alfa:", "unknown key"},
        BadCase{"a coefficient that is not a number", "cz_beta: -0.96", "cz_beta: minus",
                "configurations.approach_flaps20.coefficients.cz_beta", "cz_beta:", "not a number"}),
    [](const auto& param_info) {
      std::string n = param_info.param.name;
      for (auto& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

TEST(AircraftFile, TheShippedFileLoadsInSeedAxesAndSI) {
  const auto ac = sim::load_aircraft(std::string(LANDSIM_SOURCE_DIR) + "/" + kFile);
  EXPECT_NEAR(ac.mass, 564032 * units::kPoundMass, 1e-6);
  EXPECT_NEAR(ac.iy, 45.4e6 * units::kSlugFoot2, 1.0);  // yaw about y1 (up)
  EXPECT_NEAR(ac.iz, 32.3e6 * units::kSlugFoot2, 1.0);  // pitch about z1
  EXPECT_LT(ac.ixy, 0.0);                               // −Ixz(US)
  EXPECT_NEAR(ac.thrust_angle, -2.5 * units::kDeg, 1e-15);
  ASSERT_EQ(ac.configurations.size(), 2u);
  // my^β = −Cnβ, my^ω̄y = Cnr, mx^ω̄y = −Clr (docs/specification.md §0 examples)
  const auto& c = ac.configuration("approach_flaps20").coefficients;
  EXPECT_DOUBLE_EQ(c.my_beta, -0.150);
  EXPECT_DOUBLE_EQ(c.my_yaw_rate, -0.30);
  EXPECT_DOUBLE_EQ(c.mx_yaw_rate, -0.101);
}

TEST(AircraftFile, AMissingFileIsNamed) {
  try {
    sim::load_aircraft("/nonexistent/aircraft.yaml");
    FAIL();
  } catch (const sim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/aircraft.yaml"), std::string::npos);
  }
}

TEST(AircraftFile, AYamlSyntaxErrorNamesItsLine) {
  const std::string text = edited(source_file(kFile), "  span: 195.68 ft", "  span: [195.68 ft");
  const std::string path = write_temp("aircraft.yaml", text);
  try {
    sim::load_aircraft(path);
    FAIL();
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_GT(e.line(), 0);
  }
}

}  // namespace
