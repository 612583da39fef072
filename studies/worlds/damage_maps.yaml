# The worlds damage maps are simulated in (studies/damage_maps.py): the
# robot's model as designed, and one seeded sample of it perturbed a little
# (each within 15%), so a map's library is chosen for what works on both.
# Each world's own faults are replaced by the damage mapped.  The study's
# limp-leg worlds (studies/worlds/study.yaml) are the model as designed with
# the damage: docs/results.md reports them beside worlds whose physics
# differ (fresh.yaml), which the maps were not made in.
worlds:
  - name: nominal
samples:
  count: 1
  seed: 5501
  friction: [0.68, 0.92]
  mass_scale: [0.85, 1.15]
  servo_gain_scale: [0.85, 1.15]
  servo_speed_scale: [0.85, 1.15]
  effort_scale: [0.85, 1.15]
