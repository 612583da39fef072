# The classes of damage the maps of moves for damaged robots are made for
# (bsdrake map --world, studies/results/robustness/trial/), one per class
# up to the robot's symmetry: each on leg 0 (and leg 1 or 2 for two legs),
# turned onto the other legs by the robot's rotations when the
# trial-and-error rule loads them.  A weak module keeps 40% of its effort.
worlds:
  - name: leg0_limp
    scenario: {faults: [{leg: 0, module: all, mode: limp}]}
  - name: legs_0_and_1_limp
    scenario: {faults: [{leg: 0, module: all, mode: limp}, {leg: 1, module: all, mode: limp}]}
  - name: legs_0_and_2_limp
    scenario: {faults: [{leg: 0, module: all, mode: limp}, {leg: 2, module: all, mode: limp}]}
  - name: leg0_base_limp
    scenario: {faults: [{leg: 0, module: 0, mode: limp}]}
  - name: leg0_base_locked
    scenario: {faults: [{leg: 0, module: 0, mode: locked}]}
  - name: leg0_base_weak
    scenario: {faults: [{leg: 0, module: 0, mode: weak, effort_scale: 0.4}]}
