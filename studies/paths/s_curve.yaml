# Fig. 7: an arbitrary curved path (a sampled S-curve, 30 cm long in x).
path:
  type: samples
  points: [[0.0, 0.0], [0.03, 0.012], [0.06, 0.03], [0.09, 0.042], [0.12, 0.045], [0.15, 0.036],
           [0.18, 0.015], [0.21, -0.009], [0.24, -0.03], [0.27, -0.042], [0.30, -0.045]]
end_tolerance_mm: 10
max_primitives: 90
