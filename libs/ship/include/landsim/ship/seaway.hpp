#pragma once
// The seaway and the ship's motion in it (issue 17, docs/ship-landing.md "Deck motion"; beyond the seed,
// docs/specification.md §4):
// - the sea: the Bretschneider (ITTC, modified Pierson–Moskowitz) spectrum of a significant height Hs and a peak
//   period Tp, S(ω) = 5/16 · Hs² ωp⁴ ω⁻⁵ · exp(−5/4 · (ωp/ω)⁴), whose zeroth moment is Hs²/16; the sea state's Hs and
//   most probable Tp from the open-ocean table of Bales (1983) for the North Atlantic (sea_state());
// - its time history: N components of amplitude √(2 S(ω_j) Δω), each frequency drawn inside its bin (no repetition
//   after 2π/Δω) and each phase uniform, from a seed — a pure function of time, the same in every process;
// - the ship's response, heave and pitch by the closed-form transfer functions of Jensen, Mansour & Olsen (2004,
//   Ocean Engineering 31, 61–85) for a box-like hull of length L, beam B, draught T and block coefficient Cb at Froude
//   number U/√(gL) (as the DTU NetSSE and Fossen's MSS implementations write them), roll by a one-degree-of-freedom
//   oscillator of natural period T4 and damping ratio ζ4 driven by the beam component of the effective wave slope
//   (k |sin μ| e^(−kT)); each at the encounter frequency ω_e = ω − ω²U cos μ / g.
// Phases (the transfer functions are amplitudes only): heave in phase with the wave at the centre of motion, pitch
// with its slope along the ship, roll lagging the beam slope by the oscillator's phase — the long-wave limits.
#include <vector>

namespace landsim::ship {

struct SeaState {
  double significant_height = 0;  // Hs, m
  double peak_period = 0;         // Tp (modal), s
};

// Sea states 3 to 6 of the open-ocean table (Bales 1983, North Atlantic): Hs the band's mean, Tp the most probable
// modal period (3: 0.88 m, 7.5 s; 4: 1.88 m, 8.8 s; 5: 3.25 m, 9.7 s; 6: 5.0 m, 12.4 s). Throws for another code.
SeaState sea_state(int code);

// S(ω), m²·s/rad.
double bretschneider(const SeaState& sea, double omega);

// The hull whose motion the deck has: a notional carrier of the 747's deck (docs/ship-landing.md).
struct Hull {
  double length = 317;         // L, m (waterline)
  double beam = 40.8;          // B, m
  double draught = 11.3;       // T, m
  double block = 0.60;         // Cb
  double roll_period = 22;     // T4, s
  double roll_damping = 0.07;  // ζ4
  double touchdown_aft = 100;  // m, the touchdown point aft of the centre of motion (on the centreline)
};

struct Seaway {
  SeaState sea;
  double heading = 3.141592653589793;  // μ, rad: the waves' direction of travel relative to the ship's course
                                       // (π: head seas, from ahead)
  unsigned seed = 1;
  int components = 200;
};

struct WaveComponent {
  double omega = 0, amplitude = 0, phase = 0;  // rad/s (absolute), m, rad
};

// The components of the sea's elevation (ω from 0.3 ωp to 5 ωp in equal bins: 99.8 % of the spectrum's m0).
std::vector<WaveComponent> wave_components(const Seaway& seaway);

// Jensen–Mansour–Olsen transfer functions at absolute wave frequency ω: heave m/m, pitch rad/m; roll rad/m.
struct ResponseAmplitudes {
  double heave = 0, pitch = 0, roll = 0;
};
ResponseAmplitudes response_amplitudes(const Hull& hull, double speed, double heading, double omega);

// The ship's rigid-body motion at a time: heave (m, up), pitch (rad, bow up), roll (rad, starboard down), their
// rates; and the deck's height and climb rate at the touchdown point (heave − touchdown_aft · pitch). Zero: a ship
// in still water.
struct DeckMotion {
  double heave = 0, pitch = 0, roll = 0;
  double heave_rate = 0, pitch_rate = 0, roll_rate = 0;
  double touchdown_height = 0, touchdown_climb_rate = 0;
};

// The motion of a hull at a speed in a seaway: the components and their responses computed once.
class ShipMotion {
 public:
  ShipMotion(const Seaway& seaway, const Hull& hull, double speed);
  DeckMotion at(double t) const;
  const Seaway& seaway() const { return seaway_; }
  const Hull& hull() const { return hull_; }

 private:
  struct Mode {
    double encounter, heave, pitch, roll, phase, roll_lag;
  };
  Seaway seaway_;
  Hull hull_;
  std::vector<Mode> modes_;
};

}  // namespace landsim::ship
