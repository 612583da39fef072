# Held out for the map of 12,000 simulations: written after it was built.
# A wide corner: 10 cm along +y, then 10 cm turning right by 60 deg (a 120 deg angle).
path: {type: polyline, points: [[0, 0], [0, 0.10], [0.08660, 0.15]]}
end_tolerance_mm: 10
max_primitives: 60
