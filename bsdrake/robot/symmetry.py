"""The robot's mirror symmetry about the x axis (the line of leg 0).

The legs sit at azimuths 360/legs x i, so the mirror image of leg i is leg
-i (mod legs); a module's angle changes sign, and level k's angle
-max + k (2 max / (levels - 1)) becomes level levels - 1 - k's.  A
chromosome mirrored moves the robot along the mirrored path: measured on
the plant, the mirror of a 90 deg primitive moves to 270 deg with the same
F to the last printed digit.  It needs HOME at angle 0 (else HOME would
not be its own mirror image).
"""

from __future__ import annotations

from collections.abc import Sequence

from bsdrake.core.scenario import Scenario


def has_mirror(scenario: Scenario) -> bool:
    return scenario.states.home_angle == 0.0


def mirror_chromosome(chromosome: Sequence[Sequence[int]], scenario: Scenario) -> tuple[tuple[int, ...], ...]:
    legs, per, levels = scenario.robot.legs, scenario.robot.modules_per_leg, scenario.states.levels
    mirrored = []
    for state in chromosome:
        new = [0] * len(state)
        for leg in range(legs):
            for module in range(per):
                new[((-leg) % legs) * per + module] = levels - 1 - state[leg * per + module]
        mirrored.append(tuple(new))
    return tuple(mirrored)
