# Worlds written on 2026-12-17, before the diagnosis learned which module
# timeouts the intact robot shows, and not run until it was settled on the
# study's and the unseen worlds: friction and servo changes of sizes no
# other file uses, a base, a middle and a tip module broken in each mode,
# a whole leg and two neighbouring legs limp, heading noise, and samples of
# a seed no other worlds file uses.  Run on the held-out sine and square
# and on the 135-degree corner.
worlds:
  - name: friction_0.7_servo_gain_minus_20pc
    scenario: {robot: {friction: 0.7, servo_kp: 80.0, servo_kd: 0.8}}
  - name: servo_effort_minus_20pc_masses_plus_10pc
    scenario: {robot: {effort_limit: 2.4, body_mass: 1.1, module_mass: 0.165}}
  - name: leg2_base_limp
    scenario: {faults: [{leg: 2, module: 0, mode: limp}]}
  - name: leg0_base_weak
    scenario: {faults: [{leg: 0, module: 0, mode: weak, effort_scale: 0.4}]}
  - name: leg3_base_locked
    scenario: {faults: [{leg: 3, module: 0, mode: locked}]}
  - name: leg4_middle_locked_at_-0.4rad
    scenario: {faults: [{leg: 4, module: 2, mode: locked, angle: -0.4}]}
  - name: leg3_tip_limp
    scenario: {faults: [{leg: 3, module: 5, mode: limp}]}
  - name: leg2_limp
    scenario: {faults: [{leg: 2, module: all, mode: limp}]}
  - name: legs_3_and_4_limp
    scenario: {faults: [{leg: 3, module: all, mode: limp}, {leg: 4, module: all, mode: limp}]}
  - name: heading_noise_3deg_pose_noise_2mm
    scenario: {sensing: {pose_noise_mm: 2.0, heading_noise_deg: 3.0, seed: 47}}
samples:
  count: 2
  seed: 8803
  friction: [0.4, 1.2]
  mass_scale: [0.7, 1.3]
  servo_gain_scale: [0.6, 1.4]
  servo_speed_scale: [0.6, 1.4]
  effort_scale: [0.6, 1.4]
  pose_noise_mm: [0.0, 5.0]
  fault_probability: 0.5
