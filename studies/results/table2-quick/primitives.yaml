primitives:
- direction_deg: 0.0
  chromosome:
  - 1e904a4c4a1cb8e197006ba2246605
  dx_mm: 16.354329690340364
  dy_mm: -6.311468087034859
  yaw_deg: 2.3373337754089607
  fitness: 19.369238104012176
  transitions: 2
  sim_time_s: 1.34
- direction_deg: 45.0
  chromosome:
  - 05e118e5690485d0f37b6e27621964
  dx_mm: 15.2685381957558
  dy_mm: 15.494571677561414
  yaw_deg: 4.5202700320925615
  fitness: 10.022625017242383
  transitions: 2
  sim_time_s: 1.48
- direction_deg: 90.0
  chromosome:
  - b25c8719d0a37f0f1498ef2a3893b1
  dx_mm: -0.5871747333985351
  dy_mm: 15.698625916187689
  yaw_deg: -1.4348394573400722
  fitness: 11.547108969336772
  transitions: 2
  sim_time_s: 1.48
- direction_deg: 135.0
  chromosome:
  - d3d0ec28610dd4cd3ee43cb3c2e7ff
  - bbd56a0471089b1b1095430d29d32f
  dx_mm: -20.57475864260662
  dy_mm: 12.860200799786591
  yaw_deg: 5.363094886166899
  fitness: 17.692662328398587
  transitions: 3
  sim_time_s: 2.18
- direction_deg: 180.0
  chromosome:
  - 20b522a28c4fb7265c06167498dc49
  dx_mm: -5.571893088035129
  dy_mm: -1.288080668087445
  yaw_deg: 1.0789218365099358
  fitness: 18.651408386901622
  transitions: 2
  sim_time_s: 1.48
- direction_deg: 225.0
  chromosome:
  - 2d44f60c28c72b323c3505907af7b7
  dx_mm: -17.68988938406943
  dy_mm: -6.527360024914608
  yaw_deg: -8.529691342352564
  fitness: 20.498442032061938
  transitions: 2
  sim_time_s: 1.2
- direction_deg: 270.0
  chromosome:
  - c17d54d5bd15c3212ad1edc146bbfd
  dx_mm: 3.280708922157161
  dy_mm: -11.49112593242798
  yaw_deg: -3.134717241466377
  fitness: 17.742585282644498
  transitions: 2
  sim_time_s: 1.3800000000000001
- direction_deg: 315.0
  chromosome:
  - ec9b619480780e78b5d56bc342e2d1
  dx_mm: 11.290212553814984
  dy_mm: -8.478641680750732
  yaw_deg: 6.178925255639708
  fitness: 15.74829795913892
  transitions: 2
  sim_time_s: 1.48
