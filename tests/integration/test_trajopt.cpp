// landsim-trajopt over DDS (docs/trajopt.md): the reply to ship_guidance is the in-process program bit for bit
// (docs/specification.md §14), and so is the desired trajectory of a run's anthropocentric vehicle (§13) on a runway
// and on the deck; bad requests get errors naming the field and the service answers on; a short request is answered
// while a long glideslope capture (docs/specification.md §11) is in flight; `landsim optimize` prints the program.
#include <signal.h>

#include <cmath>
#include <future>
#include <limits>
#include <numbers>

#include "client.hpp"
#include "desired_trajectory_client.hpp"
#include "desired_trajectory_reply.hpp"
#include "harness.hpp"
#include "landsim/dds/cdr.hpp"
#include "landsim/guidance/min_time_guidance.hpp"
#include "landsim/sim/desired_trajectory.hpp"
#include "optimizationPubSubTypes.h"

namespace {

using namespace std::chrono_literals;
using harness::bin;
using landsim::trajopt::make_request;
using landsim::trajopt::Reply;

// One trajopt per test process, on a domain of its own (the same flock protocol as `landsim run`), with demo.yaml as
// its run's scenario (vehicle 1 anthropocentric on the runway, vehicle 3 conventional).
class Trajopt : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    domain_ = landsim::dds::reserve_domain();
    const std::string log = std::filesystem::temp_directory_path() / ("landsim-it-trajopt-" + std::to_string(getpid()) + ".log");
    service_ = new harness::Process(harness::start(
        {bin("landsim-trajopt"), "--domain", std::to_string(domain_), "--scenario", harness::scenario("demo.yaml")}, log));
    client_ = new landsim::trajopt::OptimizationClient(domain_, "test-" + std::to_string(getpid()));
    ASSERT_TRUE(client_->connect(30s)) << service_->output();
  }
  static void TearDownTestSuite() {
    delete client_;
    kill(service_->pid, SIGTERM);
    EXPECT_EQ(service_->wait_for(5.0), 0) << service_->output();
    delete service_;
  }
  static int domain_;
  static harness::Process* service_;
  static landsim::trajopt::OptimizationClient* client_;
};
int Trajopt::domain_ = -1;
harness::Process* Trajopt::service_ = nullptr;
landsim::trajopt::OptimizationClient* Trajopt::client_ = nullptr;

struct ShipCase {
  double z0, psi0, airspeed, bank_limit, ship_along, ship_across, wind_along, wind_across;
};

TEST_F(Trajopt, ShipGuidanceOverDdsGivesTheInProcessProgramBitForBit) {
  const double deg = std::numbers::pi / 180;
  for (const ShipCase& c : {ShipCase{1500, 0.5, 80, 30 * deg, 0, 0, 0, 0}, ShipCase{-2500, -2.9, 89.2, 35 * deg, 8.4, -5.9, 3.8, 9.2},
                            ShipCase{300, 3.1, 75, 25 * deg, 10, 2, -4, -6}, ShipCase{-40, 0.05, 95, 40 * deg, 0, 0, 5, 5}}) {
    const Reply r = client_->call(make_request("ship_guidance", {{"z0", c.z0}, {"psi0", c.psi0}, {"airspeed", c.airspeed},
                                                                 {"bank_limit", c.bank_limit}, {"ship_along", c.ship_along},
                                                                 {"ship_across", c.ship_across}, {"wind_along", c.wind_along},
                                                                 {"wind_across", c.wind_across}}),
                                  10s);
    ASSERT_EQ(r.status(), "ok") << r.message();
    landsim::guidance::GuidanceProblem g;
    g.lateral_offset = c.z0;
    g.heading = c.psi0;
    g.airspeed = c.airspeed;
    g.bank_limit = c.bank_limit;
    g.on_line = {c.ship_along, c.ship_across, c.wind_along, c.wind_across};
    const landsim::guidance::BankProgram p = landsim::guidance::min_time_program(g);
    const double time_scale = landsim::guidance::normalisation(g).time_scale();
    ASSERT_EQ(r.program().size(), static_cast<std::size_t>(p.segment_count));
    for (int i = 0; i < p.segment_count; ++i) {
      EXPECT_EQ(r.program()[i].bank_sign(), p.segments[i].bank_sign);
      EXPECT_EQ(r.program()[i].duration_tau(), p.segments[i].duration);  // bit for bit
      EXPECT_EQ(r.program()[i].duration(), p.segments[i].duration * time_scale);
      EXPECT_EQ(r.program()[i].bank(), p.segments[i].bank_sign * c.bank_limit);
    }
    EXPECT_EQ(r.cost(), p.total_time * time_scale);
    // steps no longer than τ_m/50 (the default), each segment split evenly: at least 51 samples, ending at τ_m
    EXPECT_GE(r.t().size(), 51u);
    EXPECT_NEAR(r.t().back(), r.cost(), 1e-9 * r.cost());
  }
}

