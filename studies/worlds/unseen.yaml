# Worlds written on 2026-12-17, before the base-module damage maps were
# run and looked at, to check them (and what the fresh worlds had seen
# too often to count as untuned any more): other sizes of weak servos,
# other legs' base modules limp, weak and locked, a tip and a middle
# module, another whole leg, friction with noise, and samples of a seed
# no other worlds file uses.  Run on the held-out paths (studies/paths/heldout/).
worlds:
  - name: servo_effort_minus_30pc
    scenario: {robot: {effort_limit: 2.1}}
  - name: leg0_base_limp
    scenario: {faults: [{leg: 0, module: 0, mode: limp}]}
  - name: leg3_base_weak
    scenario: {faults: [{leg: 3, module: 0, mode: weak, effort_scale: 0.5}]}
  - name: leg4_base_locked
    scenario: {faults: [{leg: 4, module: 0, mode: locked}]}
  - name: leg1_tip_limp
    scenario: {faults: [{leg: 1, module: 5, mode: limp}]}
  - name: leg2_middle_weak
    scenario: {faults: [{leg: 2, module: 2, mode: weak, effort_scale: 0.3}]}
  - name: leg4_limp
    scenario: {faults: [{leg: 4, module: all, mode: limp}]}
  - name: friction_0.45_pose_noise_3mm
    scenario: {robot: {friction: 0.45}, sensing: {pose_noise_mm: 3.0, heading_noise_deg: 1.0, seed: 23}}
  - name: servo_gain_minus_30pc
    scenario: {robot: {servo_kp: 70.0, servo_kd: 0.7}}
samples:
  count: 3
  seed: 7719
  friction: [0.4, 1.2]
  mass_scale: [0.7, 1.3]
  servo_gain_scale: [0.6, 1.4]
  servo_speed_scale: [0.6, 1.4]
  effort_scale: [0.6, 1.4]
  pose_noise_mm: [0.0, 5.0]
  fault_probability: 0.5
