# Worlds written on 2026-12-19, before a corridor-aware recovery rule was
# built or tried (no rule or library has met them): friction, masses and
# servo changes of sizes no other file uses, a base module limp on another
# leg, a middle module locked at an angle, a tip module weak, a base module
# weak under pose noise, another whole leg and another pair of legs limp,
# pose noise with heading noise, and samples of a seed no other worlds file
# uses.  To be run on the held-out random curve 11, the held-out sine and
# the U-turn, with today's recovery rule and with the corridor-aware one.
worlds:
  - name: friction_0.55_servo_gain_plus_25pc
    scenario: {robot: {friction: 0.55, servo_kp: 125.0, servo_kd: 1.25}}
  - name: masses_plus_15pc_servo_speed_minus_20pc
    scenario: {robot: {body_mass: 1.15, module_mass: 0.1725, servo_speed: 4.16}}
  - name: leg4_base_limp
    scenario: {faults: [{leg: 4, module: 0, mode: limp}]}
  - name: leg2_middle_locked_at_0.5rad
    scenario: {faults: [{leg: 2, module: 2, mode: locked, angle: 0.5}]}
  - name: leg3_tip_weak
    scenario: {faults: [{leg: 3, module: 5, mode: weak, effort_scale: 0.3}]}
  - name: pose_noise_3mm_leg0_base_weak
    scenario: {faults: [{leg: 0, module: 0, mode: weak, effort_scale: 0.5}], sensing: {pose_noise_mm: 3.0, seed: 111}}
  - name: leg2_limp
    scenario: {faults: [{leg: 2, module: all, mode: limp}]}
  - name: legs_4_and_0_limp
    scenario: {faults: [{leg: 4, module: all, mode: limp}, {leg: 0, module: all, mode: limp}]}
  - name: pose_noise_4mm_heading_noise_1.5deg
    scenario: {sensing: {pose_noise_mm: 4.0, heading_noise_deg: 1.5, seed: 113}}
  - name: friction_0.9_masses_minus_15pc
    scenario: {robot: {friction: 0.9, body_mass: 0.85, module_mass: 0.1275}}
samples:
  count: 3
  seed: 6161
  friction: [0.4, 1.2]
  mass_scale: [0.7, 1.3]
  servo_gain_scale: [0.6, 1.4]
  servo_speed_scale: [0.6, 1.4]
  effort_scale: [0.6, 1.4]
  pose_noise_mm: [0.0, 5.0]
  fault_probability: 0.5
