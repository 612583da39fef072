# holdout4's noisy worlds as drawn, the pose sensed exactly (studies/experiments/exact_pose.py)
worlds:
- name: pose_noise_4.5mm
  scenario:
    controller:
      module_grouping: robot
      rest_angular_speed: 0.02
      rest_duration: 0.06
      rest_linear_speed: 0.002
      rest_timeout: 1.0
      servo_frame_period: 0.02
      settle_angle_tolerance: 0.05
      settle_speed_tolerance: 0.1
      step_timeout: 0.7
    demo:
      chromosome:
      - f00000777777777777777777777777
      directions_deg:
      - 0.0
      - 45.0
      - 90.0
      - 135.0
      - 180.0
      - 225.0
      - 270.0
      - 315.0
    faults: []
    fitness:
      failure_fitness: 1000.0
      n_max: 6
      n_min: 1
      off_home_penalty_mm: 10.0
      played_after: []
      plays: 1
      plays_score: worst
      swing_free_mm: 0.0
      swing_weight: 0.0
      target_distance_mm: 20.0
    ga:
      crossover_probability: 0.8
      elitism: 0
      fitness_offset: 100.0
      generations: 400
      min_weight: 1.0e-06
      mutation_probability: 0.005
      mutation_unit: bit
      population: 55
      resize_probability: 0.005
      search: ga
      windowing: false
    library:
      candidates: 30
      max_swaps: 60
      max_swing_mm: null
      repertoire: 0
      symmetric_repertoire: false
      tolerance_deg: 2.0
      tolerance_mm: 3.0
    local_search:
      batch: 8
      budget: 3000
      max_modules: 4
      max_step: 2
      mirror: false
      patience: 32
      starts: 3
      state_move_probability: 0.1
    plant:
      adjacent_bodies_collision_filters: true
      contact_model: point
      contact_surface_representation: polygon
      discrete_contact_approximation: lagged
      penetration_allowance: 0.001
      sap_near_rigid_threshold: 1.0
      stiction_tolerance: 0.0001
      time_step: 0.005
      use_sampled_output_ports: false
    robot:
      body_circumradius: 0.1
      body_mass: 1.0
      body_thickness: 0.03
      contact_sphere_radius: 0.01
      effort_limit: 3.0
      friction: 0.8
      joint_limit_margin: 0.05
      leg_bumpers: true
      legs: 5
      module_length: 0.09
      module_mass: 0.15
      module_width: 0.04
      modules_per_leg: 6
      servo_kd: 1.0
      servo_kp: 100.0
      servo_reflected_inertia: 0.001
      servo_speed: 5.2
      spheres_per_module: 1
      touch_pad_thickness: 0.004
    rotation:
      target_deg: 10.0
      yaw_weight_mm_per_deg: null
    sensing:
      heading_noise_deg: 0.0
      pose_noise_mm: 0.0
      seed: 71
      touch_dropout: 0.0
    states:
      angle_max: 1.0471975511965976
      home_angle: 0.0
      levels: 16
- name: pose_noise_3mm_heading_noise_2deg_touch_dropout_0.05
  scenario:
    controller:
      module_grouping: robot
      rest_angular_speed: 0.02
      rest_duration: 0.06
      rest_linear_speed: 0.002
      rest_timeout: 1.0
      servo_frame_period: 0.02
      settle_angle_tolerance: 0.05
      settle_speed_tolerance: 0.1
      step_timeout: 0.7
    demo:
      chromosome:
      - f00000777777777777777777777777
      directions_deg:
      - 0.0
      - 45.0
      - 90.0
      - 135.0
      - 180.0
      - 225.0
      - 270.0
      - 315.0
    faults: []
    fitness:
      failure_fitness: 1000.0
      n_max: 6
      n_min: 1
      off_home_penalty_mm: 10.0
      played_after: []
      plays: 1
      plays_score: worst
      swing_free_mm: 0.0
      swing_weight: 0.0
      target_distance_mm: 20.0
    ga:
      crossover_probability: 0.8
      elitism: 0
      fitness_offset: 100.0
      generations: 400
      min_weight: 1.0e-06
      mutation_probability: 0.005
      mutation_unit: bit
      population: 55
      resize_probability: 0.005
      search: ga
      windowing: false
    library:
      candidates: 30
      max_swaps: 60
      max_swing_mm: null
      repertoire: 0
      symmetric_repertoire: false
      tolerance_deg: 2.0
      tolerance_mm: 3.0
    local_search:
      batch: 8
      budget: 3000
      max_modules: 4
      max_step: 2
      mirror: false
      patience: 32
      starts: 3
      state_move_probability: 0.1
    plant:
      adjacent_bodies_collision_filters: true
      contact_model: point
      contact_surface_representation: polygon
      discrete_contact_approximation: lagged
      penetration_allowance: 0.001
      sap_near_rigid_threshold: 1.0
      stiction_tolerance: 0.0001
      time_step: 0.005
      use_sampled_output_ports: false
    robot:
      body_circumradius: 0.1
      body_mass: 1.0
      body_thickness: 0.03
      contact_sphere_radius: 0.01
      effort_limit: 3.0
      friction: 0.8
      joint_limit_margin: 0.05
      leg_bumpers: true
      legs: 5
      module_length: 0.09
      module_mass: 0.15
      module_width: 0.04
      modules_per_leg: 6
      servo_kd: 1.0
      servo_kp: 100.0
      servo_reflected_inertia: 0.001
      servo_speed: 5.2
      spheres_per_module: 1
      touch_pad_thickness: 0.004
    rotation:
      target_deg: 10.0
      yaw_weight_mm_per_deg: null
    sensing:
      heading_noise_deg: 0.0
      pose_noise_mm: 0.0
      seed: 73
      touch_dropout: 0.05
    states:
      angle_max: 1.0471975511965976
      home_angle: 0.0
      levels: 16
