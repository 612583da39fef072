"""The robot's symmetries: its mirror about the x axis (the line of leg 0)
and its rotations by 360/legs degrees.

The legs sit at azimuths 360/legs x i, so the mirror image of leg i is leg
-i (mod legs); a module's angle changes sign, and level k's angle
-max + k (2 max / (levels - 1)) becomes level levels - 1 - k's.  A
chromosome mirrored moves the robot along the mirrored path: measured on
the plant, the mirror of a 90 deg primitive moves to 270 deg with the same
F to the last printed digit.  It needs HOME at angle 0 (else HOME would
not be its own mirror image).

Rotated by k legs (leg i's commands played by leg i + k), a chromosome
moves along its path turned by 360 k / legs degrees: measured, the 0 deg
primitive rotated by 1..4 legs moves 19.89 mm at 72.02, 144.02, -143.98 and
-71.98 deg, F 1.60 each time.  With a leg limp, the variants that leave the
limp leg what mattered least keep most of their move (the recovery rule's
repertoire, docs/path-following.md).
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


def rotate_chromosome(chromosome: Sequence[Sequence[int]], legs_turned: int, scenario: Scenario):
    """Leg i's commands played by leg i + legs_turned (mod legs)."""
    legs, per = scenario.robot.legs, scenario.robot.modules_per_leg
    rotated = []
    for state in chromosome:
        new = [0] * len(state)
        for leg in range(legs):
            for module in range(per):
                new[((leg + legs_turned) % legs) * per + module] = state[leg * per + module]
        rotated.append(tuple(new))
    return tuple(rotated)


def symmetric_move(
    move: Sequence[float], legs_turned: int, mirrored: bool, legs: int
) -> tuple[float, float, float]:
    """A move (dx_mm, dy_mm, yaw_deg, robot frame) of the chromosome mirrored (first) and rotated."""
    import math

    dx, dy, yaw = move
    if mirrored:
        dy, yaw = -dy, -yaw
    angle = 2.0 * math.pi * legs_turned / legs
    c, s = math.cos(angle), math.sin(angle)
    return c * dx - s * dy, s * dx + c * dy, yaw
