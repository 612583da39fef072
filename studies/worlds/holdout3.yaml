# Worlds written on 2026-12-17, before a diagnosis that the measured moves
# must confirm was tried (studies/results/robustness/tuning/README.md); that
# trial lost on the unseen and holdout2 worlds, so these were run once with
# the default controller (studies/results/robustness/holdout3/): friction
# and servo changes of sizes no other file uses, a base module limp and one
# weak, a middle and a tip module locked, another whole leg and another pair
# of neighbouring legs limp, noisy poses and headings, and samples of a seed
# no other worlds file uses.  Run on the circle, the 30-degree line and the
# U-turn.
worlds:
  - name: friction_0.5_servo_speed_plus_30pc
    scenario: {robot: {friction: 0.5, servo_speed: 6.76}}
  - name: masses_minus_15pc_servo_effort_minus_25pc
    scenario: {robot: {body_mass: 0.85, module_mass: 0.1275, effort_limit: 2.25}}
  - name: leg4_base_limp
    scenario: {faults: [{leg: 4, module: 0, mode: limp}]}
  - name: leg1_base_weak
    scenario: {faults: [{leg: 1, module: 0, mode: weak, effort_scale: 0.3}]}
  - name: leg0_middle_locked
    scenario: {faults: [{leg: 0, module: 2, mode: locked}]}
  - name: leg2_tip_locked_at_0.5rad
    scenario: {faults: [{leg: 2, module: 5, mode: locked, angle: 0.5}]}
  - name: leg4_limp
    scenario: {faults: [{leg: 4, module: all, mode: limp}]}
  - name: legs_1_and_2_limp
    scenario: {faults: [{leg: 1, module: all, mode: limp}, {leg: 2, module: all, mode: limp}]}
  - name: pose_noise_3.5mm_heading_noise_1.5deg
    scenario: {sensing: {pose_noise_mm: 3.5, heading_noise_deg: 1.5, seed: 59}}
samples:
  count: 3
  seed: 5557
  friction: [0.4, 1.2]
  mass_scale: [0.7, 1.3]
  servo_gain_scale: [0.6, 1.4]
  servo_speed_scale: [0.6, 1.4]
  effort_scale: [0.6, 1.4]
  pose_noise_mm: [0.0, 5.0]
  fault_probability: 0.5
