// Issue 12: trajopt refuses nonsense requests naming the parameter (docs/trajopt.md "Request kinds and parameters"),
// and no ship_guidance request holds the receiving loop (bank_limit 1.5707963 took 22 s).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "request_checks.hpp"

using namespace landsim;
using namespace landsim::trajopt;

namespace {

using Parameters = std::vector<std::pair<std::string, double>>;

NamedParameters named(const std::string& kind, const Parameters& params) {
  std::vector<std::string> names;
  std::vector<double> values;
  for (const auto& [n, v] : params) names.push_back(n), values.push_back(v);
  return {kind, names, values};
}

// A good ship_guidance request with `name` set to `value` (added when not there).
Parameters ship_guidance_with(const std::string& name, double value) {
  Parameters p{{"z0", -2000}, {"psi0", 0.5}, {"airspeed", 80}, {"bank_limit", 0.5236}};
  bool found = false;
  for (auto& [n, v] : p)
    if (n == name) v = value, found = true;
  if (!found) p.emplace_back(name, value);
  return p;
}

void expect_refused(const Parameters& params, const std::string& says) {
  NamedParameters p = named("ship_guidance", params);
  try {
    check_ship_guidance(p);
    FAIL() << "accepted: " << says;
  } catch (const RequestError& e) {
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

TEST(RequestChecks, AGoodShipGuidanceRequestIsSolved) {
  NamedParameters p = named("ship_guidance", ship_guidance_with("samples", 10));
  const ShipGuidanceRequest r = check_ship_guidance(p);
  EXPECT_EQ(r.samples, 10);
  EXPECT_TRUE(guidance::min_time_program(r.problem).found);
}

TEST(RequestChecks, AHeadingOfAHugeAngleIsRefused) {
  expect_refused(ship_guidance_with("psi0", 1e308), "parameter 'psi0' (rad): 1e+308 is outside");
  expect_refused(ship_guidance_with("psi0", -7), "parameter 'psi0'");
  expect_refused(ship_guidance_with("psi0", std::numeric_limits<double>::infinity()), "parameter 'psi0' (rad): is infinite");
  expect_refused(ship_guidance_with("psi0", std::nan("")), "parameter 'psi0' (rad): is NaN");
}

TEST(RequestChecks, ABankLimitNearNinetyDegreesIsRefused) {
  expect_refused(ship_guidance_with("bank_limit", 1.5707963), "parameter 'bank_limit'");
  expect_refused(ship_guidance_with("bank_limit", 81 * std::numbers::pi / 180), "parameter 'bank_limit'");
  expect_refused(ship_guidance_with("bank_limit", 0), "parameter 'bank_limit'");
}

TEST(RequestChecks, OffsetsSpeedsAndGravityOutOfRange) {
  expect_refused(ship_guidance_with("z0", 1e308), "parameter 'z0'");
  expect_refused(ship_guidance_with("x0", -2e5), "parameter 'x0'");
  expect_refused(ship_guidance_with("airspeed", 1e-300), "parameter 'airspeed'");
  expect_refused(ship_guidance_with("airspeed", 1e300), "parameter 'airspeed'");
  expect_refused(ship_guidance_with("ship_along", 1e9), "parameter 'ship_along'");
  expect_refused(ship_guidance_with("gravity", 1e-9), "parameter 'gravity'");
}

TEST(RequestChecks, ARepeatedParameterIsRefusedNotOverwritten) {
  try {
    named("ship_guidance", {{"z0", 1}, {"psi0", 0}, {"z0", 2}});
    FAIL();
  } catch (const RequestError& e) {
    EXPECT_NE(std::string(e.what()).find("parameter 'z0': given twice"), std::string::npos) << e.what();
  }
}

// The worst the bounds allow — the largest bank and offset, the slowest airspeed, the strongest gravity, a crosswind
// near the airspeed — is answered (a program, or the library's refusal of a search too long) in well under a second:
// the receiving loop answers every client in turn.
TEST(RequestChecks, NoShipGuidanceRequestHoldsTheLoop) {
  const double bank = 80 * std::numbers::pi / 180 - 1e-12;
  for (const Parameters& worst :
       {Parameters{{"z0", 1e5}, {"psi0", 2 * std::numbers::pi}, {"x0", -1e5}, {"airspeed", 10}, {"bank_limit", bank},
                   {"gravity", 30}, {"wind_across", 9.9}, {"ship_along", 340}},
        Parameters{{"z0", -1e5}, {"psi0", -2 * std::numbers::pi}, {"airspeed", 340}, {"bank_limit", bank},
                   {"wind_across", -339.9}},
        Parameters{{"z0", 3000}, {"psi0", 3}, {"airspeed", 80}, {"bank_limit", bank}}}) {
    NamedParameters p = named("ship_guidance", worst);
    const ShipGuidanceRequest r = check_ship_guidance(p);
    const auto start = std::chrono::steady_clock::now();
    try {
      (void)guidance::min_time_program(r.problem);
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("final headings to search"), std::string::npos) << e.what();
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 5.0) << "generous for a loaded machine; z0 " << worst[0].second;
  }
}

TEST(RequestChecks, GlideslopeAndIdentifyRefuseNonsense) {
  NamedParameters capture = named("glideslope_capture", {{"tf", 1e308}});
  EXPECT_THROW(check_glideslope_capture(capture), RequestError);
  NamedParameters bad_state = named("glideslope_capture", {{"Vx1", std::nan("")}});
  EXPECT_THROW(check_glideslope_capture(bad_state), RequestError);
  NamedParameters identify = named("identify_criterion", {});
  EXPECT_THROW(check_identify_criterion(identify, {1.0, 2.0}), RequestError);
}

// Issue 17: the bounds of each control and a free terminal time, checked before anything is solved.
TEST(RequestChecks, GlideslopeCaptureTakesBoundsAndAFreeTerminalTime) {
  NamedParameters p = named("glideslope_capture", {{"dA_min", -0.2}, {"dA_max", 0.2}, {"free_tf", 1}, {"tf_max", 45}});
  const CaptureRequest r = check_glideslope_capture(p);
  EXPECT_EQ(r.bounds.lower[kAileron], -0.2);
  EXPECT_EQ(r.bounds.upper[kAileron], 0.2);
  EXPECT_TRUE(std::isinf(r.bounds.upper[kThrottle]));
  EXPECT_TRUE(r.bounds.free_terminal_time);
  EXPECT_EQ(r.bounds.tf_max, 45.0);
  NamedParameters short_fixed = named("glideslope_capture", {{"tf", 0.5}});  // tf_min bounds a free tf only
  EXPECT_EQ(check_glideslope_capture(short_fixed).tf, 0.5);
  const std::vector<std::pair<Parameters, std::string>> bad{
      {{{"dB_min", 0.1}, {"dB_max", -0.1}}, "'dB_min', 'dB_max'"},
      {{{"free_tf", 1}, {"tf_max", 20}}, "tf_min ≤ tf ≤ tf_max"},  // tf's 30 s start above its bound
      {{{"free_tf", 2}}, "'free_tf'"},
      {{{"dT_max", std::nan("")}}, "'dT_max'"}};
  for (const auto& [params, says] : bad) {
    NamedParameters q = named("glideslope_capture", params);
    try {
      check_glideslope_capture(q);
      ADD_FAILURE() << says;
    } catch (const RequestError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  }
}

}  // namespace
