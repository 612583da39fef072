# Held out for the map rule: written after the rule, while the committed
# map was being searched (before it existed).
# A full circle of radius 3 cm, clockwise from the origin heading +x.
path: {type: arc, radius: 0.03, sweep_deg: -360}
end_tolerance_mm: 10
max_primitives: 80
