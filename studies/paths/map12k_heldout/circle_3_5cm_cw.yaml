# Held out for the map of 12,000 simulations: written after it was built,
# and after the map rule's swing charge was raised to a half.
# Three quarters of a circle of radius 3.5 cm, clockwise from the origin heading +x.
path: {type: arc, radius: 0.035, sweep_deg: -270}
end_tolerance_mm: 10
max_primitives: 80
