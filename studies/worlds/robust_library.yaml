# The worlds the robust library is chosen in (bsdrake library --worlds):
# seeded samples of friction, masses and servos, one in two with a random
# broken module.  Not the study's worlds (studies/worlds/study.yaml).
samples:
  count: 6
  seed: 4242
  friction: [0.4, 1.2]
  mass_scale: [0.7, 1.3]
  servo_gain_scale: [0.6, 1.4]
  servo_speed_scale: [0.6, 1.4]
  effort_scale: [0.6, 1.4]
  fault_probability: 0.5
