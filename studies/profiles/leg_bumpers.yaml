# The robot with leg bumpers (docs/model.md): upright cylinders round every
# module pivot and each leg's tip close the pad-free ends of the modules, so
# that one leg cannot slip in between two pads of its neighbour and lock there.
robot:
  leg_bumpers: true
