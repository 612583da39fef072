# Held out for the map of 12,000 simulations: written after it was built.
# A 15 cm line at 250 deg, a direction no Table 2 primitive has.
path: {type: line, length: 0.15, heading_deg: 250}
end_tolerance_mm: 10
max_primitives: 60
