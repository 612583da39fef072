# Held out for the map of 12,000 simulations: written after it was built.
# A zigzag of four 6 cm legs at +-50 deg about +x.
path: {type: polyline, points: [[0, 0], [0.03857, 0.04596], [0.07713, 0], [0.11570, 0.04596], [0.15427, 0]]}
end_tolerance_mm: 10
max_primitives: 60
