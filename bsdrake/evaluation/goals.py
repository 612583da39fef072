"""What a primitive is evolved to do: move 2 cm in a compass direction
(paper section 3), or turn on the spot clockwise or counter-clockwise (the
paper's proposed future work, section 5).

A goal names a run (its folder, its progress label, its random stream) and
says how its fitness is scored; everything else (the GA, encoding,
sequencer, run folders, resume) is the same for both kinds.
"""

from __future__ import annotations

import dataclasses
from typing import ClassVar

from bsdrake.core.errors import UserError

ROTATIONS = ("ccw", "cw")


@dataclasses.dataclass(frozen=True)
class Translation:
    """Move `target_distance_mm` in direction `direction_deg` (0 = +x, CCW positive)."""

    direction_deg: float
    kind: ClassVar[str] = "translation"

    @property
    def label(self) -> str:
        return f"{self.direction_deg:5.1f} deg"

    @property
    def name(self) -> str:
        return f"{self.direction_deg:g} deg"

    @property
    def folder(self) -> str:
        return f"direction_{int(round(self.direction_deg)):03d}"

    @property
    def rng_tag(self) -> int:
        return int(round(self.direction_deg * 1000)) % (2**32)

    def run_info(self) -> dict:
        return {"direction_deg": self.direction_deg}

    def mirrored(self) -> Translation:
        """The goal mirrored about the x axis (bsdrake.robot.symmetry)."""
        return Translation(float((-self.direction_deg) % 360.0))


@dataclasses.dataclass(frozen=True)
class Rotation:
    """Turn by rotation.target_deg about the body centre: "ccw" (positive yaw) or "cw"."""

    sense: str
    kind: ClassVar[str] = "rotation"

    def __post_init__(self):
        if self.sense not in ROTATIONS:
            raise UserError(f"unknown rotation {self.sense!r} (known: {', '.join(ROTATIONS)})")

    @property
    def sign(self) -> float:
        return 1.0 if self.sense == "ccw" else -1.0

    @property
    def label(self) -> str:
        return f"{self.sense:>5}"

    @property
    def name(self) -> str:
        return self.sense

    @property
    def folder(self) -> str:
        return f"rotation_{self.sense}"

    @property
    def rng_tag(self) -> int:
        # Outside the tags of translations (direction x 1000 for 0..360 deg).
        return 2**32 - 1 - ROTATIONS.index(self.sense)

    def run_info(self) -> dict:
        return {"rotation": self.sense}

    def mirrored(self) -> Rotation:
        return Rotation("cw" if self.sense == "ccw" else "ccw")


Goal = Translation | Rotation


def goal_of(value: float | Goal) -> Goal:
    """A goal from a goal or a bare direction in degrees (the common case)."""
    if isinstance(value, Translation | Rotation):
        return value
    return Translation(float(value))


def goal_from_run_info(info: dict) -> Goal:
    """Inverse of Goal.run_info (run.json); raises KeyError/ValueError on junk."""
    if "rotation" in info:
        return Rotation(str(info["rotation"]))
    return Translation(float(info["direction_deg"]))
