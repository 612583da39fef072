# Held out for the map rule: written after the rule, while the committed
# map was being searched (before it existed).
# A 16 cm line at 110 deg, a direction no Table 2 primitive has.
path: {type: line, length: 0.16, heading_deg: 110}
end_tolerance_mm: 10
max_primitives: 60
