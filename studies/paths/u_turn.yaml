# A U-turn: 15 cm along +x, 8 cm up, and 15 cm back along -x.
path: {type: polyline, points: [[0, 0], [0.15, 0], [0.15, 0.08], [0, 0.08]]}
end_tolerance_mm: 10
max_primitives: 80
