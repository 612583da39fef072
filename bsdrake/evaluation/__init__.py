"""One simulation, scored: goals, fitness terms, the evaluation record and its log, the
Evaluator. Imports bsdrake.core and bsdrake.robot only."""
