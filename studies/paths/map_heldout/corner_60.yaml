# Held out for the map rule: written before the map of moves was built.
# A sharp corner: 12 cm along +x, then 12 cm turning back by 120 deg (a 60 deg angle).
path: {type: polyline, points: [[0, 0], [0.12, 0], [0.06, 0.10392]]}
end_tolerance_mm: 10
max_primitives: 60
