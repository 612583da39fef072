# Worlds written on 2026-12-19, before a pose filter for noisy sensing was
# built or tried (no rule or library has met them): friction and servo
# changes of sizes no other file uses, a base module limp and one locked at
# an angle, a middle module weak and a tip module limp, another whole leg
# and another pair of neighbouring legs limp, pose noise alone and with
# heading noise and lost touch readings, and samples of a seed no other
# worlds file uses.  To be run on the held-out square, random curve 11 and
# 30-degree line.
worlds:
  - name: friction_0.45_masses_plus_20pc
    scenario: {robot: {friction: 0.45, body_mass: 1.2, module_mass: 0.18}}
  - name: servo_gain_minus_30pc_servo_speed_minus_30pc
    scenario: {robot: {servo_kp: 70.0, servo_kd: 0.7, servo_speed: 3.64}}
  - name: leg3_base_limp
    scenario: {faults: [{leg: 3, module: 0, mode: limp}]}
  - name: leg0_base_locked_at_-0.4rad
    scenario: {faults: [{leg: 0, module: 0, mode: locked, angle: -0.4}]}
  - name: leg2_middle_weak
    scenario: {faults: [{leg: 2, module: 3, mode: weak, effort_scale: 0.4}]}
  - name: leg1_tip_limp
    scenario: {faults: [{leg: 1, module: 5, mode: limp}]}
  - name: leg0_limp
    scenario: {faults: [{leg: 0, module: all, mode: limp}]}
  - name: legs_2_and_3_limp
    scenario: {faults: [{leg: 2, module: all, mode: limp}, {leg: 3, module: all, mode: limp}]}
  - name: pose_noise_4.5mm
    scenario: {sensing: {pose_noise_mm: 4.5, seed: 71}}
  - name: pose_noise_3mm_heading_noise_2deg_touch_dropout_0.05
    scenario: {sensing: {pose_noise_mm: 3.0, heading_noise_deg: 2.0, touch_dropout: 0.05, seed: 73}}
samples:
  count: 3
  seed: 7771
  friction: [0.4, 1.2]
  mass_scale: [0.7, 1.3]
  servo_gain_scale: [0.6, 1.4]
  servo_speed_scale: [0.6, 1.4]
  effort_scale: [0.6, 1.4]
  pose_noise_mm: [0.0, 5.0]
  fault_probability: 0.5
