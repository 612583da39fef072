# The beyond-paper library that does not lunge (bsdrake library --config):
# each goal's candidates are the records, of every run given, whose in-step
# swing is at most 15 mm, ranked by F (the cap stands in for the swing
# term, so runs that weighed the swing differently compete on F).
library:
  candidates: 30
  max_swaps: 60
  max_swing_mm: 15.0
