# Parameters of exoter_mode_selector (ros2 run exoter_mode_selector exoter_mode_selector
# --ros-args --params-file config/exoter_mode_selector.yaml). All are read once at start-up.
# /**/: the node in any namespace (a plain name matches the root namespace only)
/**/exoter_mode_selector:
  ros__parameters:
    table_file: ""              # BLM table; "" = <config_dir>/blm_table.yaml
    config_dir: ""              # "" = default config folder (blm_table.yaml, switch_costs.yaml)
    initial_mode: normal_driving  # commanded at start: normal_driving | wheel_walking
    rule: expected_saving       # expected_saving: switch when the saving over horizon_m pays
                                # for the measured switch; paper_eq23: by the hysteresis
    horizon_m: 1.0              # m the ground just measured is expected to last (expected_saving)
    switch_costs_file: ""       # measured switch costs; "" = <config_dir>/switch_costs.yaml
    hysteresis: 0.2             # paper_eq23: the other mode must be cheaper by this fraction
    confirm_s: 0.5              # s the switch condition must hold (and >= 2 estimates)
    min_dwell_s: 8.0            # s after a switch before the next one
    stale_after_s: 2.0          # s without a valid WW step estimate: request an accelerated step
    request_interval_s: 1.0     # s between two accelerated-step requests at least (one outstanding)
    progress_window_s: 15.0     # s of odometry over which a mode must make progress
    veto_distance_m: 0.3        # m the rover must move before a vetoed mode is allowed again
    max_sigma_std: 0.15         # an estimate with a larger 1-sigma slip uncertainty is not used
    confidence_sigmas: 1.0      # a preference must hold at the estimate +- this many sigmas
    single_estimate_sigmas: 0.0 # > 0: one estimate holding at +- this many sigmas confirms alone
    hold_report_interval_s: 1.0 # s between two "holding: no usable estimate" decisions
    tick_rate_hz: 2.0           # timer on the node clock (sim time with use_sim_time), Hz
    lockstep: false             # true: each tick from exoter_slip_estimator/tick, answered on ~/command (exoter run sets it)
    sensor_qos: reliable        # reliable | best_effort: /visual_odometry as a driver's SensorDataQoS
