# Held out for the map of 12,000 simulations: written after it was built,
# and after the map rule's swing charge was raised to a half.
# A corner: 9 cm along -x, then 9 cm turning left by 105 deg (a 75 deg angle).
path: {type: polyline, points: [[0, 0], [-0.09, 0], [-0.06671, -0.08693]]}
end_tolerance_mm: 10
max_primitives: 60
