# Worlds written after the leg bumpers were added, to check them on cases
# nothing was chosen on: other sizes of the perturbations that caught legs
# (lower friction, lighter robots, both at once), other broken modules, and
# samples of another seed (4242 was the robust library's: its samples drew
# the same frictions, masses and servos, so it was replaced by 6151).
worlds:
  - name: friction_0.3
    scenario: {robot: {friction: 0.3}}
  - name: friction_0.5
    scenario: {robot: {friction: 0.5}}
  - name: masses_minus_40pc
    scenario: {robot: {body_mass: 0.6, module_mass: 0.09}}
  - name: friction_0.5_masses_minus_20pc
    scenario: {robot: {friction: 0.5, body_mass: 0.8, module_mass: 0.12}}
  - name: servo_speed_plus_40pc
    scenario: {robot: {servo_speed: 7.28}}
  - name: leg0_middle_limp
    scenario: {faults: [{leg: 0, module: 3, mode: limp}]}
  - name: leg4_base_weak
    scenario: {faults: [{leg: 4, module: 0, mode: weak, effort_scale: 0.4}]}
  - name: leg2_limp
    scenario: {faults: [{leg: 2, module: all, mode: limp}]}
samples:
  count: 4
  seed: 6151
  friction: [0.4, 1.2]
  mass_scale: [0.7, 1.3]
  servo_gain_scale: [0.6, 1.4]
  servo_speed_scale: [0.6, 1.4]
  effort_scale: [0.6, 1.4]
  pose_noise_mm: [0.0, 5.0]
  fault_probability: 0.5
