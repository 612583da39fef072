# Ours (docs/path-following.md, "Noisy sensing"): the learning rules decide
# from the measured position fused with the move they expected, not from
# the noisy measurement alone.  Over any profile, e.g.
#   python studies/robustness.py --profile leg_bumpers --profile pose-filter ...
sensing:
  pose_filter: true
