"""The map of moves (ours): MAP-Elites over the move of one play, seeded from the records.
Layer 5: may import core, robot, evaluation, output, library and search."""
