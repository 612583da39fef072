"""Path following with chained primitives (docs/path-following.md): one Drake simulation over
the whole path, the robot never reset between primitives.  Uses the one
Evaluator (its diagram gains a DirectionSelector) and writes the metrics,
trajectory and plot of a `bsdrake follow` run.
"""

from __future__ import annotations

import csv
import dataclasses
import io
import math
from collections import Counter
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from bsdrake.core import portable_math
from bsdrake.core.scenario import Scenario
from bsdrake.evaluation.evaluator import Evaluator, Trajectory
from bsdrake.following.direction_selector import DirectionSelector
from bsdrake.following.paths import REPERTOIRE_RULES, TRIAL_RULES, PathSpec
from bsdrake.library.damage_maps import DamageMap, DamageMaps, library_damage_maps
from bsdrake.library.move_maps import MoveMap, library_move_maps
from bsdrake.library.primitives import Primitive


@dataclasses.dataclass
class FollowResult:
    reached: bool
    stop_reason: str
    selection: str  # the rule that chose the primitives
    final_error_mm: float
    max_cross_track_mm: float
    rms_cross_track_mm: float
    # At the decision points only (the robot at rest, HOME): where each step
    # lands, without the swing of the body within a step.
    max_step_end_cross_track_mm: float
    transitions: int
    primitives_used: dict[str, int]
    steps: int
    # Steps the adaptive rule took to get unstuck (not to advance by prediction).
    recoveries: int
    # Rotation primitives the heading rule played.
    turns: int
    # Alternatives the recovery rule tried, outside the library in use (0 under the other rules).
    trials: int
    # The damage map the recovery rule diagnosed and walked with at the end
    # ("" none), and the step it was diagnosed at (-1 none).
    diagnosis: str
    diagnosed_at_step: int
    faults: int
    sim_time_s: float
    path_length_mm: float
    # The heading at the end [deg, (-180, 180]], and its error against the
    # path's end_heading_deg (None when the path sets none).
    final_heading_deg: float
    final_heading_error_deg: float | None

    def to_json(self) -> dict:
        return dataclasses.asdict(self)


def path_metrics(path: PathSpec, xy: np.ndarray) -> tuple[float, float, float]:
    """(final error, max and RMS cross-track deviation) in mm over a trajectory."""
    deviation = path.cross_track_mm(xy)
    final = portable_math.norm2(xy[-1] - path.end) * 1000.0
    return final, float(deviation.max()), math.sqrt(portable_math.mean(deviation * deviation))


class PathFollower:
    """A reusable diagram (plant, machines, sequencer, selector) for one path."""

    def __init__(
        self,
        scenario: Scenario,
        path: PathSpec,
        library: Sequence[Primitive],
        meshcat=None,
        repertoire: Sequence[Primitive] = (),
        damage_maps: Sequence[DamageMap] | DamageMaps = (),
        move_maps: Sequence[MoveMap] = (),
    ):
        self.path, self.library = path, list(library)
        # What the selector chooses among: the library, the repertoire, and the trial rule's maps.
        self.candidates = self.library + (list(repertoire) if path.selection in REPERTOIRE_RULES else [])
        if path.selection in TRIAL_RULES:
            self.candidates += [p for m in move_maps for p in m.cells]
        self.evaluator = Evaluator(
            scenario,
            program_source=lambda robot: DirectionSelector(
                path, self.library, robot, scenario.sensing, repertoire, damage_maps, move_maps
            ),
            meshcat=meshcat,
        )
        self.selector = self.evaluator.robot.direction_selector

    def run(self) -> tuple[FollowResult, Trajectory, list]:
        ev = self.evaluator
        ev.reset()
        selector_context = self.selector.GetMyMutableContextFromRoot(ev.context)
        self.selector.enable(selector_context)
        per_primitive = ev.max_duration(ev.scenario.fitness.n_max)
        ev.simulator.Initialize()
        ev.simulator.AdvanceTo((self.path.max_primitives + 1) * per_primitive)
        trajectory = ev.trajectory()
        finished, reason, faults = self.selector.outcome(selector_context)
        diagnosed, diagnosed_at = self.selector.diagnosis(selector_context)
        decisions = self.selector.decisions(selector_context)
        log = self.selector.decision_log(selector_context)
        chosen = [d[0] for d in decisions if d[0] >= 0]
        counts = Counter(self.candidates[i].name for i in chosen)
        final, max_dev, rms_dev = path_metrics(self.path, trajectory.xy)
        heading = math.degrees(math.remainder(float(trajectory.yaw[-1]), 2 * math.pi))
        result = FollowResult(
            reached=finished and reason == "reached",
            stop_reason=reason if finished else "time_limit",
            selection=self.path.selection,
            final_error_mm=final,
            max_cross_track_mm=max_dev,
            rms_cross_track_mm=rms_dev,
            max_step_end_cross_track_mm=float(
                self.path.cross_track_mm(np.array([d[1:3] for d in decisions])).max()
            ),
            transitions=int(ev.sequencer_state().transitions),
            primitives_used={p.name: counts.get(p.name, 0) for p in self.library},
            steps=len(chosen),
            recoveries=sum(row["reason"] == "recover" for row in log),
            turns=sum(row["reason"] == "turn" for row in log),
            trials=len({row["index"] for row in log if not row["from_library"]}),
            diagnosis=diagnosed or "",
            diagnosed_at_step=-1 if diagnosed_at is None else diagnosed_at,
            faults=int(faults),
            sim_time_s=float(ev.context.get_time()),
            path_length_mm=self.path.length * 1000.0,
            final_heading_deg=heading,
            final_heading_error_deg=None
            if self.path.end_heading_deg is None
            else math.degrees(math.remainder(math.radians(heading - self.path.end_heading_deg), 2 * math.pi)),
        )
        return result, trajectory, log