- name: sample_00
  scenario:
    controller:
      module_grouping: robot
      rest_angular_speed: 0.02
      rest_duration: 0.06
      rest_linear_speed: 0.002
      rest_timeout: 1.0
      servo_frame_period: 0.02
      settle_angle_tolerance: 0.05
      settle_speed_tolerance: 0.1
      step_timeout: 0.7
    demo:
      chromosome:
      - f00000777777777777777777777777
      directions_deg:
      - 0.0
      - 45.0
      - 90.0
      - 135.0
      - 180.0
      - 225.0
      - 270.0
      - 315.0
    faults:
    - angle: null
      effort_scale: null
      leg: 4
      mode: locked
      module: 5
    fitness:
      failure_fitness: 1000.0
      n_max: 6
      n_min: 1
      off_home_penalty_mm: 10.0
      played_after: []
      plays: 1
      plays_score: worst
      swing_free_mm: 0.0
      swing_weight: 0.0
      target_distance_mm: 20.0
    ga:
      crossover_probability: 0.8
      elitism: 0
      fitness_offset: 100.0
      generations: 400
      min_weight: 1.0e-06
      mutation_probability: 0.005
      mutation_unit: bit
      population: 55
      resize_probability: 0.005
      search: ga
      windowing: false
    library:
      candidates: 30
      max_swaps: 60
      max_swing_mm: null
      repertoire: 0
      symmetric_repertoire: false
      tolerance_deg: 2.0
      tolerance_mm: 3.0
    local_search:
      batch: 8
      budget: 3000
      max_modules: 4
      max_step: 2
      mirror: false
      patience: 32
      starts: 3
      state_move_probability: 0.1
    plant:
      adjacent_bodies_collision_filters: true
      contact_model: point
      contact_surface_representation: polygon
      discrete_contact_approximation: lagged
      penetration_allowance: 0.001
      sap_near_rigid_threshold: 1.0
      stiction_tolerance: 0.0001
      time_step: 0.005
      use_sampled_output_ports: false
    robot:
      body_circumradius: 0.1
      body_mass: 1.14161723536387
      body_thickness: 0.03
      contact_sphere_radius: 0.01
      effort_limit: 2.1386242279382173
      friction: 0.5267201957123613
      joint_limit_margin: 0.05
      leg_bumpers: true
      legs: 5
      module_length: 0.09
      module_mass: 0.1712425853045805
      module_width: 0.04
      modules_per_leg: 6
      servo_kd: 0.7293953731499813
      servo_kp: 72.93953731499812
      servo_reflected_inertia: 0.001
      servo_speed: 5.160275049282363
      spheres_per_module: 1
      touch_pad_thickness: 0.004
    rotation:
      target_deg: 10.0
      yaw_weight_mm_per_deg: null
    sensing:
      heading_noise_deg: 0.0
      pose_noise_mm: 0.0
      seed: 0
      touch_dropout: 0.0
    states:
      angle_max: 1.0471975511965976
      home_angle: 0.0
      levels: 16
