"""Results must not depend on the CPU's SIMD or BLAS kernels (pure logic, no plant).

The committed tables are compared byte for byte on other machines.  Here the
fitness, path geometry, heading and GA selection code runs on fixed data
twice: once with numpy's and OpenBLAS's best kernels for this CPU, once with
them forced down to the oldest ones.  Every printed digit must agree.
"""

import os
import subprocess
import sys

SCRIPT = r"""
import numpy as np
from bsdrake.search import ga
from bsdrake.core import portable_math
from bsdrake.core.planar import yaw_of_quaternion
from bsdrake.evaluation.fitness import fitness_terms
from bsdrake.following.paths import PathSpec

rng = np.random.default_rng(7)
out = []
for direction in range(0, 360, 45):
    for _ in range(40):
        xy = np.cumsum(rng.normal(scale=0.003, size=(200, 2)), axis=0)
        terms = fitness_terms(xy, float(direction), 20.0, 2, 1, 1, 10.0)
        out.append((terms.d_path_mm, terms.d_target_mm, terms.fitness))
q = rng.normal(size=(2000, 4))
length = np.sqrt(q[:, 0] * q[:, 0] + q[:, 1] * q[:, 1] + q[:, 2] * q[:, 2] + q[:, 3] * q[:, 3])
out.append(tuple(yaw_of_quaternion(q / length[:, None]).tolist()))
path = PathSpec(np.cumsum(rng.normal(scale=0.05, size=(30, 2)), axis=0))
out.append(tuple(path.cross_track_mm(rng.normal(scale=0.2, size=(300, 2))).tolist()))
out.append(path.length)
fitness = rng.uniform(1.0, 60.0, size=55).tolist()
out.append(portable_math.mean(fitness))
out.append(tuple(ga.roulette_select(np.random.default_rng(3), fitness, 55, 100.0, 1e-3).tolist()))
print(repr(out))
"""

OLDEST_KERNELS = {
    "NPY_DISABLE_CPU_FEATURES": "X86_V3 X86_V4 AVX512F AVX512_SKX AVX512_ICL AVX512_SPR AVX2 FMA3",
    "OPENBLAS_CORETYPE": "Prescott",
}


def run_with(extra_env: dict) -> str:
    env = {**os.environ, **extra_env}
    result = subprocess.run([sys.executable, "-c", SCRIPT], capture_output=True, text=True, env=env)
    assert result.returncode == 0, result.stderr
    return result.stdout


def test_fitness_geometry_and_selection_are_bit_identical_on_any_cpu_kernels():
    assert run_with({}) == run_with(OLDEST_KERNELS)