TEST_F(Trajopt, MalformedRequestsGetAnErrorNamingTheProblemAndTheServiceAnswersOn) {
  const std::vector<std::pair<std::string, double>> good{{"z0", 1500}, {"psi0", 0.5}, {"airspeed", 80}, {"bank_limit", 0.5}};
  const auto without = [&](const std::string& name) {
    auto p = good;
    std::erase_if(p, [&](const auto& kv) { return kv.first == name; });
    return p;
  };
  const auto with = [&](const std::string& name, double v) {
    auto p = without(name);
    p.emplace_back(name, v);
    return p;
  };
  struct Bad {
    landsim::trajopt::Request request;
    std::vector<std::string> says;
  };
  auto unequal = make_request("ship_guidance", good);
  unequal.values().pop_back();
  auto short_record = make_request("identify_criterion", {});
  short_record.data({1, 2, 3, 4, 5});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Bad> bad{
      {make_request("warp_drive", good), {"kind", "warp_drive"}},
      {make_request("ship_guidance", without("airspeed")), {"'airspeed'", "missing"}},
      {make_request("ship_guidance", with("z0", nan)), {"'z0'", "NaN"}},
      {make_request("ship_guidance", with("bank_limit", 2.0)), {"'bank_limit'", "outside"}},
      {make_request("ship_guidance", with("wind_across", 120.0)), {"'wind_across'", "cannot be held"}},
      {make_request("ship_guidance", with("flux", 1.0)), {"unknown parameter 'flux'"}},
      {unequal, {"names/values"}},
      {make_request("glideslope_capture", {{"intervals", 2.5}}), {"'intervals'", "whole number"}},
      {make_request("glideslope_capture", {{"tf", -3}}), {"'tf'", "outside"}},
      {make_request("glideslope_capture", {{"free_tf", 1}, {"tf_max", 10}}), {"tf_min ≤ tf ≤ tf_max"}},
      {make_request("pilot_regulator", {{"vehicle", 1}}), {"'Vx1'", "missing"}},  // the state of the takeover
      {short_record, {"data", "17 a sample"}},
  };
  for (const Bad& b : bad) {
    const Reply r = client_->call(b.request, 10s);
    EXPECT_EQ(r.status(), "error") << b.request.kind();
    for (const auto& s : b.says) EXPECT_NE(r.message().to_string().find(s), std::string::npos) << r.message() << " / " << s;
  }
  EXPECT_EQ(client_->call(make_request("ship_guidance", good), 10s).status(), "ok");
}

TEST_F(Trajopt, AShortRequestIsAnsweredWhileALongCaptureIsInFlight) {
  // docs/specification.md §11 from H1 on a small grid: a few hundred ms to seconds of gradient iterations on a worker.
  const std::string long_id = client_->send(
      make_request("glideslope_capture", {{"intervals", 4}, {"max_iterations", 12}, {"samples", 20}}));
  const Reply quick = client_->call(
      make_request("ship_guidance", {{"z0", 1500}, {"psi0", 0.5}, {"airspeed", 80}, {"bank_limit", 0.5}}), 10s);
  ASSERT_EQ(quick.status(), "ok") << quick.message();
  int iterations_reported = 0;
  const auto count = [&](const Reply& p) { iterations_reported += p.message().size() == 0; };
  EXPECT_THROW(client_->await(long_id, 1ms, count), std::runtime_error);  // the capture is still running
  const Reply capture = client_->await(long_id, 60s, count);
  ASSERT_EQ(capture.status(), "ok") << capture.message();
  EXPECT_GE(iterations_reported, 1);
  EXPECT_EQ(capture.controls().size(), 4u * 5u);  // θ: 4 controls at 5 nodes
  EXPECT_EQ(capture.t().size(), 21u);
  EXPECT_GT(capture.iterations(), 0);
  EXPECT_TRUE(std::isfinite(capture.cost()));
  EXPECT_GT(capture.compute_seconds(), quick.compute_seconds());
}

