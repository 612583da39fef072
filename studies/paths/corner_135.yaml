# A sharp 135-degree corner: 15 cm along +x, then 15 cm back up-left at 135 degrees.
path: {type: polyline, points: [[0, 0], [0.15, 0], [0.04393, 0.10607]]}
end_tolerance_mm: 10
max_primitives: 60
