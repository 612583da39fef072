# A 20 cm line heading backwards (-x), the way the robot's 2 legs face.
path: {type: line, length: 0.2, heading_deg: 180}
end_tolerance_mm: 10
max_primitives: 60
