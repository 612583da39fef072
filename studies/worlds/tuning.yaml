# The worlds the recovery rule's settings were chosen in: perturbations like
# the study's but of other sizes, other legs and modules, other sample seeds.
# The study (studies/worlds/study.yaml) is run on worlds no setting saw.
worlds:
  - name: nominal
  - name: friction_0.55
    scenario: {robot: {friction: 0.55}}
  - name: masses_minus_20pc
    scenario: {robot: {body_mass: 0.8, module_mass: 0.12}}
  - name: servo_effort_minus_30pc
    scenario: {robot: {effort_limit: 2.1}}
  - name: servo_speed_minus_30pc
    scenario: {robot: {servo_speed: 3.64}}
  - name: pose_noise_3mm
    scenario: {sensing: {pose_noise_mm: 3.0, heading_noise_deg: 1.5, seed: 5}}
  - name: leg0_limp
    scenario: {faults: [{leg: 0, module: all, mode: limp}]}
  - name: leg2_middle_limp
    scenario: {faults: [{leg: 2, module: 3, mode: limp}]}
  - name: leg1_tip_locked
    scenario: {faults: [{leg: 1, module: 5, mode: locked}]}
samples:
  count: 4
  seed: 99
  friction: [0.45, 1.1]
  mass_scale: [0.75, 1.25]
  servo_gain_scale: [0.65, 1.35]
  servo_speed_scale: [0.65, 1.35]
  effort_scale: [0.65, 1.35]
  pose_noise_mm: [0.0, 4.0]
  fault_probability: 0.5
