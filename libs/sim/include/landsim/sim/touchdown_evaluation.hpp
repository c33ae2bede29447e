#pragma once
// docs/specification.md §15: the touchdown state against configurable tolerances (scenario key `tolerances:`,
// docs/touchdown.md for the sources of the defaults), and the approach monitored on the way down: the deviations from
// the desired path, the peak load factor, the bank-limit exceedances of docs/specification.md §7.
#include <optional>
#include <string>
#include <vector>

#include "landsim/nav/ils.hpp"
#include "landsim/sim/vehicle_result.hpp"
#include "landsim/sim/touchdown_tolerances.hpp"

namespace landsim::sim {

// Each tolerance met or not (the criteria of a campaign's table, docs/campaigns.md).
struct TouchdownChecks {
  bool not_short = true, not_long = true, lateral = true, sink = true, pitch = true, bank = true, heading = true;
};

struct TouchdownReport {
  double sink_rate = 0, past_threshold = 0, lateral = 0, airspeed = 0, pitch = 0, bank = 0, heading_error = 0;
  TouchdownChecks within;
  std::vector<std::string> violations;  // one line per tolerance not met, e.g. "sink rate 3.20 m/s > 3.05 m/s"
  bool within_tolerances() const { return violations.empty(); }
};

// The heading error is ψ itself (the runway is the X axis of the landing axes).
TouchdownReport evaluate_touchdown(const Sample& touchdown, const TouchdownTolerances& tolerances);

// Why a touchdown is outside its tolerances, where its state shows a cause (issue 17: `make demo` prints every
// landing within its tolerances or why not; docs/touchdown.md "Why not"): a line a cause found, none if the landing
// is within them. A nose-high touchdown at least 10 kt below the approach speed flown (approach_speed, m/s) is the
// slow aircraft's attitude — Boeing's 747 tail-strike warning, 10–12° of pitch at 10–15 kt below Vref; a violation
// with no cause the state shows is said to be unexplained by it. A touchdown too long, too short or too hard after
// the pilot's own flare in turbulence (pilots_flare_in_turbulence) is that flare law's: in light turbulence it lands
// within in about half the draws whatever its parameters (TakeoverFlare.*, docs/pilot-landing.md).
std::vector<std::string> touchdown_causes(const TouchdownReport& report, double approach_speed,
                                          bool pilots_flare_in_turbulence = false);

// Over the approach (docs/specification.md §15): fed every recorded sample of one vehicle, in the axes of its landing
// (deck_landing.hpp's in_landing_axes). Every figure is of the final approach and landing: from the glideslope's
// capture (the first frame within a tenth of its linear zone, or across it) to the end — its overshoot included,
// the vectoring, the localizer capture or the ship approach before it not.
// The capture is the received beam's (the scenario's `ils:` with its offsets, what the autoland captures); the
// glideslope deviation is measured from the TRUE path — the published angle through the antenna, no offsets — so a
// misaligned beam shows as the deviation it makes the aircraft fly (docs/scenario-file.md "ILS").
class ApproachMonitor {
 public:
  explicit ApproachMonitor(nav::IlsGeometry ils = {}) : ils_(ils) {}
  void add(const Sample& s);
  double peak_load_factor() const { return a_.peak_load_factor; }
  double max_glideslope_deviation() const { return a_.max_glideslope_deviation; }
  double max_lateral_deviation() const { return a_.max_lateral_deviation; }
  long bank_limit_exceedances() const { return a_.bank_limit_exceedances; }
  const ApproachSummary& summary() const { return a_; }
  // Its whole state, for a checkpoint (docs/runtime.md "Checkpoint and resume").
  struct State {
    ApproachSummary summary;
    bool final = false;
    std::optional<double> last_glideslope;
  };
  State state() const { return {a_, final_, last_glideslope_}; }
  void restore(const State& s) { a_ = s.summary, final_ = s.final, last_glideslope_ = s.last_glideslope; }

 private:
  nav::IlsGeometry ils_;
  ApproachSummary a_;
  bool final_ = false;                      // on the final approach: the glideslope captured
  std::optional<double> last_glideslope_;  // the previous sample's εr
};

}  // namespace landsim::sim
