# Each leg limp in a world whose physics differ from the model's, beside the
# same world intact (its steps are the limp leg's reference): worlds the
# damage maps were not simulated in (studies/worlds/damage_maps.yaml holds
# the model and one sample within 15%).  Written before any run on them.
worlds:
  - name: friction_0.5
    scenario: {robot: {friction: 0.5}}
  - name: friction_0.5-leg0_limp
    scenario: {robot: {friction: 0.5}, faults: [{leg: 0, module: all, mode: limp}]}
  - name: masses_plus_25pc
    scenario: {robot: {body_mass: 1.25, module_mass: 0.1875}}
  - name: masses_plus_25pc-leg1_limp
    scenario: {robot: {body_mass: 1.25, module_mass: 0.1875}, faults: [{leg: 1, module: all, mode: limp}]}
  - name: servo_gain_minus_30pc
    scenario: {robot: {servo_kp: 70.0, servo_kd: 0.7}}
  - name: servo_gain_minus_30pc-leg2_limp
    scenario: {robot: {servo_kp: 70.0, servo_kd: 0.7}, faults: [{leg: 2, module: all, mode: limp}]}
  - name: servo_speed_minus_25pc
    scenario: {robot: {servo_speed: 3.9}}
  - name: servo_speed_minus_25pc-leg3_limp
    scenario: {robot: {servo_speed: 3.9}, faults: [{leg: 3, module: all, mode: limp}]}
  - name: friction_1.1
    scenario: {robot: {friction: 1.1}}
  - name: friction_1.1-leg4_limp
    scenario: {robot: {friction: 1.1}, faults: [{leg: 4, module: all, mode: limp}]}
