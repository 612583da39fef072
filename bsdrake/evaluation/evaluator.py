"""The one fitness evaluator: build the diagram once, reset, simulate, score.

Every fitness, trajectory and table in bsdrake comes from here: Drake's
Simulator on the real MultibodyPlant with contact.  The diagram is built
once per evaluator (per worker process) and reset between evaluations,
because rebuilding costs time and Python LeafSystems leak when diagrams are
rebuilt in a loop (Drake issues 23161, 23930).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

import numpy as np
from pydrake.math import RigidTransform
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import Context

from bsdrake.core.planar import yaw_of_quaternion
from bsdrake.core.scenario import Scenario, commanded_modules
from bsdrake.evaluation.fitness import FitnessTerms, fitness_terms, move_terms, rotation_terms
from bsdrake.evaluation.goals import Goal, Rotation, goal_of
from bsdrake.evaluation.record import EvaluationRecord
from bsdrake.robot import fsm
from bsdrake.robot.diagram import Obstacle, ProgramSourceFactory, RobotDiagram, build_robot_diagram
from bsdrake.robot.encoding import chromosome_from_hex, chromosome_to_hex
from bsdrake.robot.systems.servo_references import set_reference

# How long the robot is left to settle under gravity before the first run.
PREROLL_SECONDS = 0.5
# Servo frames between one chained program's DONE and the next one's start.
CHAIN_GAP_FRAMES = 2


@dataclasses.dataclass
class Trajectory:
    """The logged run: time and body pose at every plant step."""

    t: np.ndarray  # (n,)
    xy: np.ndarray  # (n, 2) [m]
    yaw: np.ndarray  # (n,) [rad]
    joint_q: np.ndarray  # (n, modules) [rad]

    def plays(self, starts: Sequence[float]) -> list[Trajectory]:
        """The run cut where each play started (fitness.plays), each later
        play moved into the frame of its first sample; the first play is
        the run from the origin as it stands."""
        if len(starts) <= 1:
            return [self]
        cuts = [int(np.searchsorted(self.t, s)) for s in starts[1:]]
        bounds = list(zip([0, *cuts], [*cuts, len(self.t)], strict=True))
        out = [self._slice(0, bounds[0][1])]
        for lo, hi in bounds[1:]:
            if hi == lo:  # a play that never logged a sample (a solver failure stops earlier)
                continue
            yaw0 = float(self.yaw[lo])
            c, s = math.cos(yaw0), math.sin(yaw0)
            rel = self.xy[lo:hi] - self.xy[lo]
            xy = np.column_stack([c * rel[:, 0] + s * rel[:, 1], -s * rel[:, 0] + c * rel[:, 1]])
            out.append(dataclasses.replace(self._slice(lo, hi), xy=xy))
        return out

    def _slice(self, lo: int, hi: int) -> Trajectory:
        return Trajectory(self.t[lo:hi], self.xy[lo:hi], self.yaw[lo:hi], self.joint_q[lo:hi])

    @property
    def yaw_change_deg(self) -> float:
        return float(math.degrees(self.yaw[-1] - self.yaw[0]))

    def end_move(self) -> tuple[float, float, float]:
        """Where the play ended in its own frame: dx [mm], dy [mm], yaw change [deg]."""
        return float(self.xy[-1, 0] * 1000.0), float(self.xy[-1, 1] * 1000.0), self.yaw_change_deg


class Evaluator:
    """Simulates chromosomes on one reusable diagram.

    The robot starts every evaluation from the same state: at rest on the
    ground at the origin, heading 0, all modules HOME (found once by letting
    the robot settle for PREROLL_SECONDS, then moving it back to the origin).
    """

    def __init__(
        self,
        scenario: Scenario,
        obstacles: Sequence[Obstacle] = (),
        log_trace: bool = False,
        log_setpoints: bool = False,
        program_source: ProgramSourceFactory | None = None,
        meshcat=None,
    ):
        self.scenario = scenario
        self._commanded = np.asarray(commanded_modules(scenario), dtype=bool)
        self.robot: RobotDiagram = build_robot_diagram(
            scenario,
            obstacles,
            log_trace=log_trace,
            log_setpoints=log_setpoints,
            program_source=program_source,
            meshcat=meshcat,
        )
        self.simulator = Simulator(self.robot.diagram)
        self.context = self.simulator.get_mutable_context()
        self._initial = self._settled_initial_context()
        self._played_after = [
            chromosome_from_hex(c, self.module_count, 1, len(c), scenario.states.levels)
            for c in scenario.fitness.played_after
        ]

    @property
    def module_count(self) -> int:
        return self.scenario.module_count

    def _settled_initial_context(self) -> Context:
        r, diagram, plant = self.robot, self.robot.diagram, self.robot.plant
        context = self.context
        diagram.SetDefaultContext(context)
        plant_context = plant.GetMyMutableContextFromRoot(context)
        q = plant.GetPositions(plant_context)
        q[r.joint_q_indices] = r.start_angles
        plant.SetPositions(plant_context, q)
        body = plant.GetBodyByName("body")
        plant.SetFreeBodyPose(
            plant_context, body, RigidTransform([0.0, 0.0, self.scenario.robot.body_thickness / 2])
        )
        set_reference(r.servo_references, context, r.home_angles)
        self.simulator.Initialize()
        self.simulator.AdvanceTo(PREROLL_SECONDS)
        pose = plant.EvalBodyPoseInWorld(plant_context, body)
        plant.SetFreeBodyPose(plant_context, body, RigidTransform([0.0, 0.0, pose.translation()[2]]))
        initial = context.Clone()
        initial.SetTime(0.0)
        return initial

    def initial_plant_state(self) -> np.ndarray:
        """The plant's [q; v] every evaluation starts from."""
        plant = self.robot.plant
        return plant.GetPositionsAndVelocities(plant.GetMyContextFromRoot(self._initial)).copy()

    def reset(self) -> None:
        """Put the diagram back in the initial state (time 0, HOME, at rest)."""
        self.context.SetTimeStateAndParametersFrom(self._initial)
        loggers = [self.robot.state_logger, *self.robot.trace_loggers.values()]
        for logger in loggers:
            if logger is not None:
                logger.FindMutableLog(self.context).Clear()

    def max_duration(self, n_states: int) -> float:
        c = self.scenario.controller
        timing = fsm.SequencerTiming(c.step_timeout, c.rest_duration, c.rest_timeout)
        return fsm.worst_case_duration(n_states + 1, timing, c.servo_frame_period)

    def start_program(self, chromosome: Sequence[fsm.RobotState]) -> None:
        """Reset and load `chromosome` into the sequencer, ready to simulate."""
        self.reset()
        self.robot.sequencer.load_program(
            self.robot.sequencer.GetMyMutableContextFromRoot(self.context), chromosome
        )
        self.simulator.Initialize()

    def run_program(self, chromosome: Sequence[fsm.RobotState]) -> list[str]:
        """Reset and play `chromosome`; returns the faults (solver failures too)."""
        self.start_program(chromosome)
        try:
            self.simulator.AdvanceTo(self.max_duration(len(chromosome)))
        except RuntimeError as e:
            return [f"solver_failure: {str(e).splitlines()[0][:200]}"]
        machine = self.robot.sequencer.machine(self.robot.sequencer.GetMyContextFromRoot(self.context))
        faults = list(machine.faults)
        if machine.phase is not fsm.SequencerPhase.DONE:
            faults.append("not_done")
        return faults

    def body_pose(self) -> tuple[float, float, float]:
        """The body's (x [m], y [m], yaw [rad]) now."""
        plant = self.robot.plant
        x = plant.GetPositions(plant.GetMyContextFromRoot(self.context))
        q = x[self.robot.body_q_start : self.robot.body_q_start + 7]
        return float(q[4]), float(q[5]), float(yaw_of_quaternion(q[:4]))

    def play_chain(
        self, programs: Sequence[Sequence[fsm.RobotState]]
    ) -> tuple[list[tuple[float, float, float]], list[list[str]]]:
        """Reset, then play `programs` back to back in one simulation, never
        resetting between them, as path following does: each starts
        CHAIN_GAP_FRAMES servo frames after the previous one is DONE (the
        frames the direction selector and the sequencer take to pass on a
        request).  Returns the body pose before the first program and after
        each, and each program's faults; stops early on a solver failure."""
        poses, faults, _, _ = self._play_back_to_back(programs)
        return poses, faults

    def play_chain_with_postures(
        self, programs: Sequence[Sequence[fsm.RobotState]]
    ) -> tuple[list, list, list]:
        """play_chain's poses and faults, and the posture each program leaves (`end_posture`)."""
        poses, faults, _, postures = self._play_back_to_back(programs, with_postures=True)
        return poses, faults, postures

    def end_posture(self) -> tuple[float, int]:
        """(largest joint angle off HOME [rad], touch pads reading contact) now:
        a robot back at HOME has both near zero; a leg caught in another
        leaves a joint off HOME and pads pressed together."""
        plant = self.robot.plant
        q = plant.GetPositions(plant.GetMyContextFromRoot(self.context))[self.robot.joint_q_indices]
        touch = self.robot.touch_sensors
        pads = touch.GetOutputPort("touch").Eval(touch.GetMyContextFromRoot(self.context))
        return float(np.abs(q - self.robot.home_angles).max()), int(np.count_nonzero(pads))

    def _play_back_to_back(
        self, programs: Sequence[Sequence[fsm.RobotState]], with_postures: bool = False
    ) -> tuple[list, list, list, list]:
        """play_chain, the time each program was loaded at and, `with_postures`,
        the posture each left (not for the GA's repeated plays)."""
        frame = self.scenario.controller.servo_frame_period
        poses, faults, starts, postures = [], [], [], []
        for k, program in enumerate(programs):
            if k == 0:
                self.start_program(program)
                poses.append(self.body_pose())
            else:
                self.simulator.AdvanceTo(self.context.get_time() + CHAIN_GAP_FRAMES * frame)
                sequencer_context = self.robot.sequencer.GetMyMutableContextFromRoot(self.context)
                self.robot.sequencer.load_program(sequencer_context, program)
                self.simulator.Initialize()
            starts.append(float(self.context.get_time()))
            try:
                self.simulator.AdvanceTo(self.context.get_time() + self.max_duration(len(program)))
            except RuntimeError as e:
                faults.append([f"solver_failure: {str(e).splitlines()[0][:200]}"])
                break
            machine = self.sequencer_state()
            faults.append(
                list(machine.faults) + ([] if machine.phase is fsm.SequencerPhase.DONE else ["not_done"])
            )
            poses.append(self.body_pose())
            if with_postures:
                postures.append(self.end_posture())
        return poses, faults, starts, postures

    def _run_plays(
        self, chromosome: Sequence[fsm.RobotState], plays: int
    ) -> tuple[list[str], list[float], list[int]]:
        """Play `chromosome` `plays` times back to back (fitness.plays), then
        once after each of fitness.played_after; the faults of every program,
        prefixed by its number after the first, the program start times and
        which programs are the candidate's (the plays to score)."""
        after = self._played_after
        if plays == 1 and not after:
            return self.run_program(chromosome), [0.0], [0]
        programs = [chromosome] * plays + [p for lead in after for p in (lead, chromosome)]
        scored = list(range(plays)) + [plays + 2 * k + 1 for k in range(len(after))]
        _, per_play, starts, _ = self._play_back_to_back(programs)
        faults = [x if k == 0 else f"play{k + 1}:{x}" for k, play in enumerate(per_play) for x in play]
        if len(per_play) < len(programs) and not any("solver_failure" in x for x in faults):
            faults.append("solver_failure: a play did not run")
        return faults, starts, scored

    def trajectory(self) -> Trajectory:
        """The last run's logged trajectory."""
        log = self.robot.state_logger.FindLog(self.context)
        data = log.data()
        start = self.robot.body_q_start
        joint_q = data[self.robot.joint_q_indices, :].T
        return Trajectory(
            t=log.sample_times().copy(),
            xy=data[start + 4 : start + 6, :].T.copy(),
            yaw=yaw_of_quaternion(data[start : start + 4, :].T),
            joint_q=joint_q.copy(),
        )

    def modules_off_home(self, joint_q: np.ndarray) -> int:
        """How many modules a command could bring HOME (not limp, not locked)
        are further than the settle tolerance from it."""
        tolerance = self.scenario.controller.settle_angle_tolerance
        off = np.abs(joint_q - self.robot.home_angles) > tolerance
        return int(np.count_nonzero(off & self._commanded))

    def sequencer_state(self) -> fsm.SequencerState:
        return self.robot.sequencer.machine(self.robot.sequencer.GetMyContextFromRoot(self.context))

    def unsettled_modules(self) -> np.ndarray:
        """Per module, the steps of the program just played that timed out with it unsettled."""
        sequencer = self.robot.sequencer
        return sequencer.GetOutputPort("unsettled_modules").Eval(sequencer.GetMyContextFromRoot(self.context))

    def module_states(self) -> list[fsm.ModuleState]:
        states: list[fsm.ModuleState] = []
        for system in self.robot.module_machines:
            states += system.machines(system.GetMyContextFromRoot(self.context))
        return states

    def evaluate(self, chromosome: Sequence[fsm.RobotState], goal: float | Goal) -> EvaluationRecord:
        """Simulate one chromosome and score it for a goal: a direction in
        degrees or a Translation (eq. 4), or a Rotation (fitness.rotation_terms)."""
        goal = goal_of(goal)
        f = self.scenario.fitness
        faults, starts, scored_plays = self._run_plays(chromosome, f.plays)
        failed = any("solver_failure" in x for x in faults)
        machine = self.sequencer_state()
        rotation = goal.sense if isinstance(goal, Rotation) else None
        common = dict(
            direction_deg=None if rotation else float(goal.direction_deg),
            rotation=rotation,
            chromosome=chromosome_to_hex(chromosome),
            n_states=len(chromosome),
            n_excess=len(chromosome) - f.n_min,  # eq. (7); fitness_terms agrees
            transitions=int(machine.transitions),
            sim_time_s=float(self.context.get_time()),
            faults=faults,
            failed=failed,
        )
        trajectory = self.trajectory()
        if failed or len(trajectory.t) == 0 or not np.all(np.isfinite(trajectory.xy)):
            nan = float("nan")
            return EvaluationRecord(
                fitness=float(f.failure_fitness),
                d_path_mm=nan,
                d_target_mm=nan,
                n_off_home=self.module_count,
                dx_mm=nan,
                dy_mm=nan,
                yaw_deg=nan,
                d_swing_mm=nan,
                **{**common, "failed": True},
            )
        cut = trajectory.plays(starts)  # one per program: only a solver failure leaves one unlogged
        plays = [cut[k] for k in scored_plays]
        scored = [(self._score_play(p, goal, len(chromosome)), p) for p in plays]
        if f.plays_score == "mean":
            terms, move = _mean_play(scored)
        else:
            terms, play = max(scored, key=lambda pair: pair[0].objective)  # the worst play
            move = play.end_move()
        return EvaluationRecord(
            fitness=terms.fitness,
            d_path_mm=terms.d_path_mm,
            d_target_mm=terms.d_target_mm,
            n_off_home=terms.n_off_home,
            dx_mm=move[0],
            dy_mm=move[1],
            yaw_deg=move[2],
            d_swing_mm=terms.d_swing_mm,
            objective=terms.objective if f.swing_weight > 0 else None,
            **common,
        )

    def measure_move(self, chromosome: Sequence[fsm.RobotState]) -> dict:
        """The move of one play, HOME to HOME, for the map of moves (ours):
        played from the initial posture, then again `fitness.plays` - 1
        times after itself and once after each of `fitness.played_after`.
        Its move is the median of the plays after others (what a path
        plays), and its F is eq. (4) toward that move, worst over those
        plays (fitness.move_terms); the quality adds map.swing_weight x the
        swing beyond map.swing_free_mm. Plain data, so that workers ship it."""
        f, m = self.scenario.fitness, self.scenario.map
        faults, starts, scored_plays = self._run_plays(chromosome, max(2, f.plays))
        trajectory = self.trajectory()
        out = {
            "chromosome": chromosome_to_hex(chromosome),
            "faults": faults,
            "sim_time_s": float(self.context.get_time()),
        }
        failed = any("solver_failure" in x for x in faults) or not np.all(np.isfinite(trajectory.xy))
        cut = [] if failed or len(trajectory.t) == 0 else trajectory.plays(starts)
        if len(cut) < len(starts):
            return {**out, "failed": True}
        plays = [cut[k] for k in scored_plays]
        chained = [p.end_move() for p in plays[1:]]
        move = tuple(float(v) for v in np.median(np.array(chained), axis=0))
        scored = []
        for play in plays[1:]:
            terms = move_terms(
                play.xy, play.yaw_change_deg, move, m.max_turn_move_mm, self.scenario.yaw_weight_mm_per_deg,
                len(chromosome), f.n_min, self.modules_off_home(play.joint_q[-1]), f.off_home_penalty_mm,
                m.swing_weight, m.swing_free_mm,
            )  # fmt: skip
            scored.append(terms)
        worst = max(scored, key=lambda t: t.objective)
        return {
            **out,
            "failed": False,
            "from_initial": list(plays[0].end_move()),
            "plays": [list(c) for c in chained],
            "move": list(move),
            "fitness": worst.fitness,
            "quality": worst.objective,
            "d_path_mm": worst.d_path_mm,
            "d_target_mm": worst.d_target_mm,
            "d_swing_mm": max(t.d_swing_mm for t in scored),
            "n_excess": worst.n_excess,
            "n_off_home": max(t.n_off_home for t in scored),
        }

    def _score_play(self, play: Trajectory, goal: Goal, n_states: int) -> FitnessTerms:
        """Eq. (4)'s terms of one play, its trajectory in the frame it started in."""
        f = self.scenario.fitness
        n_off_home = self.modules_off_home(play.joint_q[-1])
        if isinstance(goal, Rotation):
            terms = rotation_terms(
                play.xy,
                play.yaw_change_deg,
                goal.sign * self.scenario.rotation.target_deg,
                self.scenario.yaw_weight_mm_per_deg,
                n_states,
                f.n_min,
                n_off_home,
                f.off_home_penalty_mm,
                f.swing_weight,
                f.swing_free_mm,
            )
        else:
            terms = fitness_terms(
                play.xy,
                goal.direction_deg,
                f.target_distance_mm,
                n_states,
                f.n_min,
                n_off_home,
                f.off_home_penalty_mm,
                f.swing_weight,
                f.swing_free_mm,
            )
        return terms


