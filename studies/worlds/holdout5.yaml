# Worlds written on 2026-12-19, after the pose filter was run on the
# study's, the unseen and the four held-out files, and before a change to it
# was built (learning how far the moves stray beyond its model; on the
# study's noisy worlds it changed nothing, so it was dropped and these test
# the filter as it was): mostly noisy worlds (pose noise 2-5 mm,
# alone, with heading noise, with a broken module, with other physics),
# some damage without noise, and samples of a seed no other worlds file
# uses.  To be run on the held-out sine, figure-eight and 135-degree corner.
worlds:
  - name: pose_noise_5mm_heading_noise_1deg
    scenario: {sensing: {pose_noise_mm: 5.0, heading_noise_deg: 1.0, seed: 91}}
  - name: pose_noise_2.5mm
    scenario: {sensing: {pose_noise_mm: 2.5, seed: 93}}
  - name: pose_noise_4mm_leg1_base_limp
    scenario: {faults: [{leg: 1, module: 0, mode: limp}], sensing: {pose_noise_mm: 4.0, seed: 95}}
  - name: pose_noise_3.5mm_leg3_middle_locked
    scenario: {faults: [{leg: 3, module: 2, mode: locked}], sensing: {pose_noise_mm: 3.5, seed: 97}}
  - name: pose_noise_4mm_friction_1.1_servo_speed_minus_25pc
    scenario: {robot: {friction: 1.1, servo_speed: 3.9}, sensing: {pose_noise_mm: 4.0, seed: 99}}
  - name: pose_noise_3mm_masses_minus_25pc
    scenario: {robot: {body_mass: 0.75, module_mass: 0.1125}, sensing: {pose_noise_mm: 3.0, seed: 101}}
  - name: pose_noise_4.5mm_leg4_limp
    scenario: {faults: [{leg: 4, module: all, mode: limp}], sensing: {pose_noise_mm: 4.5, seed: 103}}
  - name: leg2_base_weak
    scenario: {faults: [{leg: 2, module: 0, mode: weak, effort_scale: 0.5}]}
  - name: leg1_middle_limp
    scenario: {faults: [{leg: 1, module: 3, mode: limp}]}
  - name: servo_gain_plus_30pc_friction_0.6
    scenario: {robot: {servo_kp: 130.0, servo_kd: 1.3, friction: 0.6}}
samples:
  count: 3
  seed: 4441
  friction: [0.4, 1.2]
  mass_scale: [0.7, 1.3]
  servo_gain_scale: [0.6, 1.4]
  servo_speed_scale: [0.6, 1.4]
  effort_scale: [0.6, 1.4]
  pose_noise_mm: [2.0, 5.0]
  fault_probability: 0.5
