# Held out for the map rule: written before the map of moves was built.
# A 20 cm line at 20 deg, a direction no Table 2 primitive has.
path: {type: line, length: 0.2, heading_deg: 20}
end_tolerance_mm: 10
max_primitives: 60
