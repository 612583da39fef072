# Held out: written after the map rule's last change (the swing charge of a half), to test a
# change to it that was then dropped (a context-spread charge); the committed rule never saw it.
# A corner: 8 cm along +x, then 8 cm turning left by 70 deg (a 110 deg angle).
path: {type: polyline, points: [[0.00000, 0.00000], [0.08000, 0.00000], [0.10736, 0.07518]]}
end_tolerance_mm: 10
max_primitives: 60
