"""The search for primitives: GA operators, executors and the cache, run folders,
campaigns, Table 2. Imports bsdrake.core, robot, output, evaluation and library."""
