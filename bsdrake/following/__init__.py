"""Path following: paths, the selection rules, the DirectionSelector LeafSystem, the
follower. Imports bsdrake.core, robot, output, evaluation and library."""
