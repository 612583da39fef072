# Held out for the map rule: written before the map of moves was built.
# A 15 cm line at 200 deg (backwards and a little to the right).
path: {type: line, length: 0.15, heading_deg: 200}
end_tolerance_mm: 10
max_primitives: 60
