# Written on 2026-12-19, after the recovery rule's longer steps under a
# damage map were tried (on limp_legs_perturbed.yaml, then the held-out
# files), and before the version that keeps them to a map of one limp leg
# was run: each of four legs limp, and two legs limp, in physics no other
# file uses, beside the same world intact (its steps are the limp leg's
# reference; studies/diagnosis.py).  To be run on the held-out sine, the
# held-out square and the U-turn.
worlds:
  - name: friction_0.7_masses_minus_10pc
    scenario: {robot: {friction: 0.7, body_mass: 0.9, module_mass: 0.135}}
  - name: friction_0.7_masses_minus_10pc-leg0_limp
    scenario: {robot: {friction: 0.7, body_mass: 0.9, module_mass: 0.135}, faults: [{leg: 0, module: all, mode: limp}]}
  - name: servo_gain_plus_20pc
    scenario: {robot: {servo_kp: 120.0, servo_kd: 1.2}}
  - name: servo_gain_plus_20pc-leg1_limp
    scenario: {robot: {servo_kp: 120.0, servo_kd: 1.2}, faults: [{leg: 1, module: all, mode: limp}]}
  - name: servo_speed_minus_15pc_friction_1.0
    scenario: {robot: {servo_speed: 4.42, friction: 1.0}}
  - name: servo_speed_minus_15pc_friction_1.0-leg3_limp
    scenario: {robot: {servo_speed: 4.42, friction: 1.0}, faults: [{leg: 3, module: all, mode: limp}]}
  - name: masses_plus_10pc
    scenario: {robot: {body_mass: 1.1, module_mass: 0.165}}
  - name: masses_plus_10pc-leg4_limp
    scenario: {robot: {body_mass: 1.1, module_mass: 0.165}, faults: [{leg: 4, module: all, mode: limp}]}
  - name: masses_plus_10pc-legs_1_and_3_limp
    scenario: {robot: {body_mass: 1.1, module_mass: 0.165}, faults: [{leg: 1, module: all, mode: limp}, {leg: 3, module: all, mode: limp}]}
