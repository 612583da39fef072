# Held out for the map rule: written after the rule, while the committed
# map was being searched (before it existed).
# Three legs of 6 cm at +35, -35 and +35 deg: corners of 70 deg.
path: {type: polyline, points: [[0, 0], [0.04915, 0.03441], [0.09830, 0.0], [0.14745, 0.03441]]}
end_tolerance_mm: 10
max_primitives: 60
