# A zig-zag: four legs of 7.2 cm at +-33.7 degrees, 24 cm along +x in all.
path: {type: polyline, points: [[0, 0], [0.06, 0.04], [0.12, 0], [0.18, 0.04], [0.24, 0]]}
end_tolerance_mm: 10
max_primitives: 80
