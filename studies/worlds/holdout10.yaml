# Written on 2026-12-22, before any rule after the trial rule exists (the
# nine earlier held-out files are spent): mostly one thing wrong at a time
# (physics, sensing, one broken module, one leg limp), which the 95% target
# is about, and several at once (two legs limp, adjacent and not; a fault
# in perturbed physics, with noise), in values no other worlds file uses,
# beside the nominal robot (its steps are the limp leg's reference).  To be
# run once, with studies/robustness.py on its five paths, on the robot of
# --profile leg_bumpers, to judge the next controller.
worlds:
  - name: nominal
  - name: friction_0.42
    scenario: {robot: {friction: 0.42}}
  - name: friction_1.3
    scenario: {robot: {friction: 1.3}}
  - name: servo_gain_plus_10pc
    scenario: {robot: {servo_kp: 110.0, servo_kd: 1.1}}
  - name: masses_plus_12pc_servo_speed_minus_12pc
    scenario: {robot: {body_mass: 1.12, module_mass: 0.168, servo_speed: 4.58}}
  - name: pose_noise_2.5mm
    scenario: {sensing: {pose_noise_mm: 2.5, seed: 51}}
  - name: heading_noise_3deg
    scenario: {sensing: {heading_noise_deg: 3.0, seed: 53}}
  - name: leg1_base_limp
    scenario: {faults: [{leg: 1, module: 0, mode: limp}]}
  - name: leg4_module2_locked_at_0.4rad
    scenario: {faults: [{leg: 4, module: 2, mode: locked, angle: 0.4}]}
  - name: leg2_module1_weak
    scenario: {faults: [{leg: 2, module: 1, mode: weak, effort_scale: 0.35}]}
  - name: leg0_tip_limp
    scenario: {faults: [{leg: 0, module: 5, mode: limp}]}
  - name: leg3_module3_locked
    scenario: {faults: [{leg: 3, module: 3, mode: locked}]}
  - name: leg1_limp
    scenario: {faults: [{leg: 1, module: all, mode: limp}]}
  - name: legs_1_and_2_limp
    scenario: {faults: [{leg: 1, module: all, mode: limp}, {leg: 2, module: all, mode: limp}]}
  - name: legs_0_and_3_limp
    scenario: {faults: [{leg: 0, module: all, mode: limp}, {leg: 3, module: all, mode: limp}]}
  - name: friction_0.6_pose_noise_2mm-leg2_base_weak
    scenario: {robot: {friction: 0.6}, sensing: {pose_noise_mm: 2.0, heading_noise_deg: 1.5, seed: 57}, faults: [{leg: 2, module: 0, mode: weak, effort_scale: 0.3}]}
  - name: masses_plus_15pc_servo_gain_minus_10pc-leg4_base_limp
    scenario: {robot: {body_mass: 1.15, module_mass: 0.1725, servo_kp: 90.0, servo_kd: 0.9}, faults: [{leg: 4, module: 0, mode: limp}]}
