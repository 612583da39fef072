# The intact robot alone (the robot of --config/--profile): the steps a
# damaged robot's are measured against, on paths that no worlds file with
# a `nominal` world was run on (e.g. holdout4's).
worlds:
  - name: nominal
    scenario: {}
