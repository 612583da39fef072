# The pose filter was tried on these before any held-out file (docs/results.md,
# "A pose filter"): the study's pose_noise_5mm, sample_00 and sample_01 as
# drawn, each with 4 noise seeds no other worlds file uses (100-103).
worlds:
- name: pose_noise_5mm_seed100
  scenario:
    faults: &id001 []
    robot: &id002 {body_circumradius: 0.1, body_mass: 1.0, body_thickness: 0.03, contact_sphere_radius: 0.01,
      effort_limit: 3.0, friction: 0.8, joint_limit_margin: 0.05, leg_bumpers: true,
      legs: 5, module_length: 0.09, module_mass: 0.15, module_width: 0.04, modules_per_leg: 6,
      servo_kd: 1.0, servo_kp: 100.0, servo_reflected_inertia: 0.001, servo_speed: 5.2,
      spheres_per_module: 1, touch_pad_thickness: 0.004}
    sensing: {heading_noise_deg: 1.0, pose_noise_mm: 5.0, seed: 100, touch_dropout: 0.0}
- name: pose_noise_5mm_seed101
  scenario:
    faults: *id001
    robot: *id002
    sensing: {heading_noise_deg: 1.0, pose_noise_mm: 5.0, seed: 101, touch_dropout: 0.0}
- name: pose_noise_5mm_seed102
  scenario:
    faults: *id001
    robot: *id002
    sensing: {heading_noise_deg: 1.0, pose_noise_mm: 5.0, seed: 102, touch_dropout: 0.0}
- name: pose_noise_5mm_seed103
  scenario:
    faults: *id001
    robot: *id002
    sensing: {heading_noise_deg: 1.0, pose_noise_mm: 5.0, seed: 103, touch_dropout: 0.0}
- name: sample_00_seed100
  scenario:
    faults: &id003
    - {angle: null, effort_scale: null, leg: 0, mode: locked, module: 3}
    robot: &id004 {body_circumradius: 0.1, body_mass: 0.9315295305310508, body_thickness: 0.03,
      contact_sphere_radius: 0.01, effort_limit: 2.8769895202954188, friction: 0.4064043683246138,
      joint_limit_margin: 0.05, leg_bumpers: true, legs: 5, module_length: 0.09, module_mass: 0.13972942957965762,
      module_width: 0.04, modules_per_leg: 6, servo_kd: 0.6660164924869094, servo_kp: 66.60164924869095,
      servo_reflected_inertia: 0.001, servo_speed: 5.191270596773089, spheres_per_module: 1,
      touch_pad_thickness: 0.004}
    sensing: {heading_noise_deg: 0.0, pose_noise_mm: 3.5271417171266446, seed: 100,
      touch_dropout: 0.0}
- name: sample_00_seed101
  scenario:
    faults: *id003
    robot: *id004
    sensing: {heading_noise_deg: 0.0, pose_noise_mm: 3.5271417171266446, seed: 101,
      touch_dropout: 0.0}
- name: sample_00_seed102
  scenario:
    faults: *id003
    robot: *id004
    sensing: {heading_noise_deg: 0.0, pose_noise_mm: 3.5271417171266446, seed: 102,
      touch_dropout: 0.0}
- name: sample_00_seed103
  scenario:
    faults: *id003
    robot: *id004
    sensing: {heading_noise_deg: 0.0, pose_noise_mm: 3.5271417171266446, seed: 103,
      touch_dropout: 0.0}
- name: sample_01_seed100
  scenario:
    faults: &id005 []
    robot: &id006 {body_circumradius: 0.1, body_mass: 0.7051775241652578, body_thickness: 0.03,
      contact_sphere_radius: 0.01, effort_limit: 3.7193484567342985, friction: 1.1315233369790292,
      joint_limit_margin: 0.05, leg_bumpers: true, legs: 5, module_length: 0.09, module_mass: 0.10577662862478866,
      module_width: 0.04, modules_per_leg: 6, servo_kd: 0.629445816654904, servo_kp: 62.9445816654904,
      servo_reflected_inertia: 0.001, servo_speed: 6.14694117159748, spheres_per_module: 1,
      touch_pad_thickness: 0.004}
    sensing: {heading_noise_deg: 0.0, pose_noise_mm: 3.9320805509032395, seed: 100,
      touch_dropout: 0.0}
- name: sample_01_seed101
  scenario:
    faults: *id005
    robot: *id006
    sensing: {heading_noise_deg: 0.0, pose_noise_mm: 3.9320805509032395, seed: 101,
      touch_dropout: 0.0}
- name: sample_01_seed102
  scenario:
    faults: *id005
    robot: *id006
    sensing: {heading_noise_deg: 0.0, pose_noise_mm: 3.9320805509032395, seed: 102,
      touch_dropout: 0.0}
- name: sample_01_seed103
  scenario:
    faults: *id005
    robot: *id006
    sensing: {heading_noise_deg: 0.0, pose_noise_mm: 3.9320805509032395, seed: 103,
      touch_dropout: 0.0}
