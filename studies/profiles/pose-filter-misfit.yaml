# Ours (docs/path-following.md, "Noisy sensing"): the pose filter that also
# learns, from how far each measurement lands from its prediction, how much
# further the moves stray than the rule expects, and so trusts its
# predictions less on a robot that does not walk as it was made to.
sensing:
  pose_filter: true
  pose_filter_misfit: true
