# Held out: written after the map rule's last change (the swing charge of a half), to test a
# change to it that was then dropped (a context-spread charge); the committed rule never saw it.
# A zigzag of four 5 cm legs at +-40 deg about -y.
path: {type: polyline, points: [[0.00000, 0.00000], [0.03214, -0.03830], [0.00000, -0.07660], [0.03214, -0.11491], [0.00000, -0.15321]]}
end_tolerance_mm: 10
max_primitives: 60
