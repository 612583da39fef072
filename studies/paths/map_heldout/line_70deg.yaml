# Held out for the map rule: written before the map of moves was built.
# A 20 cm line at 70 deg.
path: {type: line, length: 0.2, heading_deg: 70}
end_tolerance_mm: 10
max_primitives: 60
