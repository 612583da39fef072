# Written on 2026-12-22, before the trial-and-error rule on the map of
# moves existed (the eight earlier held-out files are spent): one thing
# wrong at a time (physics, sensing, one broken module, one leg limp) and
# several at once (two legs limp, adjacent and not; a fault in perturbed
# physics, with noise), in values no other worlds file uses, beside the
# nominal robot (its steps are the limp leg's reference).  To be run with
# studies/robustness.py on its five paths, on the robot of --profile
# leg_bumpers.
worlds:
  - name: nominal
  - name: friction_0.35
    scenario: {robot: {friction: 0.35}}
  - name: servo_gain_minus_15pc
    scenario: {robot: {servo_kp: 85.0, servo_kd: 0.85}}
  - name: masses_plus_20pc
    scenario: {robot: {body_mass: 1.2, module_mass: 0.18}}
  - name: pose_noise_4mm_heading_noise_2deg
    scenario: {sensing: {pose_noise_mm: 4.0, heading_noise_deg: 2.0, seed: 41}}
  - name: leg2_limp
    scenario: {faults: [{leg: 2, module: all, mode: limp}]}
  - name: leg4_base_weak
    scenario: {faults: [{leg: 4, module: 0, mode: weak, effort_scale: 0.3}]}
  - name: leg0_base_limp
    scenario: {faults: [{leg: 0, module: 0, mode: limp}]}
  - name: leg3_tip_locked_at_-0.3rad
    scenario: {faults: [{leg: 3, module: 5, mode: locked, angle: -0.3}]}
  - name: leg1_middle_weak
    scenario: {faults: [{leg: 1, module: 3, mode: weak, effort_scale: 0.25}]}
  - name: legs_0_and_1_limp
    scenario: {faults: [{leg: 0, module: all, mode: limp}, {leg: 1, module: all, mode: limp}]}
  - name: legs_2_and_4_limp
    scenario: {faults: [{leg: 2, module: all, mode: limp}, {leg: 4, module: all, mode: limp}]}
  - name: friction_0.5_pose_noise_3mm-leg3_base_limp
    scenario: {robot: {friction: 0.5}, sensing: {pose_noise_mm: 3.0, heading_noise_deg: 1.0, seed: 43}, faults: [{leg: 3, module: 0, mode: limp}]}
  - name: masses_minus_20pc_servo_speed_minus_20pc-leg1_base_locked
    scenario: {robot: {body_mass: 0.8, module_mass: 0.12, servo_speed: 4.16}, faults: [{leg: 1, module: 0, mode: locked}]}
