# holdout6's noisy worlds as drawn, the pose sensed exactly (studies/experiments/exact_pose.py)
worlds:
- name: pose_noise_3mm_leg0_base_weak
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
      effort_scale: 0.5
      leg: 0
      mode: weak
      module: 0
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
      pose_filter: false
      pose_noise_mm: 0.0
      seed: 111
      touch_dropout: 0.0
    states:
      angle_max: 1.0471975511965976
      home_angle: 0.0
      levels: 16
- name: pose_noise_4mm_heading_noise_1.5deg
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
      pose_filter: false
      pose_noise_mm: 0.0
      seed: 113
      touch_dropout: 0.0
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
      body_mass: 1.2251531048640874
      body_thickness: 0.03
      contact_sphere_radius: 0.01
      effort_limit: 3.4715015513560896
      friction: 0.854391961817329
      joint_limit_margin: 0.05
      leg_bumpers: true
      legs: 5
      module_length: 0.09
      module_mass: 0.1837729657296131
      module_width: 0.04
      modules_per_leg: 6
      servo_kd: 1.0794032884130946
      servo_kp: 107.94032884130947
      servo_reflected_inertia: 0.001
      servo_speed: 6.198405183983498
      spheres_per_module: 1
      touch_pad_thickness: 0.004
    rotation:
      target_deg: 10.0
      yaw_weight_mm_per_deg: null
    sensing:
      heading_noise_deg: 0.0
      pose_filter: false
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
      leg: 3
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
      body_mass: 0.761658419513012
      body_thickness: 0.03
      contact_sphere_radius: 0.01
      effort_limit: 3.6617000386244167
      friction: 0.6205206841581055
      joint_limit_margin: 0.05
      leg_bumpers: true
      legs: 5
      module_length: 0.09
      module_mass: 0.1142487629269518
      module_width: 0.04
      modules_per_leg: 6
      servo_kd: 1.121233571756089
      servo_kp: 112.1233571756089
      servo_reflected_inertia: 0.001
      servo_speed: 5.592990812020124
      spheres_per_module: 1
      touch_pad_thickness: 0.004
    rotation:
      target_deg: 10.0
      yaw_weight_mm_per_deg: null
    sensing:
      heading_noise_deg: 0.0
      pose_filter: false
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
      body_mass: 1.2388824891812145
      body_thickness: 0.03
      contact_sphere_radius: 0.01
      effort_limit: 1.8843476947511129
      friction: 0.6320427034779553
      joint_limit_margin: 0.05
      leg_bumpers: true
      legs: 5
      module_length: 0.09
      module_mass: 0.18583237337718217
      module_width: 0.04
      modules_per_leg: 6
      servo_kd: 0.8567718645909334
      servo_kp: 85.67718645909333
      servo_reflected_inertia: 0.001
      servo_speed: 6.56588653424096
      spheres_per_module: 1
      touch_pad_thickness: 0.004
    rotation:
      target_deg: 10.0
      yaw_weight_mm_per_deg: null
    sensing:
      heading_noise_deg: 0.0
      pose_filter: false
      pose_noise_mm: 0.0
      seed: 2
      touch_dropout: 0.0
    states:
      angle_max: 1.0471975511965976
      home_angle: 0.0
      levels: 16
