# Held out for the map of 12,000 simulations: written after it was built,
# and after the map rule's swing charge was raised to a half.
# A 17 cm line at 320 deg, a direction no Table 2 primitive has.
path: {type: line, length: 0.17, heading_deg: 320}
end_tolerance_mm: 10
max_primitives: 60
