# Held out: made up after the no-lunge library was built, to try it on a
# path nothing was tuned to. 15 cm square, closed.
end_tolerance_mm: 10
max_primitives: 90
path:
  points:
  - [0.0, 0.0]
  - [0.15, 0.0]
  - [0.15, 0.15]
  - [0.0, 0.15]
  - [0.0, 0.0]
  type: samples