- name: sample_01
  scenario:
    controller:
      module_grouping: robot
      rest_angular_speed: 0.02
      rest_duration: 0.06
      rest_linear_speed: 0.002
      rest_timeout: 1.0
      servo_frame_period: 0.02
      settle_angle_tolerance: 0.05
      settle_speed_tolerance: 0.1
      step_timeout: 0.7
    demo:
      chromosome:
      - f00000777777777777777777777777
      directions_deg:
      - 0.0
      - 45.0
      - 90.0
      - 135.0
      - 180.0
      - 225.0
      - 270.0
      - 315.0
    faults:
    - angle: null
      effort_scale: null
      leg: 2
      mode: limp
      module: 5
    fitness:
      failure_fitness: 1000.0
      n_max: 6
      n_min: 1
      off_home_penalty_mm: 10.0
      played_after: []
      plays: 1
      plays_score: worst
      swing_free_mm: 0.0
      swing_weight: 0.0
      target_distance_mm: 20.0
    ga:
      crossover_probability: 0.8
      elitism: 0
      fitness_offset: 100.0
      generations: 400
      min_weight: 1.0e-06
      mutation_probability: 0.005
      mutation_unit: bit
      population: 55
      resize_probability: 0.005
      search: ga
      windowing: false
    library:
      candidates: 30
      max_swaps: 60
      max_swing_mm: null
      repertoire: 0
      symmetric_repertoire: false
      tolerance_deg: 2.0
      tolerance_mm: 3.0
    local_search:
      batch: 8
      budget: 3000
      max_modules: 4
      max_step: 2
      mirror: false
      patience: 32
      starts: 3
      state_move_probability: 0.1
    plant:
      adjacent_bodies_collision_filters: true
      contact_model: point
      contact_surface_representation: polygon
      discrete_contact_approximation: lagged
      penetration_allowance: 0.001
      sap_near_rigid_threshold: 1.0
      stiction_tolerance: 0.0001
      time_step: 0.005
      use_sampled_output_ports: false
    robot:
      body_circumradius: 0.1
      body_mass: 0.8658685933430137
      body_thickness: 0.03
      contact_sphere_radius: 0.01
      effort_limit: 3.195620484950526
      friction: 1.1315126183823816
      joint_limit_margin: 0.05
      leg_bumpers: true
      legs: 5
      module_length: 0.09
      module_mass: 0.12988028900145204
      module_width: 0.04
      modules_per_leg: 6
      servo_kd: 0.954488589192052
      servo_kp: 95.44885891920521
      servo_reflected_inertia: 0.001
      servo_speed: 6.341272911563811
      spheres_per_module: 1
      touch_pad_thickness: 0.004
    rotation:
      target_deg: 10.0
      yaw_weight_mm_per_deg: null
    sensing:
      heading_noise_deg: 0.0
      pose_noise_mm: 0.0
      seed: 1
      touch_dropout: 0.0
    states:
      angle_max: 1.0471975511965976
      home_angle: 0.0
      levels: 16
- name: sample_02
  scenario:
    controller:
      module_grouping: robot
      rest_angular_speed: 0.02
      rest_duration: 0.06
      rest_linear_speed: 0.002
      rest_timeout: 1.0
      servo_frame_period: 0.02
      settle_angle_tolerance: 0.05
      settle_speed_tolerance: 0.1
      step_timeout: 0.7
    demo:
      chromosome:
      - f00000777777777777777777777777
      directions_deg:
      - 0.0
      - 45.0
      - 90.0
      - 135.0
      - 180.0
      - 225.0
      - 270.0
      - 315.0
    faults:
    - angle: null
      effort_scale: null
      leg: 2
      mode: locked
      module: 2
    fitness:
      failure_fitness: 1000.0
      n_max: 6
      n_min: 1
      off_home_penalty_mm: 10.0
      played_after: []
      plays: 1
      plays_score: worst
      swing_free_mm: 0.0
      swing_weight: 0.0
      target_distance_mm: 20.0
    ga:
      crossover_probability: 0.8
      elitism: 0
      fitness_offset: 100.0
      generations: 400
      min_weight: 1.0e-06
      mutation_probability: 0.005
      mutation_unit: bit
      population: 55
      resize_probability: 0.005
      search: ga
      windowing: false
    library:
      candidates: 30
      max_swaps: 60
      max_swing_mm: null
      repertoire: 0
      symmetric_repertoire: false
      tolerance_deg: 2.0
      tolerance_mm: 3.0
    local_search:
      batch: 8
      budget: 3000
      max_modules: 4
      max_step: 2
      mirror: false
      patience: 32
      starts: 3
      state_move_probability: 0.1
    plant:
      adjacent_bodies_collision_filters: true
      contact_model: point
      contact_surface_representation: polygon
      discrete_contact_approximation: lagged
      penetration_allowance: 0.001
      sap_near_rigid_threshold: 1.0
      stiction_tolerance: 0.0001
      time_step: 0.005
      use_sampled_output_ports: false
    robot:
      body_circumradius: 0.1
      body_mass: 1.1420923560216338
      body_thickness: 0.03
      contact_sphere_radius: 0.01
      effort_limit: 4.181737167022136
      friction: 0.9333857491387383
      joint_limit_margin: 0.05
      leg_bumpers: true
      legs: 5
      module_length: 0.09
      module_mass: 0.17131385340324506
      module_width: 0.04
      modules_per_leg: 6
      servo_kd: 1.018381297466176
      servo_kp: 101.8381297466176
      servo_reflected_inertia: 0.001
      servo_speed: 6.470973762085929
      spheres_per_module: 1
      touch_pad_thickness: 0.004
    rotation:
      target_deg: 10.0
      yaw_weight_mm_per_deg: null
    sensing:
      heading_noise_deg: 0.0
      pose_noise_mm: 0.0
      seed: 2
      touch_dropout: 0.0
    states:
      angle_max: 1.0471975511965976
      home_angle: 0.0
      levels: 16
