# Measured mode-switch costs, written by `exoter campaign switches`; do not edit by hand.
# charge_as, time_s: beyond the target mode's steady cost over the same distance
# (exoter_core/evaluation/switch_campaign.py).
provenance:
  date: '2026-12-22'
  commit: cb1b45d
  command: exoter campaign switches
  protocol:
    terrains:
    - 1
    - 2
    - 3
    - 4
    - 5
    - 6
    slope_deg: 0.0
    reps: 3
    switch_at_s: 8.0
    window_s: 10.0
    drive_model: physical
costs:
- terrain: 1
  from: normal_driving
  to: wheel_walking
  charge_as: -1.0854512832640637
  time_s: 0.042312653628139664
  transition_s: 0.7400000000000002
  reps: 3
- terrain: 1
  from: wheel_walking
  to: normal_driving
  charge_as: 2.1102998482808224
  time_s: -0.026154572561676304
  transition_s: 0.9800000000000004
  reps: 3
- terrain: 2
  from: normal_driving
  to: wheel_walking
  charge_as: -1.0170281450048104
  time_s: 0.05869923875658145
  transition_s: 0.7400000000000002
  reps: 3
- terrain: 2
  from: wheel_walking
  to: normal_driving
  charge_as: 1.8428976656582243
  time_s: -0.041175744545570936
  transition_s: 0.9800000000000004
  reps: 3
- terrain: 3
  from: normal_driving
  to: wheel_walking
  charge_as: -0.8340323650633531
  time_s: 0.10371052740495124
  transition_s: 0.7400000000000002
  reps: 3
- terrain: 3
  from: wheel_walking
  to: normal_driving
  charge_as: 1.5627057151050394
  time_s: -0.07837126533490135
  transition_s: 0.9800000000000004
  reps: 3
- terrain: 4
  from: normal_driving
  to: wheel_walking
  charge_as: -0.38207615376237786
  time_s: 0.19844095159942535
  transition_s: 0.7400000000000002
  reps: 3
- terrain: 4
  from: wheel_walking
  to: normal_driving
  charge_as: 1.066705593471512
  time_s: -0.19975028657606822
  transition_s: 0.9800000000000004
  reps: 3
- terrain: 5
  from: normal_driving
  to: wheel_walking
  charge_as: -0.16199941756170824
  time_s: 0.25923079544880717
  transition_s: 0.7400000000000002
  reps: 3
- terrain: 5
  from: wheel_walking
  to: normal_driving
  charge_as: 0.6968087644925163
  time_s: -0.4759073277664522
  transition_s: 0.9800000000000004
  reps: 3
- terrain: 6
  from: normal_driving
  to: wheel_walking
  charge_as: -0.03877225275953459
  time_s: 0.3065179226373669
  transition_s: 0.7400000000000002
  reps: 3
- terrain: 6
  from: wheel_walking
  to: normal_driving
  charge_as: -3.565088703613057
  time_s: -6.398619022769506
  transition_s: 0.9800000000000004
  reps: 3
