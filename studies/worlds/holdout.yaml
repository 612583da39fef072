# Worlds written on 2026-12-17, before the recovery rule's corridor was
# tried, and not run until it was settled on the study's and the unseen
# worlds: other frictions with other masses, slower servos, a locked
# module away from HOME, a middle and a tip module, another leg and
# another pair of legs, touch readings lost with noisy poses, and samples
# of a seed no other worlds file uses.  Run on the held-out figure-eight
# and random curve and on the 135-degree corner.
worlds:
  - name: friction_0.6_masses_plus_20pc
    scenario: {robot: {friction: 0.6, body_mass: 1.2, module_mass: 0.18}}
  - name: friction_1.0_masses_minus_25pc
    scenario: {robot: {friction: 1.0, body_mass: 0.75, module_mass: 0.1125}}
  - name: servo_speed_minus_25pc
    scenario: {robot: {servo_speed: 3.9}}
  - name: leg1_base_locked_at_0.3rad
    scenario: {faults: [{leg: 1, module: 0, mode: locked, angle: 0.3}]}
  - name: leg2_middle_limp
    scenario: {faults: [{leg: 2, module: 3, mode: limp}]}
  - name: leg0_tip_weak
    scenario: {faults: [{leg: 0, module: 5, mode: weak, effort_scale: 0.4}]}
  - name: leg1_limp
    scenario: {faults: [{leg: 1, module: all, mode: limp}]}
  - name: legs_0_and_2_limp
    scenario: {faults: [{leg: 0, module: all, mode: limp}, {leg: 2, module: all, mode: limp}]}
  - name: pose_noise_4mm_touch_dropout_0.1
    scenario: {sensing: {pose_noise_mm: 4.0, heading_noise_deg: 2.0, touch_dropout: 0.1, seed: 31}}
samples:
  count: 3
  seed: 3131
  friction: [0.4, 1.2]
  mass_scale: [0.7, 1.3]
  servo_gain_scale: [0.6, 1.4]
  servo_speed_scale: [0.6, 1.4]
  effort_scale: [0.6, 1.4]
  pose_noise_mm: [0.0, 5.0]
  fault_probability: 0.5