// Issue 17: a free terminal time and bounded ailerons on the wire — tf and the parameters held at a bound come back
// as results, and every aileron node is within its bound.
TEST_F(Trajopt, ACaptureWithAFreeTerminalTimeAndBoundedAileronsAnswersTheTimeItChose) {
  const Reply r = client_->call(make_request("glideslope_capture", {{"intervals", 4},
                                                                    {"free_tf", 1},
                                                                    {"tf_min", 15},
                                                                    {"tf_max", 40},
                                                                    {"dA_min", -0.15},
                                                                    {"dA_max", 0.15},
                                                                    {"max_iterations", 60},
                                                                    {"samples", 10}}),
                                60s);
  ASSERT_EQ(r.status(), "ok") << r.message();
  std::map<std::string, double> results;
  for (std::size_t i = 0; i < r.result_names().size(); ++i) results[r.result_names()[i].to_string()] = r.result_values()[i];
  ASSERT_TRUE(results.count("tf") && results.count("held"));
  EXPECT_GE(results["tf"], 15.0);
  EXPECT_LE(results["tf"], 40.0);
  EXPECT_NE(results["tf"], 30.0);  // it moved from its start
  EXPECT_DOUBLE_EQ(r.t().back(), results["tf"]);  // the trajectory spans the chosen time
  ASSERT_EQ(r.controls().size(), 4u * 5u);        // the nodes only
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_GE(r.controls()[4 * k + landsim::kAileron], -0.15);
    EXPECT_LE(r.controls()[4 * k + landsim::kAileron], 0.15);
  }
}

TEST_F(Trajopt, LandsimOptimizeFromTheShellPrintsTheProgram) {
  const std::string dir = harness::temp_dir();
  const std::vector<std::string> ship{bin("landsim"), "optimize", "ship_guidance", "--param",
                                      "z0=1500,psi0=0.5,airspeed=80,bank_limit=0.5236"};
  std::string out;
  auto attached = ship;
  attached.insert(attached.end(), {"--domain", std::to_string(domain_), "--attach", "--connect-timeout", "10"});
  ASSERT_EQ(harness::run(attached, &out, dir), 0) << out;
  EXPECT_NE(out.find("program ("), std::string::npos) << out;
  EXPECT_NE(out.find("duration_tau"), std::string::npos) << out;
  EXPECT_NE(out.find("total_time"), std::string::npos) << out;
  // With no --domain it starts a trajopt of its own, and stops it.
  ASSERT_EQ(harness::run(ship, &out, dir), 0) << out;
  EXPECT_NE(out.find("started landsim-trajopt"), std::string::npos) << out;
  EXPECT_NE(out.find("program ("), std::string::npos) << out;
  // A bad request: exit 3 with the service's message.
  auto bad = attached;
  bad[4] = "z0=nan,psi0=0.5,airspeed=80,bank_limit=0.5236";
  EXPECT_EQ(harness::run(bad, &out, dir), 3) << out;
  EXPECT_NE(out.find("parameter 'z0'"), std::string::npos) << out;
  // desired_trajectory from a trajopt started without a scenario: refused, naming --scenario; with one, the flare
  // of ship_landing.yaml's deck landing (vehicle 2, in its nominal air over the deck).
  EXPECT_EQ(harness::run({bin("landsim"), "optimize", "desired_trajectory", "--param", "vehicle=1"}, &out, dir), 3) << out;
  EXPECT_NE(out.find("--scenario"), std::string::npos) << out;
  const Eigen::Vector3d deck_air = landsim::sim::load_scenario(harness::scenario("ship_landing.yaml")).vehicle(2).nominal_wind;
  char deck_params[160];
  std::snprintf(deck_params, sizeof deck_params, "vehicle=2,nominal_wind_x=%.17g,nominal_wind_y=%.17g,nominal_wind_z=%.17g",
                deck_air.x(), deck_air.y(), deck_air.z());
  ASSERT_EQ(harness::run({bin("landsim"), "optimize", "desired_trajectory", "--scenario", harness::scenario("ship_landing.yaml"),
                          "--param", deck_params},
                         &out, dir),
            0) << out;
  EXPECT_NE(out.find("flare_height ="), std::string::npos) << out;
  EXPECT_NE(out.find("capture = 0"), std::string::npos) << out;
  // --attach to a domain where nothing answers: exit 4.
  const int empty = landsim::dds::reserve_domain();
  auto nobody = ship;
  nobody.insert(nobody.end(), {"--domain", std::to_string(empty), "--attach", "--connect-timeout", "1"});
  EXPECT_EQ(harness::run(nobody, &out, dir), 4) << out;
}

