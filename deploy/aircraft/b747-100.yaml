# Boeing 747-100 in the approach and landing configurations, in the seed's axes (docs/specification.md §0, §1).
#
# Source of every aerodynamic and mass number: R. K. Heffley, W. F. Jewell, "Aircraft Handling Qualities Data",
# NASA CR-2144, 1972, Section IX (B-747): Tables IX-1 (condition 1), IX-2 (condition 2), IX-3 (weight, inertias,
# geometry), as reproduced in D. A. Caughey, "Introduction to Aircraft Stability and Control", Cornell M&AE 5070
# course notes, 2011, §5.4, Tables 5.3 and 5.4. Derivatives are per radian in stability axes at the reference
# angle of attack (measured from the fuselage reference line); rate derivatives per p·b/2V, r·b/2V, q·c/2V.
# docs/aircraft-b747.md lists each conversion and the decisions taken where the sources disagree.
#
# Conversion from the US convention (docs/specification.md §0): mx = Cl, my = −Cn, mz = Cm; ωx = p, ωy = −r, ωz = q;
# Cz = CY (z1 to the right wing = US y). The seed scales ωz and α̇ by b/V (b = chord), US data by c/(2V): so
# mz^ω̄z = Cmq/2, mz^ᾱ = Cmα̇/2, Cy^ω̄z = CLq/2, Cy^ᾱ = CLα̇/2. Lateral rates: ω·l/(2V) in both, l = span.
# Lift and drag: Cy0 = CL − CLα·α_ref (δB = 0 at the reference: the 747 trims with its stabilizer); parabolic
# polar Cx = Cx0 + B·Cy² with B = CDα/(2·CL·CLα) and Cx0 = CD − B·CL², so CD and CDα hold at the reference.
# Pitch: mz0 = −Cmα·α_ref, so mz = 0 at the reference with δB = 0 (no published Cm0; the stabilizer's own
# effectiveness is not published, hence cy_stabilizer = mz_stabilizer = 0).
name: Boeing 747-100
source: NASA CR-2144 (Heffley & Jewell 1972) Section IX, via Caughey 2011 Tables 5.3-5.4

mass: 564032 lb            # CR-2144 Table IX-3: W = 564,032 lbf at 1 g (conditions 1 and 2)

inertia:                   # CR-2144 Table IX-3, body axes (x along the fuselage reference line)
  Ix: 14.2e6 slug*ft2      # roll: Ix(US)
  Iy: 45.4e6 slug*ft2      # yaw about y1 (up) = Iz(US)
  Iz: 32.3e6 slug*ft2      # pitch about z1 (right wing) = Iy(US)
  Ixy: -870050 slug*ft2    # ∫x1·y1 dm = −∫x·z dm = −Ixz(US), Ixz(US) = +870,050

geometry:                  # CR-2144 Table IX-3 / Fig. IX-2
  wing_area: 5500 ft2      # S
  span: 195.68 ft          # l
  chord: 27.31 ft          # b, mean aerodynamic chord
  cg: 25                   # x̄T, % MAC: the data's reference CG (CR-2144 Table IX-3: 0.25 c̄)
  wing_setting: 0 deg      # α_кр: the data's α is measured from the fuselage reference line

engine:
  thrust_max: 174000 lbf   # 4 × Pratt & Whitney JT9D-3A at 43,500 lbf sea-level static (the 747-100's
                           # original engines; public rating, not in CR-2144; docs/aircraft-b747.md)
  thrust_angle: -2.5 deg   # φp: thrust line 2.5° to the FRL (Etkin & Reid, Dynamics of Flight, App. E);
                           # read as pitched nose-down (thrust along the flow at cruise α ≈ 2.4°), unverified

main_gear:                 # one main-gear contact point, body axes (mirrored to the left). Not in CR-2144:
  x: -7 ft                 # approximate, from D. J. Allerton's 747-400 undercarriage model (Cranfield
  y: -17 ft                # flight-simulation code), see docs/aircraft-b747.md
  z: 12 ft

validity:                  # where the linear data are trusted (docs/aircraft-b747.md): condition 2 is 1.4 Vs,
  alpha_min: -5 deg        # so Vs ≈ 61 m/s in flaps 20; α beyond 15° is near the linear-lift stall
  alpha_max: 15 deg
  beta_max: 15 deg
  airspeed_min: 55 m/s
  airspeed_max: 130 m/s
  mass_min: 371800 lb      # loadings a scenario's `loading:` may give (docs/aircraft-b747.md "Loading limits"):
  mass_max: 564032 lb      # the 747-100's operating empty weight … the data's weight (its maximum landing weight)
  cg_min: 15               # % MAC: ±10 about the data's reference 25 (the flight manual's envelope not public)
  cg_max: 35

