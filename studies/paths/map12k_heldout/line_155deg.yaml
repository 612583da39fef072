# Held out for the map of 12,000 simulations: written after it was built.
# An 18 cm line at 155 deg, a direction no Table 2 primitive has.
path: {type: line, length: 0.18, heading_deg: 155}
end_tolerance_mm: 10
max_primitives: 60
