# The intact robot and each other leg limp (the study's worlds have leg 3):
# a check of studies/experiments/damage_library.py on the legs it was not run on first.
worlds:
  - name: nominal
  - name: leg0_limp
    scenario: {faults: [{leg: 0, module: all, mode: limp}]}
  - name: leg1_limp
    scenario: {faults: [{leg: 1, module: all, mode: limp}]}
  - name: leg2_limp
    scenario: {faults: [{leg: 2, module: all, mode: limp}]}
  - name: leg4_limp
    scenario: {faults: [{leg: 4, module: all, mode: limp}]}
