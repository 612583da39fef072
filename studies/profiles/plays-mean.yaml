# Ours (docs/ga.md, "Played after the others"): score a chromosome on the
# mean of its plays (fitness.plays and fitness.played_after) instead of
# the worst.  Over a search profile, with --played-after LIB:
#   bsdrake table2 --profile local-steady --profile no-lunge --profile leg_bumpers \
#     --config studies/experiments/profiles/in-world-search.yaml --profile plays-mean \
#     --world studies/worlds/holdout3.yaml legs_1_and_2_limp --directions 0 90 180 270 \
#     --from RUN --played-after RUN/primitives.yaml --out OUT --workers 2
fitness:
  plays_score: mean
