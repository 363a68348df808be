# ExoTeR rover model. Sources: Tables 1-2 of the paper ("Choosing the Best
# Locomotion Mode in Reconfigurable Rovers"), ../shared/DESIGN.md section 4.
# Frames: REP-103 (x forward, y left, z up), SI units.
rover:
  wheel_radius_m: 0.07            # Table 1, r
  wheel_width_m: 0.06             # ExoTeR wheel tread width (public description); used by the soil model
  leg_length_m: 0.125             # Table 1, l (walking joint to wheel axle)
  gravity_mps2: 9.8               # Table 1, g
  wheel_mass_kg: 0.484            # Table 1, m_w (each of 6)
  body_mass_kg: 11.4              # Table 1, m_b: body + bogies + legs, split below
  wheel_inertia_kgm2: 9.8e-4      # Table 1, J_w (about the axle)
  # Split of m_b over the rigid parts (sums to body_mass_kg; checked on load).
  mass_split_kg:
    chassis: 8.7
    bogie: 0.5          # each of the 3 bogies
    leg: 0.2            # each of the 6 legs (walking-joint link + steering link)
  chassis_size_m: [0.50, 0.30, 0.12]     # box used for the chassis inertia
  # Geometry (DESIGN.md section 4, from a public ExoTeR kinematic description).
  geometry:
    wheel_x_m: [0.265, 0.0, -0.265]      # front, middle, rear wheel pairs
    wheel_y_m: 0.31                      # |y| of the wheels
    side_bogie_pivot_x_m: 0.1325         # left/right bogies pivot about y here
    side_bogie_pivot_y_m: 0.223
    side_bogie_leg_offset_m: 0.1325      # front and middle legs at +-this from the pivot
    rear_bogie_pivot_x_m: -0.265         # transverse rear bogie pivots about x here
    rear_bogie_leg_y_m: 0.239
    pivot_above_walking_joint_m: 0.05    # bogie pivots (and base_link) sit this far above the walking-joint axes
    steering_below_walking_m: 0.03       # steering joint below the walking joint (front and rear legs)
  # The paper says 6 steering joints (6x6x6); the public kinematic description has
  # none on the middle legs. Which legs steer:
  steering_legs: [fl, fr, ml, mr, rl, rr]
  # Passive suspension joints: small viscous damping (Nm s/rad), not in the paper.
  bogie_damping_nms: 0.5
  bogie_limit_rad: 0.35
  walking_limit_rad: 0.6
  steering_limit_rad: 1.0

# Table 2: Maxon A-max 22, part 110160, on every joint. Joint torque limits:
# tau_max = k * I_max * G * e. The paper gives no current limit. I_max is the drive
# electronics' peak-current limit, set (assumption, stated here, not fitted) to
# peak_current_factor x the motor's maximum continuous current, as maxon's servo
# controllers are commonly configured for short peaks; the continuous current is
# the A-max 22 catalogue value for the 10.9 mNm/A winding (as recalled: verify
# against the data sheet of part 110160). Walking joint: 12.8 N m, wheel: 5.6 N m.
motors:
  max_continuous_current_a: 0.63    # maxon A-max 22 (110160) max. continuous current
  peak_current_factor: 2.0          # drive current limit = this x max continuous current
  rotor_inertia_kgm2: 4.36e-7       # Table 2, J_m = 4.36 g cm^2
  torque_constant_nm_per_a: 0.0109  # Table 2, k = 10.9 mNm/A
  wheel:
    gear_ratio: 675.545             # Table 2, G_w
    efficiency: 0.6                 # Table 2, e_w
  walking:
    gear_ratio: 1900.0              # Table 2, G_b
    efficiency: 0.49                # Table 2, e_b
  steering:                         # paper gives no steering drive data: assumed = walking drive
    gear_ratio: 1900.0
    efficiency: 0.49
  # Velocity controller of each joint drive (rotor-speed PI, joint side).
  # Bandwidth chosen, not fitted: gains are bandwidth * reflected inertia.
  velocity_loop_bandwidth_radps: 40.0
  velocity_loop_integral_ratio: 0.25   # Ki = Kp * bandwidth * ratio
  gear_max_torque_factor: 20.0         # the gear is rigid up to this multiple of tau_max
  # The joint drive model (exoter_core/world/drives.py, audited in issue 13, docs/RESULTS.md
  # section 11): physical = the rotor on the motor side of the gear (no efficiency in its
  # current), Coulomb gear friction (driving costs tau / e, back-driven e_back tau);
  # paper_eq8 = the paper's Eq. 8 literally (J_m at the joint, I = |tau| / (G e k));
  # lossless_gear = the model before issue 13, for comparison. Each drive may set
  # backdrive_efficiency (e_back; default = its efficiency, see drives.py; <= 0: self-locking).
  drive_model: physical