// Every double of the flare law and the capture path exactly equal (the autoland flying one flies the other).
void expect_same_trajectory(const landsim::control::DesiredTrajectory& got,
                            const landsim::control::DesiredTrajectory& library) {
  EXPECT_EQ(got.flare.height, library.flare.height);
  EXPECT_EQ(got.flare.touchdown_sink_rate, library.flare.touchdown_sink_rate);
  EXPECT_EQ(static_cast<int>(got.flare.thrust), static_cast<int>(library.flare.thrust));
  ASSERT_EQ(got.capture.has_value(), library.capture.has_value());
  if (library.capture) {
    EXPECT_EQ(got.capture->x, library.capture->x);
    EXPECT_EQ(got.capture->height, library.capture->height);
    EXPECT_EQ(got.capture->slope, library.capture->slope);
  }
  ASSERT_EQ(got.flare_path.has_value(), library.flare_path.has_value());
  if (library.flare_path) {
    EXPECT_EQ(got.flare_path->x, library.flare_path->x);
    EXPECT_EQ(got.flare_path->height, library.flare_path->height);
    EXPECT_EQ(got.flare_path->slope, library.flare_path->slope);
  }
  EXPECT_TRUE(got == library);
}

std::vector<std::pair<std::string, double>> desired_trajectory_parameters(int vehicle, const Eigen::Vector3d& wind) {
  return {{"vehicle", vehicle}, {"nominal_wind_x", wind.x()}, {"nominal_wind_y", wind.y()}, {"nominal_wind_z", wind.z()}};
}

TEST_F(Trajopt, DesiredTrajectoryOverDdsIsTheLibrarysBitForBit) {
  // docs/specification.md §13, demo.yaml's vehicle 1 on the runway: the pilot's flare and his §11 capture (three
  // solutions, ≈ 5 s), solved by the service while the test solves it itself.
  int iterations = 0;
  auto remote = std::async(std::launch::async, [&] {
    return client_->call(make_request("desired_trajectory", desired_trajectory_parameters(1, Eigen::Vector3d::Zero())),
                         120s, [&](const Reply& p) { iterations += p.message().size() == 0; });
  });
  const landsim::sim::Scenario s = landsim::sim::load_scenario(harness::scenario("demo.yaml"));
  const landsim::sim::DesiredTrajectory library = landsim::sim::desired_trajectory(s, s.vehicle(1));
  const Reply r = remote.get();
  ASSERT_EQ(r.status(), "ok") << r.message();
  EXPECT_GE(iterations, 3);  // a progress reply per gradient iteration of the capture's solutions
  ASSERT_TRUE(library.capture);
  EXPECT_GT(library.capture->x.size(), 100u);
  EXPECT_FALSE(library.flare_path);  // demo.yaml's flare is [A]'s exponential (flare_shape's default)
  expect_same_trajectory(landsim::trajopt::desired_trajectory_of(r), library);
}

TEST_F(Trajopt, DesiredTrajectoryRefusesAVehicleItCannotSolve) {
  struct Bad {
    std::vector<std::pair<std::string, double>> parameters;
    std::vector<std::string> says;
  };
  const std::vector<Bad> bad{
      {{{"vehicle", 9}}, {"'vehicle'", "no vehicle 9", "demo.yaml", "1 'anthropocentric'"}},
      {{{"vehicle", 3}}, {"'vehicle'", "vehicle 3 'conventional'", "anthropocentric"}},
      {{{"vehicle", 1}, {"nominal_wind_x", 5}}, {"'nominal_wind_x'", "runway"}},
      {{}, {"'vehicle'", "missing"}},
      {{{"vehicle", 1.5}}, {"'vehicle'", "whole number"}},
      {{{"vehicle", 1}, {"lead", 500}}, {"unknown parameter 'lead'"}},
  };
  for (const Bad& b : bad) {
    const Reply r = client_->call(make_request("desired_trajectory", b.parameters), 10s);
    EXPECT_EQ(r.status(), "error");
    for (const auto& s : b.says) EXPECT_NE(r.message().to_string().find(s), std::string::npos) << r.message() << " / " << s;
  }
  // The requester's function throws with the vehicle and the service's reason …
  landsim::dds::Participant participant(domain_, "test-autopilot");
  try {
    landsim::trajopt::request_desired_trajectory(participant, 3, Eigen::Vector3d::Zero(), 30s);
    ADD_FAILURE() << "vehicle 3 is conventional";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("vehicle 3"), std::string::npos) << what;
    EXPECT_NE(what.find("refused"), std::string::npos) << what;
  }
  // … and names the domain where no trajopt answers.
  landsim::dds::Participant nobody(landsim::dds::reserve_domain(), "test-autopilot");
  try {
    landsim::trajopt::request_desired_trajectory(nobody, 1, Eigen::Vector3d::Zero(), 1500ms);
    ADD_FAILURE() << "nothing answers";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no landsim-trajopt answers on domain " + std::to_string(nobody.domain())),
              std::string::npos) << e.what();
  }
}

