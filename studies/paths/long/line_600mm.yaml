# A 60 cm straight line along +x, long enough for the heading to drift.
path: {type: line, length: 0.6, heading_deg: 0}
end_tolerance_mm: 10
max_primitives: 120
