# A right-angle corner: 15 cm along +x, then 15 cm along +y.
path: {type: polyline, points: [[0, 0], [0.15, 0], [0.15, 0.15]]}
end_tolerance_mm: 10
max_primitives: 60
