#pragma once
// What a run gives (the result types of the in-process runner and of the distributed recorder alike): a recorded
// frame of a vehicle, why a vehicle's flight ended, what its final approach was, and the run's vehicles together.
// Apart from the runner (runner.hpp), so that what only reads results — the frame, the deck landing, output, the
// recorder — does not include the runner.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "landsim/atmosphere/wind_field.hpp"
#include "landsim/sim/vehicle_step.hpp"

namespace landsim::sim {

// One recorded frame of one vehicle.
struct Sample {
  int vehicle = 1;
  long step = 0;
  double t = 0;
  State x;
  Controls u;
  atmosphere::AirData air;
  double alpha = 0, beta = 0, airspeed = 0, normal_load_factor = 0, gear_height = 0;
  double climb_rate = 0;  // Ẏg, m/s
  double localizer_ddm = 0, glideslope_ddm = 0;  // Derived's: NaN on a deck landing
  bool pilot_engaged = false;  // u is the pilot's (docs/specification.md §13); not written to the CSV (the recorder has the source)
};

Sample make_sample(int vehicle, long step, double t, const State& x, const Controls& u, const atmosphere::AirData& air,
                   const Derived& d);

enum class EndReason { kEndTime, kTouchdown, kDiverged };
std::string_view end_reason_name(EndReason r);
EndReason end_reason(std::string_view name);  // of end_reason_name; throws std::invalid_argument for another

// docs/specification.md §15 over the final approach (from the glideslope's capture), in the landing's axes
// (touchdown_evaluation.hpp's ApproachMonitor): of the recorded frames (every output_every-th and the last), so that
// the distributed recorder finds the same.
struct ApproachSummary {
  double peak_load_factor = 0;
  double max_glideslope_deviation = 0;  // |h − h_glideslope|, m, gear 30…300 m
  double max_lateral_deviation = 0;     // |Z|, m, gear below 300 m
  long bank_limit_exceedances = 0;      // frames with |γ| > F(H) of docs/specification.md §7
};

struct VehicleResult {
  int vehicle = 1;
  EndReason reason = EndReason::kEndTime;
  std::string message;  // for kDiverged: what, when
  Sample last;          // the final sample (the touchdown state for kTouchdown)
  Sample landing;       // the same in the landing's axes (the deck's at its time, for a deck landing)
  long steps = 0;
  ApproachSummary approach;
};

struct RunResult {
  std::vector<VehicleResult> vehicles;  // in the scenario's order
  bool diverged() const;
  double flown() const;  // s, the simulated time of the vehicle that flew longest (its last state's t)
};

// Where the recorded frames go (the CSV writer, the recording, a test's vector).
using SampleSink = std::function<void(const Sample&)>;

}  // namespace landsim::sim
