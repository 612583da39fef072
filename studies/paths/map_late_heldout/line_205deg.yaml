# Held out: written after the map rule's last change (the swing charge of a half), to test a
# change to it that was then dropped (a context-spread charge); the committed rule never saw it.
# A 16 cm line at 205 deg, a direction no Table 2 primitive has.
path: {type: line, length: 0.16, heading_deg: 205}
end_tolerance_mm: 10
max_primitives: 60