def trajectory_csv(trajectory: Trajectory, path: PathSpec) -> str:
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(["t_s", "x_m", "y_m", "yaw_rad", "cross_track_mm"])
    deviation = path.cross_track_mm(trajectory.xy)
    for t, (x, y), yaw, d in zip(trajectory.t, trajectory.xy, trajectory.yaw, deviation, strict=True):
        writer.writerow([f"{t:.4f}", repr(float(x)), repr(float(y)), repr(float(yaw)), repr(float(d))])
    return buffer.getvalue()


def plot_decisions(log: list[dict]) -> list[tuple[int, float, float, float]]:
    """(index, x, y, heading) of each decision point, as the plots take them."""
    return [(row["index"], row["x_m"], row["y_m"], row["heading_rad"]) for row in log]


def write_follow_outputs(
    out: Path,
    result: FollowResult,
    trajectory: Trajectory,
    log: list[dict],
    path: PathSpec,
    library: Sequence[Primitive],
    library_size: int | None = None,
) -> list[Path]:
    from bsdrake.core.atomic import write_json_atomic, write_text_atomic
    from bsdrake.output.plots import follow_plot

    out = Path(out)
    write_json_atomic(out / "result.json", result.to_json())
    write_text_atomic(out / "trajectory.csv", trajectory_csv(trajectory, path))
    decision_rows = [
        {"primitive": library[row["index"]].name if row["index"] >= 0 else None, **row} for row in log
    ]
    write_json_atomic(out / "decisions.json", decision_rows)
    plots = follow_plot(
        {f"chained primitives ({path.selection} rule)": (trajectory.xy, plot_decisions(log))},
        path,
        library,
        out / "follow",
        f"{path.name}: centre of the robot over the path",
        library_size,
    )
    return [out / "result.json", out / "trajectory.csv", out / "decisions.json", *plots]


def check_end_heading(path: PathSpec, library: Sequence[Primitive], path_file, library_file) -> None:
    """A path that asks for an end heading is followed only by a rule that
    turns, with a library that has turns: else the run would end off the
    heading and report it reached. One line naming the path, or the library."""
    from bsdrake.core.errors import UserError
    from bsdrake.following.paths import TURNING_RULES

    if path.end_heading_deg is None:
        return
    if path.selection not in TURNING_RULES:
        raise UserError(
            f"{path_file}: end_heading_deg = {path.end_heading_deg:g}: the {path.selection} rule does not "
            f"turn; follow it with --selection {' or '.join(TURNING_RULES)}"
        )
    if not any(p.rotation for p in library):
        raise UserError(
            f"{library_file}: no turns (rotation primitives), and {path_file} asks for "
            f"end_heading_deg = {path.end_heading_deg:g}; choose a library with turns"
        )


def follow_task(
    evaluator: Evaluator,
    path_file: str,
    library_file: str,
    selection: str | None,
    scenario_data: dict | None = None,
) -> dict:
    """One `bsdrake follow` as a back-end task (bsdrake.search.executors): the path
    and library are read in the worker, which builds the path's own diagram,
    for the worker's scenario or, given, another one (a world's)."""
    from bsdrake.core.scenario import scenario_from_dict
    from bsdrake.following.paths import load_path

    s = evaluator.scenario if scenario_data is None else scenario_from_dict(scenario_data, "<world>")
    path = load_path(path_file)
    if selection:
        path = dataclasses.replace(path, selection=selection)
    library, repertoire, maps = load_primitives(library_file, s)
    move_maps = library_move_maps(library_file, s) if path.selection in TRIAL_RULES else []
    follower = PathFollower(s, path, library, repertoire=repertoire, damage_maps=maps, move_maps=move_maps)
    result, trajectory, log = follower.run()
    return {"result": result.to_json(), "xy": trajectory.xy.tolist(), "decisions": log}


def following_systems_dot(scenario: Scenario) -> str:
    """The systems diagram path following builds (the direction selector
    wired to the sequencer and the plant), as Graphviz.  A line and a
    one-primitive library stand in: neither shows in the diagram."""
    from bsdrake.following.paths import path_from_data
    from bsdrake.output.diagram_svg import systems_dot

    line = {"path": {"type": "line", "length": 0.1, "heading_deg": 0.0}, "selection": "recovery"}
    step = Primitive(0.0, ("7" * scenario.module_count,), 20.0, 0.0, 0.0)
    follower = PathFollower(scenario, path_from_data(line, "<diagram>"), [step])
    return systems_dot(follower.evaluator.robot.diagram)


def load_primitives(library_file, scenario: Scenario) -> tuple[list[Primitive], list[Primitive], DamageMaps]:
    """A library file's primitives, its repertoire and the damage maps it
    names (the last two for the recovery rule)."""
    from bsdrake.library.primitives import load_library, load_repertoire

    s = scenario
    shape = (s.module_count, s.fitness.n_max, s.states.levels)
    maps = library_damage_maps(library_file, s.robot.legs, s.robot.modules_per_leg)
    return load_library(library_file, *shape), load_repertoire(library_file, *shape), maps
