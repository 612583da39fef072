"""The LeafSystems of the robot diagram, one per file."""
