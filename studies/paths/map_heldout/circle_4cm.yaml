# Held out for the map rule: written before the map of moves was built.
# A small full circle, radius 4 cm, counter-clockwise from the origin heading +x.
path: {type: arc, radius: 0.04, sweep_deg: 360}
end_tolerance_mm: 10
max_primitives: 80
