# The robust library (bsdrake library --worlds ... --config): candidates
# ranked by how their move holds across worlds, chosen to chain, with every
# primitive's mirror images and 72-degree rotations beside it as the
# recovery rule's repertoire.
library:
  candidates: 20
  max_swaps: 60
  symmetric_repertoire: true
