"""Paths for the robot to follow, in metres, and their geometry (pure).

A path file is YAML:

    path: {type: line, length: 0.2, heading_deg: 0}
    path: {type: polyline, points: [[0, 0], [0.1, 0], [0.1, 0.1]]}
    path: {type: arc, radius: 0.15, sweep_deg: 90}      # starts at the origin heading +x
    path: {type: samples, points: [[x, y], ...]}        # any sampled curve
    end_tolerance_mm: 10        # optional: "reached" within this of the end
    max_primitives: 200         # optional: give up after this many steps
    selection: adaptive         # optional: the selector's rule, paper (default) or adaptive
    end_heading_deg: 90         # optional: the heading to end with (rule `heading`)

A path whose end is its start (a full circle, a closed polyline) is walked
round: progress is measured along the path, never as the distance to the end.

Every path becomes a polyline; distances along it (arc length s) and from
it (cross-track) are what the direction selector and the metrics use.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path as FilePath

import numpy as np

from bsdrake.core import portable_math
from bsdrake.core.errors import MISSING, ConfigError
from bsdrake.core.typed_yaml import read_yaml_mapping

# The selection rules a path file may name (bsdrake.following.rules implements each).
RULES = ("paper", "adaptive", "heading", "recovery", "map", "trial", "safe")
# The rules that control the heading, and so can end a path at its end_heading_deg.
TURNING_RULES = ("heading", "map", "trial", "safe")
# The rules that choose among the library's repertoire too.
REPERTOIRE_RULES = ("recovery", "map", "trial", "safe")
# The rules of trial and error on the map of moves and the maps of damaged robots.
TRIAL_RULES = ("trial", "safe")
ARC_SAMPLES_PER_RADIAN = 40
# The stretch of path searched around the robot's progress [m]: more than
# two 2 cm steps ahead, one behind.
SEARCH_AHEAD_M = 0.06
SEARCH_BEHIND_M = 0.03


@dataclasses.dataclass(frozen=True)
class PathSpec:
    """A path as a polyline, with the stopping rules that go with it."""

    points: np.ndarray  # (n, 2) [m]
    end_tolerance_m: float = 0.01
    max_primitives: int = 200
    name: str = "path"
    selection: str = "paper"  # the selector's rule, one of RULES
    end_heading_deg: float | None = None  # the heading to end with [deg], if any

    def __post_init__(self):
        pts = np.asarray(self.points, dtype=float)
        object.__setattr__(self, "points", pts)
        seg = np.diff(pts, axis=0)
        object.__setattr__(self, "_lengths", portable_math.row_norm2(seg))
        object.__setattr__(self, "_cumulative", np.concatenate([[0.0], np.cumsum(self._lengths)]))

    @property
    def length(self) -> float:
        return float(self._cumulative[-1])

    @property
    def end(self) -> np.ndarray:
        return self.points[-1]

    def project(self, xy, near_s: float | None = None) -> tuple[float, float]:
        """(s, d): arc length of the closest point on the path, and the
        unsigned distance to it (the cross-track deviation).

        The first segment extends backwards as a ray, so a point behind the
        start has s < 0 and progress toward the start still counts.  The end
        does not extend: past it nothing advances, so the robot stops there
        instead of walking on along the last segment's direction.

        With `near_s`, only the stretch of path from SEARCH_BEHIND_M before
        to SEARCH_AHEAD_M after arc length near_s is searched: progress is
        measured along the path, so a closed path is walked round (its end is
        its start) and a spiral's inner turn is not mistaken for its outer one."""
        p = np.asarray(xy, dtype=float)
        a, b = self.points[:-1], self.points[1:]
        seg = b - a
        lengths = np.maximum(self._lengths, 1e-15)
        lengths2 = np.maximum(portable_math.row_dot2(seg, seg), 1e-30)
        low = np.zeros(len(seg))
        high = np.ones(len(seg))
        low[0] = -np.inf
        usable = np.ones(len(seg), dtype=bool)
        if near_s is not None:
            lo, hi = near_s - SEARCH_BEHIND_M, near_s + SEARCH_AHEAD_M
            start = self._cumulative[:-1]
            low = np.maximum(low, (lo - start) / lengths) if lo > 0 else low
            high = np.minimum(high, (hi - start) / lengths)
            # (the first segment's ray behind the start is always in reach)
            usable = (high >= low) & (low <= 1) & ((high >= 0) | (np.arange(len(seg)) == 0))
        t = np.clip(portable_math.row_dot2(p - a, seg) / lengths2, low, high)
        closest = a + t[:, None] * seg
        distances = np.where(usable, portable_math.row_norm2(closest - p), np.inf)
        k = int(np.argmin(distances))
        return float(self._cumulative[k] + t[k] * self._lengths[k]), float(distances[k])

    def point_at(self, s: float) -> np.ndarray:
        """The point at arc length s, clamped to the path."""
        s = min(max(s, 0.0), self.length)
        k = min(int(np.searchsorted(self._cumulative, s, side="right")) - 1, len(self._lengths) - 1)
        t = (s - self._cumulative[k]) / max(self._lengths[k], 1e-15)
        return self.points[k] + t * (self.points[k + 1] - self.points[k])

    def is_reached(self, xy, s: float) -> bool:
        """At the end: within end_tolerance of the end point, having come
        (along the path) to within end_tolerance of its length."""
        return (
            s >= self.length - self.end_tolerance_m
            and portable_math.norm2(np.asarray(xy) - self.end) <= self.end_tolerance_m
        )

    @property
    def closed(self) -> bool:
        return portable_math.norm2(self.points[-1] - self.points[0]) <= self.end_tolerance_m

    def track(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(s, d) [m] of each point of a trajectory, the closest point tracked
        along the path from the start (see `project`)."""
        s, out = 0.0, []
        for p in np.asarray(xy):
            s, d = self.project(p, near_s=s)
            out.append((s, d))
        track = np.array(out).reshape(-1, 2)
        return track[:, 0], track[:, 1]

    def cross_track_mm(self, xy: np.ndarray) -> np.ndarray:
        """Distance [mm] of each point of a trajectory from the path."""
        return self.track(xy)[1] * 1000.0


def _number(value, source: str, key: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ConfigError(source, key, value, "expected a finite number")
    return float(value)


def _points(value, source: str, key: str) -> np.ndarray:
    if not isinstance(value, list):
        raise ConfigError(source, key, value, "expected a list of [x, y] points")
    pts = []
    for i, p in enumerate(value):
        if not isinstance(p, list) or len(p) != 2:
            raise ConfigError(source, f"{key}[{i}]", p, "expected [x, y]")
        pts.append([_number(p[0], source, f"{key}[{i}][0]"), _number(p[1], source, f"{key}[{i}][1]")])
    if len(pts) < 2:
        raise ConfigError(source, key, value, "a path needs at least 2 points")
    return np.array(pts)


def path_from_data(data: dict, source: str) -> PathSpec:
    """Build a PathSpec from a parsed path file; errors name file, key, value."""
    known = {"path", "end_tolerance_mm", "max_primitives", "selection", "end_heading_deg"}
    for key in data:
        if key not in known:
            raise ConfigError(source, str(key), data[key], f"unknown key (known: {', '.join(sorted(known))})")
    spec = data.get("path")
    if not isinstance(spec, dict):
        raise ConfigError(source, "path", spec, "expected a mapping with a type")
    kind = spec.get("type")
    fields = {
        "line": {"length", "heading_deg"},
        "polyline": {"points"},
        "arc": {"radius", "sweep_deg"},
        "samples": {"points"},
    }
    if kind not in fields:
        raise ConfigError(source, "path.type", kind, "must be line, polyline, arc or samples")
    for key in spec:
        if key != "type" and key not in fields[kind]:
            raise ConfigError(source, f"path.{key}", spec[key], f"unknown key for a {kind} path")
    for key in fields[kind]:
        if key not in spec and not (kind == "line" and key == "heading_deg"):
            raise ConfigError(source, f"path.{key}", MISSING, f"missing (needed by a {kind} path)")
    if kind == "line":
        length = _number(spec["length"], source, "path.length")
        heading = math.radians(_number(spec.get("heading_deg", 0.0), source, "path.heading_deg"))
        if length <= 0:
            raise ConfigError(source, "path.length", length, "must be > 0")
        points = np.array([[0.0, 0.0], [length * math.cos(heading), length * math.sin(heading)]])
    elif kind == "arc":
        radius = _number(spec["radius"], source, "path.radius")
        sweep = math.radians(_number(spec["sweep_deg"], source, "path.sweep_deg"))
        if radius <= 0:
            raise ConfigError(source, "path.radius", radius, "must be > 0")
        if sweep == 0:
            raise ConfigError(source, "path.sweep_deg", spec["sweep_deg"], "must not be 0")
        n = max(2, int(abs(sweep) * ARC_SAMPLES_PER_RADIAN) + 1)
        angles = np.linspace(0.0, sweep, n)
        sign = 1.0 if sweep > 0 else -1.0  # left (counter-clockwise) for positive sweeps
        points = np.array(
            [[radius * math.sin(abs(a)), sign * radius * (1.0 - math.cos(a))] for a in angles.tolist()]
        )
    else:
        points = _points(spec["points"], source, "path.points")
    tolerance = _number(data.get("end_tolerance_mm", 10.0), source, "end_tolerance_mm")
    if tolerance <= 0:
        raise ConfigError(source, "end_tolerance_mm", tolerance, "must be > 0")
    max_primitives = data.get("max_primitives", 200)
    if isinstance(max_primitives, bool) or not isinstance(max_primitives, int) or max_primitives < 1:
        raise ConfigError(source, "max_primitives", max_primitives, "must be an integer >= 1")
    selection = data.get("selection", "paper")
    if selection not in RULES:
        raise ConfigError(source, "selection", selection, f"must be {', '.join(RULES[:-1])} or {RULES[-1]}")
    end_heading = data.get("end_heading_deg")
    if end_heading is not None:
        end_heading = _number(end_heading, source, "end_heading_deg")
    spec_out = PathSpec(
        points, tolerance / 1000.0, max_primitives, FilePath(source).stem, selection, end_heading
    )
    if spec_out.length <= 1e-9:
        raise ConfigError(source, "path", spec, "has zero length")
    return spec_out


def load_path(path: FilePath | str) -> PathSpec:
    return path_from_data(read_yaml_mapping(FilePath(path)), str(path))
