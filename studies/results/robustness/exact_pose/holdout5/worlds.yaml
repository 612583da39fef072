# holdout5's noisy worlds as drawn, the pose sensed exactly (studies/experiments/exact_pose.py)
worlds:
- name: pose_noise_5mm_heading_noise_1deg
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
      seed: 91
      touch_dropout: 0.0
    states:
      angle_max: 1.0471975511965976
      home_angle: 0.0
      levels: 16
- name: pose_noise_2.5mm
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
      seed: 93
      touch_dropout: 0.0
    states:
      angle_max: 1.0471975511965976
      home_angle: 0.0
      levels: 16
- name: pose_noise_4mm_leg1_base_limp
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
      leg: 1
      mode: limp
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
      seed: 95
      touch_dropout: 0.0
    states:
      angle_max: 1.0471975511965976
      home_angle: 0.0
      levels: 16
- name: pose_noise_3.5mm_leg3_middle_locked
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
      seed: 97
      touch_dropout: 0.0
    states:
      angle_max: 1.0471975511965976
      home_angle: 0.0
      levels: 16
- name: pose_noise_4mm_friction_1.1_servo_speed_minus_25pc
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
      friction: 1.1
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
      servo_speed: 3.9
      spheres_per_module: 1
      touch_pad_thickness: 0.004
    rotation:
      target_deg: 10.0
      yaw_weight_mm_per_deg: null
    sensing:
      heading_noise_deg: 0.0
      pose_filter: false
      pose_noise_mm: 0.0
      seed: 99
      touch_dropout: 0.0
    states:
      angle_max: 1.0471975511965976
      home_angle: 0.0
      levels: 16
- name: pose_noise_3mm_masses_minus_25pc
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
      body_mass: 0.75
      body_thickness: 0.03
      contact_sphere_radius: 0.01
      effort_limit: 3.0
      friction: 0.8
      joint_limit_margin: 0.05
      leg_bumpers: true
      legs: 5
      module_length: 0.09
      module_mass: 0.1125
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
      seed: 101
      touch_dropout: 0.0
    states:
      angle_max: 1.0471975511965976
      home_angle: 0.0
      levels: 16
- name: pose_noise_4.5mm_leg4_limp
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
      mode: limp
      module: all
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
      seed: 103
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
    faults:
    - angle: null
      effort_scale: null
      leg: 2
      mode: locked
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
      body_mass: 0.9292471623134743
      body_thickness: 0.03
      contact_sphere_radius: 0.01
      effort_limit: 2.1540651965011905
      friction: 0.8695410455029517
      joint_limit_margin: 0.05
      leg_bumpers: true
      legs: 5
      module_length: 0.09
      module_mass: 0.13938707434702113
      module_width: 0.04
      modules_per_leg: 6
      servo_kd: 0.8907898595892498
      servo_kp: 89.07898595892499
      servo_reflected_inertia: 0.001
      servo_speed: 5.0186630020672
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
      body_mass: 0.8459284781231435
      body_thickness: 0.03
      contact_sphere_radius: 0.01
      effort_limit: 2.7798172633779634
      friction: 0.8450003086781523
      joint_limit_margin: 0.05
      leg_bumpers: true
      legs: 5
      module_length: 0.09
      module_mass: 0.12688927171847153
      module_width: 0.04
      modules_per_leg: 6
      servo_kd: 1.0146730801172075
      servo_kp: 101.46730801172075
      servo_reflected_inertia: 0.001
      servo_speed: 6.749564052954869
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
    faults:
    - angle: null
      effort_scale: null
      leg: 1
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
      body_mass: 1.2476427722060066
      body_thickness: 0.03
      contact_sphere_radius: 0.01
      effort_limit: 2.9987984226781976
      friction: 1.1310046134341158
      joint_limit_margin: 0.05
      leg_bumpers: true
      legs: 5
      module_length: 0.09
      module_mass: 0.187146415830901
      module_width: 0.04
      modules_per_leg: 6
      servo_kd: 0.6761250848745058
      servo_kp: 67.61250848745058
      servo_reflected_inertia: 0.001
      servo_speed: 6.375835589123566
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
