# A full circle of radius 12 cm, counter-clockwise from the origin heading +x:
# a closed path (its end is its start), walked round.
path: {type: arc, radius: 0.12, sweep_deg: 360}
end_tolerance_mm: 10
max_primitives: 120
