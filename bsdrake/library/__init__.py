"""Primitive libraries: the library file, the chaining matrix, the builder that chooses a
library that chains, rescoring. Imports bsdrake.core, robot, output and evaluation."""