# One Evaluator per scenario in each process (a pool or Dask worker): built
# on first use, reused by every task of that scenario.
_EVALUATORS: dict[str, Evaluator] = {}


def evaluator_for(scenario_data: dict) -> Evaluator:
    """This process's Evaluator for a scenario given as plain data (scenario_to_dict)."""
    import json

    from bsdrake.core.scenario import scenario_from_dict

    key = json.dumps(scenario_data, sort_keys=True)
    if key not in _EVALUATORS:
        _EVALUATORS[key] = Evaluator(scenario_from_dict(scenario_data))
    return _EVALUATORS[key]


def _mean_play(
    scored: list[tuple[FitnessTerms, Trajectory]],
) -> tuple[FitnessTerms, tuple[float, float, float]]:
    """fitness.plays_score mean: each term and the move averaged over the
    plays, except the modules off HOME, the most any play left (a record off
    HOME in one play is off HOME)."""

    def mean(values) -> float:
        values = list(values)
        return float(sum(values) / len(values))

    terms = [t for t, _ in scored]
    averaged = FitnessTerms(
        d_path_mm=mean(t.d_path_mm for t in terms),
        d_target_mm=mean(t.d_target_mm for t in terms),
        n_excess=terms[0].n_excess,
        n_off_home=max(t.n_off_home for t in terms),
        fitness=mean(t.fitness for t in terms),
        d_swing_mm=mean(t.d_swing_mm for t in terms),
        objective=mean(t.objective for t in terms),
    )
    dx, dy, yaw = (float(v) for v in np.mean([p.end_move() for _, p in scored], axis=0))
    return averaged, (dx, dy, yaw)