configurations:
  approach_flaps20:        # CR-2144 condition 2: power approach, flaps 20, gear up; SL, M 0.25, α 5.7°,
    flaps: 20 deg          # CL 1.11, CD 0.102 (Table IX-2; Caughey Tables 5.3, 5.4)
    gear_down: false
    stabilizer: -2.1 deg   # CR-2144 Table IX-2 header: trim stabilizer setting
    source: CR-2144 Table IX-2 (condition 2)
    coefficients:
      cy0: 0.542943        # 1.11 − 5.70·0.0994838
      cy_alpha: 5.70       # CLα
      cy_elevator: 0.338   # CLδe
      cy_pitch_rate: 2.70  # CLq/2, CLq = 5.40
      cy_alpha_dot: 3.35   # CLα̇/2, CLα̇ = +6.7 (Caughey's sign; CR-2144 prints −6.7, see docs)
      cx0: 0.0377368       # 0.102 − B·1.11²
      cx_b: 0.0521574      # B = 0.66/(2·1.11·5.70), CDα = 0.66
      cz_beta: -0.96       # CYβ
      cz_rudder: 0.175     # CYδr
      mx_aileron: 0.0461   # Clδa (positive δэ: right wing down)
      mx_beta: -0.221      # Clβ
      mx_rudder: 0.007     # Clδr
      mx_roll_rate: -0.45  # Clp
      mx_yaw_rate: -0.101  # −Clr, Clr = 0.101
      my_beta: -0.150      # −Cnβ, Cnβ = 0.150
      my_rudder: 0.109     # −Cnδr, Cnδr = −0.109
      my_aileron: -0.0064  # −Cnδa, Cnδa = 0.0064
      my_roll_rate: 0.121  # −Cnp, Cnp = −0.121
      my_yaw_rate: -0.30   # Cnr
      mz0: 0.125350        # 1.26·0.0994838
      mz_alpha: -1.26      # Cmα
      mz_elevator: -1.34   # Cmδe
      mz_pitch_rate: -10.4 # Cmq/2, Cmq = −20.8
      mz_alpha_dot: -1.6   # Cmα̇/2, Cmα̇ = −3.2

  landing_flaps30:         # CR-2144 condition 1: landing, flaps 30, gear down; SL, M 0.198 (221 ft/s),
    flaps: 30 deg          # α 8.5°, CL 1.76, CD 0.263 (Table IX-1)
    gear_down: true
    source: CR-2144 Table IX-1 (condition 1)
    coefficients:
      cy0: 0.918838        # 1.76 − 5.67·0.148353
      cy_alpha: 5.67       # CLα
      cy_elevator: 0.356   # CLδe (0.356 read at high resolution; other transcriptions give 0.36, 0.396)
      cy_pitch_rate: 2.825 # CLq/2, CLq = 5.65
      cy_alpha_dot: 3.35   # CLα̇/2, CLα̇ = +6.7 (Caughey's sign correction of condition 2 applied alike)
      cx0: 0.0876208       # 0.263 − B·1.76²
      cx_b: 0.0566178      # B = 1.13/(2·1.76·5.67), CDα = 1.13
      cz_beta: -1.08       # CYβ
      cz_rudder: 0.179     # CYδr
      mx_aileron: 0.053    # Clδa
      mx_beta: -0.281      # Clβ
      mx_rudder: 0.0       # Clδr
      mx_roll_rate: -0.502 # Clp
      mx_yaw_rate: -0.195  # −Clr, Clr = 0.195
      my_beta: -0.184      # −Cnβ
      my_rudder: 0.112     # −Cnδr, Cnδr = −0.112
      my_aileron: -0.0083  # −Cnδa
      my_roll_rate: 0.222  # −Cnp, Cnp = −0.222
      my_yaw_rate: -0.36   # Cnr
      mz0: 0.215112        # 1.45·0.148353
      mz_alpha: -1.45      # Cmα
      mz_elevator: -1.40   # Cmδe
      mz_pitch_rate: -10.7 # Cmq/2, Cmq = −21.4
      mz_alpha_dot: -1.65  # Cmα̇/2, Cmα̇ = −3.3