// On the deck (docs/ship-landing.md) the flare is solved in the nominal air the requester gives — in a run the
// autopilot's, from the ship's topic — and there is no capture. The autoland flies the pilot's flare path here
// (`flare_shape: pilot_path`): it arrives with the law, every sample exactly.
TEST(TrajoptOfARun, DesiredTrajectoryOnTheDeckIsTheLibrarysInTheRequestersAir) {
  const int domain = landsim::dds::reserve_domain();
  const std::string dir = harness::temp_dir();
  const std::string file = harness::edited_copy(
      "ship_landing.yaml", dir, "ship_landing.yaml",
      {{"desired_trajectory: anthropocentric}", "desired_trajectory: anthropocentric, flare_shape: pilot_path}"}});
  harness::Process service = harness::start({bin("landsim-trajopt"), "--domain", std::to_string(domain), "--scenario", file},
                                            dir + "/trajopt.log");
  const landsim::sim::Scenario s = landsim::sim::load_scenario(file);
  landsim::sim::Vehicle v = s.vehicle(2);
  ASSERT_TRUE(v.anthropocentric && v.lands_on_deck() && v.pilot_flare_path) << v.name;
  landsim::dds::Participant participant(domain, "test-autopilot");
  const auto scenario_air = landsim::trajopt::request_desired_trajectory(participant, 2, v.nominal_wind, 60s);
  EXPECT_FALSE(scenario_air.capture);
  ASSERT_TRUE(scenario_air.flare_path);
  EXPECT_GT(scenario_air.flare_path->x.size(), 50u);  // every 0.1 s of his flare
  expect_same_trajectory(scenario_air, landsim::sim::desired_trajectory(s, v));
  // Another ship (2 m/s faster): the requester's air is the one solved in.
  v.nominal_wind.x() -= 2.0;
  const auto other_air = landsim::trajopt::request_desired_trajectory(participant, 2, v.nominal_wind, 60s);
  expect_same_trajectory(other_air, landsim::sim::desired_trajectory(s, v));  // (another flare: test_desired_trajectory)
  // Over the deck the air must be given.
  landsim::trajopt::OptimizationClient raw(participant, "test-raw");
  ASSERT_TRUE(raw.connect(10s));
  const Reply r = raw.call(make_request("desired_trajectory", {{"vehicle", 2}, {"nominal_wind_x", 1}}), 10s);
  EXPECT_EQ(r.status(), "error");
  EXPECT_NE(r.message().to_string().find("'nominal_wind_y' (m/s): missing"), std::string::npos) << r.message();
  kill(service.pid, SIGTERM);
  EXPECT_EQ(service.wait_for(5.0), 0) << service.output();
}

// The reply's layout through CDR as DDS carries it: every double of every field back exactly; a malformed reply
// (another program's trajopt) is refused naming the field.
TEST(DesiredTrajectoryReply, EveryFieldRoundTripsThroughCdrExactly) {
  const auto through_cdr = [](const Reply& r) {
    const auto bytes = landsim::dds::serialized(r);
    return landsim::dds::deserialized<Reply>(bytes.data(), bytes.size());
  };
  for (int thrust = 0; thrust < 4; ++thrust)
    for (const bool capture : {false, true})
      for (const bool flare_path : {false, true}) {
      landsim::control::DesiredTrajectory d;
      d.flare = {36.2 + 1.0 / 3.0, std::nextafter(0.6, 1.0), static_cast<landsim::control::FlareThrust>(thrust)};
      if (capture)
        d.capture = landsim::control::CapturePath{{-9256.5, -9256.5 + 1e-9, -7213.0 / 3.0},
                                                  {415.0 / 7.0, std::numeric_limits<double>::denorm_min(), -0.0},
                                                  {-0.0524, 1e-300, std::nextafter(0.0, -1.0)}};
      if (flare_path)
        d.flare_path = landsim::control::CapturePath{{0.0, 0.1 / 3.0}, {32.4 + 1e-12, -0.0}, {-0.0524 / 7.0, 0.0}};
      Reply r;
      r.request_id("round-trip");
      landsim::trajopt::put_desired_trajectory(r, d);
      const landsim::control::DesiredTrajectory back = landsim::trajopt::desired_trajectory_of(through_cdr(r));
      EXPECT_TRUE(back == d) << thrust << capture << flare_path;
      if (capture) {
        EXPECT_TRUE(std::signbit(back.capture->height[2]));  // −0 stays −0
      }
      if (flare_path) {
        EXPECT_TRUE(std::signbit(back.flare_path->height[1]));
      }
      }
}

