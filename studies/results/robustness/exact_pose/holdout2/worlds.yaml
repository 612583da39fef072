# holdout2's noisy worlds as drawn, the pose sensed exactly (studies/experiments/exact_pose.py)
worlds:
- name: heading_noise_3deg_pose_noise_2mm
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
      plays: 1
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
      seed: 47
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
      plays: 1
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
      body_mass: 1.1089289587820792
      body_thickness: 0.03
      contact_sphere_radius: 0.01
      effort_limit: 2.7755484341036762
      friction: 1.0850166680446751
      joint_limit_margin: 0.05
      leg_bumpers: true
      legs: 5
      module_length: 0.09
      module_mass: 0.16633934381731189
      module_width: 0.04
      modules_per_leg: 6
      servo_kd: 1.2622505488777405
      servo_kp: 126.22505488777405
      servo_reflected_inertia: 0.001
      servo_speed: 7.202024806503589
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
    faults: []
    fitness:
      failure_fitness: 1000.0
      n_max: 6
      n_min: 1
      off_home_penalty_mm: 10.0
      plays: 1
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
      body_mass: 0.702955308919569
      body_thickness: 0.03
      contact_sphere_radius: 0.01
      effort_limit: 4.059040299896824
      friction: 1.0504500888431927
      joint_limit_margin: 0.05
      leg_bumpers: true
      legs: 5
      module_length: 0.09
      module_mass: 0.10544329633793535
      module_width: 0.04
      modules_per_leg: 6
      servo_kd: 1.0937590122425092
      servo_kp: 109.37590122425091
      servo_reflected_inertia: 0.001
      servo_speed: 4.044314050922093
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
