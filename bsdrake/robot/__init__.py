"""The robot: its SDF model, the formal state machines, the chromosome encoding, its
LeafSystems and the Diagram factory. Imports bsdrake.core only."""
