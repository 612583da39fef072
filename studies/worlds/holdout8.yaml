# Worlds written on 2026-12-20, before the half steps (docs/results.md,
# "Half steps") were tried on any world (no rule or library has met
# them): friction, masses and servo changes of sizes no other file uses,
# a base module locked on leg 3, a middle module weak, a tip module limp,
# a base module limp under pose noise, leg 1 limp, legs 1 and 3 limp,
# pose noise alone, and samples of a seed no other worlds file uses.  To
# be run on the held-out figure-eight, square and 30° line, with today's
# library and with the half steps beside it.  The half steps changed
# nothing on the unseen worlds and were dropped before this file was run
# (studies/results/robustness/tuning/README.md), so it was run once, with
# today's library alone.
worlds:
  - name: friction_0.65_masses_plus_25pc
    scenario: {robot: {friction: 0.65, body_mass: 1.25, module_mass: 0.1875}}
  - name: friction_1.15_servo_gain_minus_30pc
    scenario: {robot: {friction: 1.15, servo_kp: 70.0, servo_kd: 0.7}}
  - name: leg3_base_locked
    scenario: {faults: [{leg: 3, module: 0, mode: locked}]}
  - name: leg0_middle_weak
    scenario: {faults: [{leg: 0, module: 3, mode: weak, effort_scale: 0.4}]}
  - name: leg4_tip_limp
    scenario: {faults: [{leg: 4, module: 5, mode: limp}]}
  - name: pose_noise_2.5mm_leg2_base_limp
    scenario: {faults: [{leg: 2, module: 0, mode: limp}], sensing: {pose_noise_mm: 2.5, seed: 127}}
  - name: leg1_limp
    scenario: {faults: [{leg: 1, module: all, mode: limp}]}
  - name: legs_1_and_3_limp
    scenario: {faults: [{leg: 1, module: all, mode: limp}, {leg: 3, module: all, mode: limp}]}
  - name: pose_noise_3.5mm
    scenario: {sensing: {pose_noise_mm: 3.5, seed: 131}}
  - name: servo_speed_plus_30pc_effort_minus_25pc
    scenario: {robot: {servo_speed: 6.76, effort_limit: 2.25}}
samples:
  count: 3
  seed: 8181
  friction: [0.4, 1.2]
  mass_scale: [0.7, 1.3]
  servo_gain_scale: [0.6, 1.4]
  servo_speed_scale: [0.6, 1.4]
  effort_scale: [0.6, 1.4]
  pose_noise_mm: [0.0, 5.0]
  fault_probability: 0.5
