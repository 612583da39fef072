# Held out for the map of 12,000 simulations: written after it was built.
# A full circle of radius 2.5 cm, counter-clockwise from the origin heading +x.
path: {type: arc, radius: 0.025, sweep_deg: 360}
end_tolerance_mm: 10
max_primitives: 80
