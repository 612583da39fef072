# Ours, beyond the paper (docs/ga.md): score a primitive as a path plays it.
# Every evaluation plays the chromosome twice back to back from the initial
# posture and keeps the worse play, so a move that works only from the
# pristine posture (the turns local search found first) loses.  Combine it
# with a search profile, e.g.
#   bsdrake evolve --profile local --profile chained --rotation ccw --from RUN_DIR ... --out OUT
fitness:
  plays: 2
