# Ours, a bound (docs/journal/2026-12-16-robustness.md, "Primitives searched
# in the world itself"; its results are in git history at d5b43f2): the
# in-world-search profile's local search with 5x its budget, to tell a
# world no short search walks from one no search of this kind walks.
# Over `in-world-search`:
#   bsdrake table2 --profile local-steady --profile no-lunge --profile leg_bumpers \
#     --config studies/experiments/profiles/in-world-search.yaml --config studies/experiments/profiles/in-world-search-long.yaml \
#     --world studies/worlds/holdout3.yaml sample_02 --directions 0 90 180 270 \
#     --from studies/results/beyond/steady --out OUT --workers 2
local_search:
  budget: 1000
