# The beyond-paper library (bsdrake library --config) over the steady local
# search's runs, whose candidates are ranked by F plus the swing beyond
# 10 mm: the primitives that do not lunge where one was found.
library:
  candidates: 30
  max_swaps: 60