TEST(DesiredTrajectoryReply, AMalformedReplyIsRefusedNamingTheField) {
  landsim::control::DesiredTrajectory d;
  d.capture = landsim::control::CapturePath{{0, 1}, {10, 9}, {-1, -1}};
  Reply good;
  good.request_id("dt-7");
  landsim::trajopt::put_desired_trajectory(good, d);
  const auto with_result = [&](const std::string& name, double v) {
    Reply r = good;
    for (std::size_t i = 0; i < r.result_names().size(); ++i)
      if (r.result_names()[i].to_string() == name) r.result_values()[i] = v;
    return r;
  };
  d.flare_path = landsim::control::CapturePath{{0, 2}, {30, 0}, {-0.1, -0.01}};
  Reply with_flare;
  with_flare.request_id("dt-7");
  landsim::trajopt::put_desired_trajectory(with_flare, d);
  Reply flare_too_long = with_flare, flare_one = with_flare;
  for (std::size_t i = 0; i < with_flare.result_names().size(); ++i)
    if (with_flare.result_names()[i].to_string() == "flare_path_samples")
      flare_too_long.result_values()[i] = 5, flare_one.result_values()[i] = 1;
  Reply no_height = good, short_path = good, unequal = good;
  no_height.result_names()[0] = "height";
  short_path.x().resize(1), short_path.y().resize(1), short_path.controls().resize(1);
  unequal.controls().pop_back();
  const std::vector<std::pair<Reply, std::string>> bad{{no_height, "no result 'flare_height'"},
                                                       {with_result("flare_thrust", 5), "flare_thrust"},
                                                       {with_result("capture", 0.5), "capture"},
                                                       {short_path, "the capture path has 1 samples"},
                                                       {unequal, "2, 2, 1 samples"},
                                                       {flare_too_long, "flare_path_samples 5"},
                                                       {flare_one, "flare_path_samples 1"}};
  for (const auto& [r, says] : bad) {
    try {
      landsim::trajopt::desired_trajectory_of(r);
      ADD_FAILURE() << says;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("'dt-7'"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  }
}

// Issue 17: the pilot_regulator reply's layout through CDR, every double back exactly, and a malformed one refused.
TEST(RegulatorPlanReply, RoundTripsThroughCdrExactlyAndAMalformedOneIsRefused) {
  landsim::pilot::RegulatorPlan p{89.8 + 1.0 / 3.0, 30.0, {}, true};
  for (int k = 0; k < 11; ++k) p.nodes.push_back(landsim::Controls(0.1278 + k / 7.0, -0.0, 1e-300, std::nextafter(0.2, 1.0)));
  Reply r;
  r.request_id("reg-3");
  landsim::trajopt::put_regulator_plan(r, p);
  const auto bytes = landsim::dds::serialized(r);
  const landsim::pilot::RegulatorPlan back =
      landsim::trajopt::regulator_plan_of(landsim::dds::deserialized<Reply>(bytes.data(), bytes.size()));
  EXPECT_EQ(back.start, p.start);
  EXPECT_EQ(back.tf, p.tf);
  EXPECT_EQ(back.converged, p.converged);
  ASSERT_EQ(back.nodes.size(), p.nodes.size());
  for (std::size_t k = 0; k < p.nodes.size(); ++k) EXPECT_TRUE(back.nodes[k] == p.nodes[k]) << k;
  Reply short_controls = r, no_tf = r;
  short_controls.controls().pop_back();
  no_tf.result_names()[1] = "horizon";
  for (const auto& [bad, says] : std::vector<std::pair<Reply, std::string>>{{short_controls, "43 controls for 11"},
                                                                            {no_tf, "no result 'tf'"}}) {
    try {
      landsim::trajopt::regulator_plan_of(bad);
      ADD_FAILURE() << says;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("pilot_regulator reply 'reg-3'"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  }
}

}  // namespace
