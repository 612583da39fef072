# Held out: written after the map rule's last change (the swing charge of a half), to test a
# change to it that was then dropped (a context-spread charge); the committed rule never saw it.
# Five sixths of a circle of radius 3 cm, counter-clockwise from the origin heading +x.
path: {type: arc, radius: 0.03, sweep_deg: 300}
end_tolerance_mm: 10
max_primitives: 80
