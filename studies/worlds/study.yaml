# The robustness study's worlds (studies/robustness.py): the nominal robot,
# its world and servos perturbed one at a time, noisy sensing, single
# broken modules at the base, middle and tip of a leg, a limp leg, two limp
# legs, and seeded samples of everything at once.  The robust library was
# chosen in other worlds (studies/worlds/robust_library.yaml), and no rule
# was tuned on these.
worlds:
  - name: nominal
  - name: friction_0.4
    scenario: {robot: {friction: 0.4}}
  - name: friction_1.2
    scenario: {robot: {friction: 1.2}}
  - name: masses_plus_30pc
    scenario: {robot: {body_mass: 1.3, module_mass: 0.195}}
  - name: masses_minus_30pc
    scenario: {robot: {body_mass: 0.7, module_mass: 0.105}}
  - name: servo_gain_minus_40pc
    scenario: {robot: {servo_kp: 60.0, servo_kd: 0.6}}
  - name: servo_gain_plus_40pc
    scenario: {robot: {servo_kp: 140.0, servo_kd: 1.4}}
  - name: servo_speed_minus_40pc
    scenario: {robot: {servo_speed: 3.12}}
  - name: servo_effort_minus_40pc
    scenario: {robot: {effort_limit: 1.8}}
  - name: pose_noise_5mm
    scenario: {sensing: {pose_noise_mm: 5.0, heading_noise_deg: 1.0, seed: 11}}
  - name: leg1_base_limp
    scenario: {faults: [{leg: 1, module: 0, mode: limp}]}
  - name: leg3_middle_locked
    scenario: {faults: [{leg: 3, module: 2, mode: locked}]}
  - name: leg4_tip_limp
    scenario: {faults: [{leg: 4, module: 5, mode: limp}]}
  - name: leg2_base_locked
    scenario: {faults: [{leg: 2, module: 0, mode: locked}]}
  - name: leg3_limp
    scenario: {faults: [{leg: 3, module: all, mode: limp}]}
  - name: legs_1_and_4_limp
    scenario: {faults: [{leg: 1, module: all, mode: limp}, {leg: 4, module: all, mode: limp}]}
samples:
  count: 4
  seed: 2027
  friction: [0.4, 1.2]
  mass_scale: [0.7, 1.3]
  servo_gain_scale: [0.6, 1.4]
  servo_speed_scale: [0.6, 1.4]
  effort_scale: [0.6, 1.4]
  pose_noise_mm: [0.0, 5.0]
  fault_probability: 0.5
