#include "landsim/sim/scenario.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "landsim/airframe/touchdown.hpp"
#include "landsim/core/units.hpp"
#include "landsim/ship/deck_axes.hpp"
#include "landsim/sim/aircraft_file.hpp"
#include "landsim/pilot/parameter_ranges.hpp"
#include "fields.hpp"
#include "scenario_reader.hpp"

namespace landsim::sim {
namespace {

// Limits of what can be flown (docs/scenario-file.md "Physical limits"): refused in `validate`, before anything runs.
constexpr double kShortestFrame = 1e-6;   // s
constexpr double kLongestFrame = 0.1;     // s: the airframe's short-period dynamics
constexpr double kLongestRun = 86400;     // s: one day
constexpr double kMaxSeed = 9007199254740992.0;  // 2^53: every whole number up to it is a double
constexpr int kMaxModes = 4096;           // Dryden's sum of sinusoids
constexpr int kMaxOutputEvery = 1000000;  // frames

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// A speed flown or held (a trim, an autopilot's, an autoland's, the pilot's, the ship approach's) lies in the
// aircraft file's validity range: beyond it the airframe's data mean nothing (docs/specification.md §1,
// docs/aircraft-file.md).
double airspeed_in_envelope(Fields& f, const std::string& key, const airframe::Aircraft& ac) {
  const double v = f.quantity(key, Dimension::kSpeed);
  const auto& e = ac.validity;
  if (!(v >= e.airspeed_min && v <= e.airspeed_max))
    throw f.error(key, number_text(v) + " m/s is outside the aircraft's envelope " + number_text(e.airspeed_min) +
                           "…" + number_text(e.airspeed_max) + " m/s (its validity: airspeed_min, airspeed_max)");
  return v;
}

// A whole number in [low, high] (a seed, a count).
double whole_number(Fields& f, const std::string& key, double value, double low, double high, const std::string& what) {
  if (!(value >= low && value <= high) || value != std::floor(value))
    throw f.error(key, "must be " + what + " (" + number_text(low) + "…" + number_text(high) + "), got " +
                           number_text(value));
  return value;
}

Controls read_controls(Fields f, bool angles_required) {
  Controls u;
  u[kThrottle] = f.quantity_or("dT", Dimension::kNone, 0.0);
  const auto angle = [&](const char* key) {
    return angles_required ? f.quantity(key, Dimension::kAngle) : f.quantity_or(key, Dimension::kAngle, 0.0);
  };
  u[kElevator] = angle("dB");
  u[kRudder] = angle("dH");
  u[kAileron] = angle("dA");
  f.finish();
  return u;
}

atmosphere::Atmosphere read_atmosphere(Fields f, double runway_heading) {
  using namespace atmosphere;
  atmosphere::Atmosphere atm;
  const std::string law = f.choice("density", {"seed_law", "isa", "constant"}, "seed_law");
  atm.density_model = law == "isa" ? DensityModel::kIsa : law == "constant" ? DensityModel::kConstant : DensityModel::kSeedLaw;
  MeanWind mean;
  if (f.has("wind")) {
    Fields w = f.child("wind");
    const double speed = w.quantity("speed", Dimension::kSpeed);
    if (speed < 0) throw w.error("speed", "must not be negative");
    const double direction = w.quantity("direction", Dimension::kAngle);
    const auto convention = w.choice("convention", {"meteorological", "navigational"}, "meteorological");
    mean.at_reference = wind_in_runway_axes(
        speed, direction, convention == "meteorological" ? WindConvention::kMeteorological : WindConvention::kNavigational,
        runway_heading);
    mean.shear = w.flag_or("shear", false);
    mean.reference_height = w.quantity_or("reference_height", Dimension::kLength, mean.reference_height);
    mean.roughness = w.quantity_or("roughness", Dimension::kLength, mean.roughness);
    if (mean.shear && !(mean.roughness > 0 && mean.reference_height > mean.roughness))
      throw w.error("roughness", "must be positive and below reference_height");
    w.finish();
  }
  std::optional<DrydenField> turbulence;
  if (f.has("turbulence")) {
    Fields t = f.child("turbulence");
    double w20 = 0;
    if (t.has("wind_at_20ft")) {
      w20 = t.quantity("wind_at_20ft", Dimension::kSpeed);
      if (w20 < 0) throw t.error("wind_at_20ft", "must not be negative");
    } else {
      const auto level = t.choice("intensity", {"light", "moderate", "severe"}, "light");
      w20 = (level == "light" ? 15.0 : level == "moderate" ? 30.0 : 45.0) * units::kKnot;  // MIL-F-8785C
    }
    const double seed = whole_number(t, "seed", t.quantity("seed", Dimension::kNone), 0, kMaxSeed, "a whole number");
    const double modes =
        whole_number(t, "modes", t.quantity_or("modes", Dimension::kNone, 256), 1, kMaxModes, "a whole number");
    t.finish();
    turbulence.emplace(static_cast<std::uint64_t>(seed), w20, static_cast<int>(modes));
  }
  std::vector<Gust> gusts;
  if (f.has("gusts")) {
    for (Fields g : f.list("gusts")) {
      Gust gust;
      const double bearing = g.quantity_or("axis", Dimension::kAngle, 0.0);  // from the runway axis, to the right
      gust.axis = Eigen::Vector3d(std::cos(bearing), 0.0, std::sin(bearing));
      gust.start = g.quantity("start", Dimension::kLength);
      gust.length = g.positive("length", Dimension::kLength);
      Fields a = g.child("amplitude");
      gust.amplitude = {a.quantity_or("x", Dimension::kSpeed, 0.0), a.quantity_or("y", Dimension::kSpeed, 0.0),
                        a.quantity_or("z", Dimension::kSpeed, 0.0)};
      a.finish();
      gust.hold = g.flag_or("hold", false);
      g.finish();
      gusts.push_back(gust);
    }
  }
  f.finish();
  atm.wind = WindField(mean, std::move(turbulence), std::move(gusts));
  return atm;
}

State read_state(Fields f) {
  State x;
  const Dimension dims[kStateSize] = {Dimension::kSpeed, Dimension::kSpeed, Dimension::kSpeed,
                                      Dimension::kAngularRate, Dimension::kAngularRate, Dimension::kAngularRate,
                                      Dimension::kAngle, Dimension::kAngle, Dimension::kAngle,
                                      Dimension::kLength, Dimension::kLength, Dimension::kLength};
  for (int i = 0; i < kStateSize; ++i) x[i] = f.quantity(std::string(kStateNames[i]), dims[i]);
  f.finish();
  return x;
}


ControlScript read_script(Fields& parent) {
  ControlScript script;
  if (!parent.has("controls")) return script;
  for (Fields p : parent.list("controls")) {
    const double t = p.quantity("t", Dimension::kTime);
    if (!script.times.empty() && !(t > script.times.back())) throw p.error("t", "times must increase along the list");
    script.times.push_back(t);
    p.text_or("comment", "");
    Controls u;  // increments over the initial controls
    u[kThrottle] = p.quantity_or("dT", Dimension::kNone, 0.0);
    u[kElevator] = p.quantity_or("dB", Dimension::kAngle, 0.0);
    u[kRudder] = p.quantity_or("dH", Dimension::kAngle, 0.0);
    u[kAileron] = p.quantity_or("dA", Dimension::kAngle, 0.0);
    p.finish();
    script.increments.push_back(u);
  }
  return script;
}

control::HoldTargets read_autopilot(Fields a, const airframe::Aircraft& ac) {
  control::HoldTargets t;
  if (a.has("altitude")) t.altitude = a.positive("altitude", Dimension::kLength);  // above the ground
  if (a.has("pitch")) t.pitch = a.quantity("pitch", Dimension::kAngle);
  if (t.altitude && t.pitch) throw a.error("pitch", "give either 'altitude' or 'pitch'");
  if (a.has("airspeed")) t.airspeed = airspeed_in_envelope(a, "airspeed", ac);
  if (a.has("heading")) t.heading = a.quantity("heading", Dimension::kAngle);
  if (a.has("bank")) t.bank = a.quantity("bank", Dimension::kAngle);
  if (t.heading && t.bank) throw a.error("bank", "give either 'heading' or 'bank'");
  t.lateral = a.flag_or("lateral", t.heading.has_value() || t.bank.has_value());
  a.finish();
  return t;
}

control::FlareThrust read_flare_thrust(Fields& f) {
  const std::string law = f.choice("flare_thrust", {"R1", "R2", "R3", "R4"}, "R2");
  return law == "R1" ? control::FlareThrust::kR1
         : law == "R3" ? control::FlareThrust::kR3
         : law == "R4" ? control::FlareThrust::kR4
                       : control::FlareThrust::kR2;
}

// The automatic landing of docs/specification.md §5–§7 (docs/scenario-file.md): the vectoring heading relative to the
// runway, the altitude held until the glideslope, the approach speed, the flare height.
control::AutolandSettings read_autoland(Fields a, const airframe::Aircraft& ac) {
  control::AutolandSettings s;
  s.vectoring_heading = a.quantity("vectoring_heading", Dimension::kAngle);
  s.altitude = a.positive("altitude", Dimension::kLength);
  s.approach_speed = airspeed_in_envelope(a, "airspeed", ac);
  if (a.has("flare_height")) s.flare.height = a.positive("flare_height", Dimension::kLength);
  s.flare.thrust = read_flare_thrust(a);
  s.height_integral = a.flag_or("height_integral", false);  // issue 17, docs/autopilot-design.md
  a.finish();
  return s;
}

// A compensatory pilot model (docs/specification.md §9): T_D, T1, the reaction delay, the gain (rad per m, given as a
// number).
pilot::CompensatoryParameters read_compensatory(Fields f, const pilot::ParameterRanges& ranges, const char* task,
                                                pilot::CompensatoryParameters p) {
  p.td = f.has("T_D") ? f.positive("T_D", Dimension::kTime) : p.td;
  p.t1 = f.quantity_or("T1", Dimension::kTime, p.t1);
  p.tau = f.quantity_or("delay", Dimension::kTime, p.tau);
  p.gain = f.quantity_or("gain", Dimension::kNone, p.gain);
  try {
    pilot::validate(p, ranges, task);
  } catch (const std::invalid_argument& e) {
    throw f.error_here(e.what());
  }
  f.finish();
  return p;
}


// The modelled pilot (docs/specification.md §9, §10; docs/pilot-landing.md): every key optional, defaults in
// PilotSettings.
pilot::PilotSettings read_pilot(Fields f, const airframe::Aircraft& ac) {
  pilot::PilotSettings p;
  if (f.has("glideslope"))
    p.glideslope = read_compensatory(f.child("glideslope"), pilot::kGlideslopeRanges, "glideslope pilot", p.glideslope);
  if (f.has("flare")) p.flare = read_compensatory(f.child("flare"), pilot::kFlareRanges, "flare pilot", p.flare);
  if (f.has("lateral"))
    p.lateral = read_compensatory(f.child("lateral"), pilot::kLateralRanges, "lateral pilot", p.lateral);
  p.flare_law.height = f.has("flare_height") ? f.positive("flare_height", Dimension::kLength) : p.flare_law.height;
  p.flare_law.thrust = read_flare_thrust(f);
  p.approach_speed = f.has("airspeed") ? airspeed_in_envelope(f, "airspeed", ac) : p.approach_speed;
  if (f.has("capture")) p.capture_regulator = f.choice("capture", {"compensatory", "regulator"}, "compensatory") == "regulator";
  f.finish();
  return p;
}

Takeover read_takeover(Fields f) {
  Takeover t;
  if (f.has("time")) {
    t.time = f.quantity("time", Dimension::kTime);
    if (*t.time < 0) throw f.error("time", "must not be negative");
  }
  if (f.has("height")) t.gear_height = f.positive("height", Dimension::kLength);
  if (f.has("mode")) {
    const auto m = f.choice("mode", {"localizer_capture", "glideslope", "flare"}, "flare");
    t.mode = m == "localizer_capture" ? control::AutolandMode::kLocalizerCapture
             : m == "glideslope"      ? control::AutolandMode::kGlideslopeTrack
                                      : control::AutolandMode::kFlare;
  }
  if (!t.time && !t.gear_height && !t.mode) throw f.error_here("give 'time', 'height' or 'mode'");
  f.finish();
  return t;
}

// The initial state of one vehicle: a trim in the scenario's world, or given.
void read_initial(Fields initial, const Scenario& s, Vehicle& v) {
  if (initial.has("trim") == initial.has("state")) throw initial.error_here("give exactly one of 'trim' or 'state'");
  if (initial.has("trim")) {
    Fields t = initial.child("trim");
    airframe::TrimRequest req;
    req.airspeed = airspeed_in_envelope(t, "airspeed", s.aircraft);
    req.flight_path = t.quantity_or("flight_path", Dimension::kAngle, 0.0);
    req.flight_path_over_ground = t.choice("flight_path_reference", {"air", "ground"}, "air") == "ground";
    req.height = t.positive("height", Dimension::kLength);  // above the ground: the gear is checked below
    req.x = t.quantity_or("x", Dimension::kLength, 0.0);
    req.z = t.quantity_or("z", Dimension::kLength, 0.0);
    if (t.has("track") && t.has("heading")) throw t.error("track", "give either 'track' or 'heading'");
    req.heading = t.quantity_or("heading", Dimension::kAngle, 0.0);
    if (t.has("track")) req.track = t.quantity("track", Dimension::kAngle);
    t.finish();
    req.environment.wind = s.atmosphere.wind.at(Eigen::Vector3d(req.x, req.height, req.z), 0.0);
    req.environment.density = s.atmosphere.density_model;
    try {
      const auto result = airframe::trim(s.aircraft, s.aircraft.configuration(v.configuration), req, s.model);
      v.initial_state = result.x;
      v.initial_controls = result.u;
    } catch (const std::runtime_error& e) {
      throw initial.error("trim", e.what());
    }
    v.trim = req;
  } else {
    v.initial_state = read_state(initial.child("state"));
    v.initial_controls = read_controls(initial.child("controls"), true);
  }
  // In flight: the main gear above the ground (runway) or the deck plane (Yg = 0 of the landing's axes, the deck at
  // height 0) — a start below it flies underground (issue 12).
  const double gear = airframe::main_gear_height(v.initial_state, s.aircraft);
  if (!(gear > 0))
    throw initial.error(initial.has("trim") ? "trim" : "state",
                        "the main gear starts " + number_text(-gear) + " m below the ground: give a height above it");
  initial.finish();
}

std::optional<ship::ShipParameters> read_ship(Fields f) {
  ship::ShipParameters p;
  p.start = {f.quantity_or("x", Dimension::kLength, 0.0), f.quantity_or("height", Dimension::kLength, 0.0),
             f.quantity_or("z", Dimension::kLength, 0.0)};
  p.course = f.quantity_or("course", Dimension::kAngle, 0.0);
  p.speed = f.quantity_or("speed", Dimension::kSpeed, 0.0);
  if (p.speed < 0) throw f.error("speed", "must not be negative");
  p.drift = f.quantity_or("drift", Dimension::kAngle, 0.0);
  p.approach_bearing = f.quantity_or("approach_bearing", Dimension::kAngle, 0.0);
  if (f.has("seaway")) {  // issue 17: the deck's heave, pitch and roll (docs/ship-landing.md "Deck motion")
    Fields w = f.child("seaway");
    ship::Seaway seaway;
    if (w.has("sea_state")) {
      const double code = whole_number(w, "sea_state", w.quantity("sea_state", Dimension::kNone), 3, 6, "a sea state");
      seaway.sea = ship::sea_state(static_cast<int>(code));
    } else if (!w.has("significant_height")) {
      throw f.error("seaway", "give 'sea_state' (3…6) or 'significant_height' and 'peak_period'");
    }
    if (w.has("significant_height")) seaway.sea.significant_height = w.positive("significant_height", Dimension::kLength);
    if (w.has("peak_period")) seaway.sea.peak_period = w.positive("peak_period", Dimension::kTime);
    if (!(seaway.sea.peak_period > 0)) throw w.error("peak_period", "give the seaway's peak period");
    seaway.heading = w.quantity_or("heading", Dimension::kAngle, seaway.heading);
    seaway.seed = static_cast<unsigned>(whole_number(w, "seed", w.quantity_or("seed", Dimension::kNone, 1), 0, 4294967295.0, "a whole number"));
    seaway.components = static_cast<int>(
        whole_number(w, "components", w.quantity_or("components", Dimension::kNone, seaway.components), 1, 10000, "a whole number"));
    w.finish();
    p.motion = std::make_shared<const ship::ShipMotion>(seaway, ship::Hull{}, p.speed);
  }
  f.finish();
  return p;
}

// docs/specification.md §15 (docs/touchdown.md): any tolerance given replaces its default.
TouchdownTolerances read_tolerances(Fields f) {
  TouchdownTolerances t;
  const auto positive_or = [&](const char* key, Dimension d, double fallback) {
    return f.has(key) ? f.positive(key, d) : fallback;
  };
  t.threshold_x = f.quantity_or("threshold_x", Dimension::kLength, t.threshold_x);
  t.min_past_threshold = f.quantity_or("min_past_threshold", Dimension::kLength, t.min_past_threshold);
  t.max_past_threshold = f.quantity_or("max_past_threshold", Dimension::kLength, t.max_past_threshold);
  if (!(t.max_past_threshold > t.min_past_threshold))
    throw f.error("max_past_threshold", "must exceed min_past_threshold");
  t.max_lateral = positive_or("max_lateral", Dimension::kLength, t.max_lateral);
  t.max_sink = positive_or("max_sink", Dimension::kSpeed, t.max_sink);
  t.min_pitch = f.quantity_or("min_pitch", Dimension::kAngle, t.min_pitch);
  t.max_pitch = f.quantity_or("max_pitch", Dimension::kAngle, t.max_pitch);
  if (!(t.max_pitch > t.min_pitch)) throw f.error("max_pitch", "must exceed min_pitch");
  t.max_bank = positive_or("max_bank", Dimension::kAngle, t.max_bank);
  t.max_heading_error = positive_or("max_heading_error", Dimension::kAngle, t.max_heading_error);
  f.finish();
  return t;
}

// `ils:` (docs/scenario-file.md "ILS"): the published glide path angle and the beams' misalignment as received,
// within ICAO's tolerances; optionally the antennas. Given to every autoland and pilot (after they are read).
constexpr double kMinGlidePathAngle = 2.5 * units::kDeg;  // PANS-OPS Vol. II: ILS glide paths 2.5°…3.5°
constexpr double kMaxGlidePathAngle = 3.5 * units::kDeg;  // (steeper: non-standard, special approval)
constexpr double kGlidePathTolerance = 0.075;   // Annex 10 Vol. I 3.1.5.1.2.2: θ within 7.5 % (Facility Cat I, II)
constexpr double kCourseTolerance = 10.5;       // m, Annex 10 Vol. I 3.1.3.6.1: at the ILS reference datum (Cat I)

void read_ils(Fields f, Scenario& s) {
  nav::IlsGeometry& g = s.ils;
  if (f.has("glideslope_angle")) {
    g.glideslope_angle = f.quantity("glideslope_angle", Dimension::kAngle);
    if (!(g.glideslope_angle >= kMinGlidePathAngle && g.glideslope_angle <= kMaxGlidePathAngle))
      throw f.error("glideslope_angle", "must be 2.5…3.5 deg (PANS-OPS Vol. II's ILS glide paths), got " +
                                            number_text(g.glideslope_angle / units::kDeg) + " deg");
    // Annex 10 Vol. I 3.1.5.6: the linear zone is 0.12 θ either side (kept as built when the default angle is given).
    if (g.glideslope_angle != nav::IlsGeometry{}.glideslope_angle) g.glideslope_linear_zone = 0.12 * g.glideslope_angle;
  }
  g.glideslope_x = f.quantity_or("glideslope_antenna_x", Dimension::kLength, g.glideslope_x);
  g.localizer_x = f.quantity_or("localizer_antenna_x", Dimension::kLength, g.localizer_x);
  const double datum = s.tolerances.threshold_x;  // the ILS reference datum: above the threshold
  if (!(g.glideslope_x > datum)) throw f.error("glideslope_antenna_x", "must be past the threshold (tolerances.threshold_x)");
  if (!(g.localizer_x > g.glideslope_x))
    throw f.error("localizer_antenna_x", "must be beyond the glideslope antenna (the stop end)");
  g.glideslope_offset = f.quantity_or("glideslope_offset", Dimension::kAngle, 0.0);
  const double path_limit = kGlidePathTolerance * g.glideslope_angle;
  if (!(std::abs(g.glideslope_offset) <= path_limit))
    throw f.error("glideslope_offset", "must be within ±7.5 % of the glide path angle, ±" +
                                           number_text(path_limit / units::kDeg) + " deg (ICAO Annex 10 Vol. I 3.1.5.1.2.2)");
  g.localizer_offset = f.quantity_or("localizer_offset", Dimension::kAngle, 0.0);
  const double course_limit = std::atan(kCourseTolerance / (g.localizer_x - datum));
  if (!(std::abs(g.localizer_offset) <= course_limit))
    throw f.error("localizer_offset", "must be within ±" + number_text(course_limit / units::kDeg) +
                                          " deg: ±10.5 m at the threshold (ICAO Annex 10 Vol. I 3.1.3.6.1, Cat I)");
  f.finish();
  for (Vehicle& v : s.vehicles) {
    if (v.autoland) v.autoland->ils = g;
    if (v.pilot) v.pilot->ils = g;
  }
}

// `loading:` (docs/scenario-file.md "Loading"): the gross weight and the CG replace the aircraft file's, within its
// validity.mass_min … cg_max; the inertias scale with the mass (the radii of gyration kept), the main gear stays
// where it is on the structure (its body-axis x moves by the CG's shift).
void read_loading(Fields f, airframe::Aircraft& ac) {
  const auto& v = ac.validity;
  if (!v.mass_min) throw f.error_here("the aircraft file gives no loading limits (validity.mass_min … cg_max)");
  if (f.has("mass")) {
    const double mass = f.quantity("mass", Dimension::kMass);
    if (!(mass >= *v.mass_min && mass <= *v.mass_max))
      throw f.error("mass", number_text(mass) + " kg is outside the aircraft's " + number_text(*v.mass_min) + "…" +
                                number_text(*v.mass_max) + " kg (its validity: mass_min, mass_max)");
    const double scale = mass / ac.mass;
    ac.ix *= scale, ac.iy *= scale, ac.iz *= scale, ac.ixy *= scale;
    ac.mass = mass;
  }
  if (f.has("cg")) {
    const double cg = f.quantity("cg", Dimension::kNone);
    if (!(cg >= *v.cg_min && cg <= *v.cg_max))
      throw f.error("cg", number_text(cg) + " % MAC is outside the aircraft's " + number_text(*v.cg_min) + "…" +
                              number_text(*v.cg_max) + " % MAC (its validity: cg_min, cg_max)");
    ac.main_gear.x() += (cg - ac.cg) * 0.01 * ac.chord;  // an aft CG: the gear further forward of it
    ac.cg = cg;
  }
  f.finish();
}

}  // namespace

Controls ControlScript::at(double t) const {
  if (times.empty() || t <= times.front()) return times.empty() ? Controls::Zero().eval() : increments.front();
  for (std::size_t i = 1; i < times.size(); ++i) {
    if (t < times[i]) {
      const double s = (t - times[i - 1]) / (times[i] - times[i - 1]);
      return increments[i - 1] + s * (increments[i] - increments[i - 1]);
    }
  }
  return increments.back();
}

const Vehicle& Scenario::vehicle(int id) const {
  for (const auto& v : vehicles)
    if (v.id == id) return v;
  throw std::out_of_range("scenario has no vehicle " + std::to_string(id));
}

// The whole scenario from its root mapping (scenario_reader.hpp).
Scenario read_scenario(Fields root) {
  const std::string file = root.file();
  Scenario s;
  s.file = file;
  root.text_or("description", "");

  s.aircraft_file = root.path("aircraft");
  s.aircraft = parse_aircraft(root.file_text("aircraft", s.aircraft_file), s.aircraft_file);
  if (root.has("loading")) read_loading(root.child("loading"), s.aircraft);

  s.frame = root.positive("frame", Dimension::kTime);
  if (s.frame > kLongestFrame) throw root.error("frame", "must be at most 0.1 s for the airframe's short-period dynamics");
  if (s.frame < kShortestFrame) throw root.error("frame", "must be at least 1 µs (1e-6 s)");
  s.runway_heading = root.quantity_or("runway_heading", Dimension::kAngle, 0.0);
  if (root.has("model")) {
    Fields m = root.child("model");
    s.model.gyroscopic = m.flag_or("gyroscopic", true);
    m.finish();
  }
  s.atmosphere = root.has("atmosphere") ? read_atmosphere(root.child("atmosphere"), s.runway_heading)
                                        : atmosphere::Atmosphere{};
  if (root.has("ship")) s.ship = read_ship(root.child("ship"));

  // A vehicle reads its own keys; the top level's configuration is the default for every vehicle.
  const std::string default_config = root.text_or("configuration", "");
  const auto check_config = [&](Fields& f, const std::string& key, const std::string& name) {
    try {
      (void)s.aircraft.configuration(name);
    } catch (const std::invalid_argument& e) {
      throw f.error(key, e.what());
    }
  };
  const auto read_vehicle = [&](Fields& f, Vehicle& v) {
    v.configuration = f.text_or("configuration", default_config);
    if (v.configuration.empty()) throw f.error("configuration", "missing (here or at the top level)");
    check_config(f, f.has("configuration") ? "configuration" : "initial", v.configuration);
    read_initial(f.child("initial"), s, v);
    v.script = read_script(f);
    if (f.has("autopilot")) v.autopilot = read_autopilot(f.child("autopilot"), s.aircraft);
    if (f.has("autoland")) {
      if (v.autopilot) throw f.error("autoland", "give either 'autopilot' or 'autoland'");
      Fields a = f.child("autoland");
      v.anthropocentric = a.choice("desired_trajectory", {"conventional", "anthropocentric"}, "conventional") ==
                          "anthropocentric";
      v.pilot_flare_path = a.choice("flare_shape", {"exponential", "pilot_path"}, "exponential") == "pilot_path";
      if (v.pilot_flare_path && !v.anthropocentric)
        throw a.error("flare_shape", "'pilot_path' is the anthropocentric autoland's: give 'desired_trajectory: anthropocentric'");
      for (const char* key : {"flare_height", "flare_thrust"})
        if (v.anthropocentric && a.has(key))
          throw a.error(key, "the anthropocentric autoland flies the pilot's flare: give it in 'pilot'");
      v.autoland = read_autoland(a, s.aircraft);
      if (v.anthropocentric && !f.has("pilot"))
        throw a.error("desired_trajectory", "'anthropocentric' flies the vehicle's pilot's trajectory: give a 'pilot'");
    }
    if (f.has("ship_approach")) {
      if (v.autopilot) throw f.error("ship_approach", "give either 'autopilot' or 'ship_approach'");
      if (!s.ship) throw f.error("ship_approach", "needs the scenario's 'ship'");
      Fields a = f.child("ship_approach");
      ShipApproach sa;
      sa.altitude = a.positive("altitude", Dimension::kLength);
      sa.airspeed = airspeed_in_envelope(a, "airspeed", s.aircraft);
      sa.bank_limit = a.has("bank_limit") ? a.positive("bank_limit", Dimension::kAngle) : sa.bank_limit;
      if (sa.bank_limit >= 1.2) throw a.error("bank_limit", "must be below 69 deg");
      if (a.has("along_limit")) {
        sa.along_limit = a.quantity("along_limit", Dimension::kLength);
        if (sa.along_limit >= 0) throw a.error("along_limit", "X_r is before the touchdown point: must be negative");
      }
      a.finish();
      v.ship_approach = sa;
      if (v.autoland) {  // the landing on the deck (docs/ship-landing.md)
        if (s.ship->start.y() != 0.0)
          throw root.child("ship").error("height", "a landing on the deck needs it at 0 m (the ground contact is at Yg = 0)");
        if (std::abs(v.autoland->altitude - sa.altitude) > 1e-9)
          throw f.child("autoland").error("altitude", "must equal the ship_approach's: the line is joined at it");
        // Still air as it moves over the deck: −WK in the deck's axes.
        v.nominal_wind = ship::air_over_deck(ship::ship_state(*s.ship, 0.0));
      }
    }
    if (f.has("pilot")) v.pilot = read_pilot(f.child("pilot"), s.aircraft);
    if (v.pilot && v.ship_approach && !v.autoland)
      throw f.error("pilot", "the ship approach has no manual phase of its own: give an 'autoland' for the pilot to take over from");
    if (v.pilot && v.pilot->capture_regulator && v.lands_on_deck())  // issue 17: the §11 capture is the runway ILS's
      throw f.child("pilot").error("capture", "the §11 regulator captures a runway's glideslope: not a deck landing");
    if (f.has("takeover")) {
      if (!v.pilot) throw f.error("takeover", "needs a 'pilot' to take over");
      if (!v.autoland && !v.autopilot) throw f.error("takeover", "nothing to take over from: the pilot flies from the start");
      v.takeover = read_takeover(f.child("takeover"));
      if (v.takeover->mode && !v.autoland) throw f.error("takeover", "'mode' needs an 'autoland'");
    }
  };
  if (root.has("vehicles")) {
    if (root.has("initial")) throw root.error("initial", "give 'initial' inside each of 'vehicles'");
    if (!default_config.empty()) check_config(root, "configuration", default_config);
    int id = 0;
    for (Fields f : root.list("vehicles")) {
      Vehicle v;
      v.id = ++id;
      v.name = f.text_or("name", "vehicle " + std::to_string(id));
      read_vehicle(f, v);
      f.finish();
      for (const auto& other : s.vehicles)
        if (other.name == v.name) throw f.error("name", "'" + v.name + "' is used twice");
      s.vehicles.push_back(std::move(v));
    }
    if (s.vehicles.empty()) throw root.error("vehicles", "at least one vehicle is needed");
  } else {
    Vehicle v;
    v.name = "vehicle 1";
    read_vehicle(root, v);
    s.vehicles.push_back(std::move(v));
  }

  Fields end = root.child("end");
  s.end_time = end.positive("time", Dimension::kTime);
  if (s.end_time > kLongestRun) throw end.error("time", "must be at most one day (86400 s)");
  s.stop_at_touchdown = end.flag_or("touchdown", true);
  end.finish();
  if (root.has("tolerances")) {
    s.tolerances = read_tolerances(root.child("tolerances"));
  } else {
    for (const auto& v : s.vehicles)  // docs/specification.md §15's defaults are a runway's; a deck's size is the scenario's to say
      if (v.lands_on_deck())
        throw root.error("tolerances", "'" + v.name + "' lands on the deck: give the deck's touchdown tolerances (docs/ship-landing.md)");
  }
  if (root.has("ils")) read_ils(root.child("ils"), s);
  if (root.has("output")) {
    Fields o = root.child("output");
    const double every = whole_number(o, "every", o.quantity_or("every", Dimension::kNone, 1), 1, kMaxOutputEvery,
                                      "a whole number of frames");
    s.output_every = static_cast<int>(every);
    o.finish();
  }
  root.finish();
  return s;
}

Scenario load_scenario(const std::string& file) { return read_scenario(load_yaml(file)); }

Scenario parse_scenario(const std::string& text, const std::string& file) {
  return read_scenario(parse_yaml(text, file));
}

}  // namespace landsim::sim
