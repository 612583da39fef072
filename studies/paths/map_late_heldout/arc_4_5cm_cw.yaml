# Held out: written after the map rule's last change (the swing charge of a half), to test a
# change to it that was then dropped (a context-spread charge); the committed rule never saw it.
# 200 deg of a circle of radius 4.5 cm, clockwise from the origin heading +x.
path: {type: arc, radius: 0.045, sweep_deg: -200}
end_tolerance_mm: 10
max_primitives: 80
