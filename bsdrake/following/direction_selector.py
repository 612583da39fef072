"""The direction selector (paper section 4): a LeafSystem that chains the
evolved primitives along a path within one simulation.

At each decision point (the sequencer IDLE or DONE, the robot back at HOME
and at rest) it reads the body pose from the plant, tracks its progress
along the path, and calls the path's rule in ``bsdrake.following.rules``
(``choose_primitive`` for `paper`; ``observe`` then ``choose_adaptive`` for
`adaptive`).  It hands the chosen chromosome to the sequencer through its
`program_request` output.  When the rule says stop (end reached, nothing
advances, step budget spent) it ends the simulation.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

import numpy as np
from pydrake.systems.framework import Context, EventStatus, LeafSystem, State

from bsdrake.core.planar import move_error, move_in_frame, yaw_of_quaternion
from bsdrake.core.scenario import SensingConfig
from bsdrake.following import diagnosis, pose_filter
from bsdrake.following.paths import REPERTOIRE_RULES, TRIAL_RULES, PathSpec
from bsdrake.following.rules import (
    GOOD_ADVANCE_M,
    MAP_GOOD_ADVANCE_M,
    MAP_MOVE_NOISE_MM,
    SAFE,
    STOP_REASONS,
    TRIAL,
    Candidates,
    Decision,
    Memory,
    choose_adaptive,
    choose_heading,
    choose_map,
    choose_primitive,
    choose_recovery,
    choose_trial,
    corrected_moves,
    fail_tolerances_for_noise,
    least_learning_rate,
    observe,
    predictions,
    prior_weight_for_noise,
    rebased,
    trial_exploring,
    trial_map,
)
from bsdrake.library.damage_maps import DamageMap, DamageMaps, chromosome_key
from bsdrake.library.move_maps import MoveMap
from bsdrake.library.primitives import Primitive
from bsdrake.robot import fsm
from bsdrake.robot.diagram import RobotLayout
from bsdrake.robot.encoding import chromosome_from_hex
from bsdrake.robot.systems.sequencer import program_vector

# The rules that learn their moves (a memory), and so can dead-reckon for the pose filter.
LEARNING_RULES = ("adaptive", "heading", "recovery")
# Layout of the status state and of one row of the decision log.
_ENABLED, _FINISHED, _REASON, _STEPS, _FAULTS, _PROGRESS = range(6)
LOG_COLUMNS = ("index", "x_m", "y_m", "heading_rad", "progress_m", "reason", "damage_map")


class DirectionSelector(LeafSystem):
    """Input ports: sequencer_status [phase, transitions, faults, started id],
    unsettled_modules (the sequencer's, for diagnosis), plant_state.
    Output ports: program_request [id, q, states...], selector_status.

    State (numeric, so Drake copies it in C++): the request, the status,
    the adaptive rule's memory, the log of decisions (LOG_COLUMNS), the
    recovery rule's diagnosis (the timeouts of the last primitives, the
    damage map in use and the step it was diagnosed at) and the pose
    filter's estimate (``bsdrake.following.pose_filter``; used with
    `sensing.pose_filter` under a learning rule).

    Under the recovery rule with `damage_maps`, the module timeouts are
    diagnosed after every primitive (``bsdrake.following.diagnosis``); once
    they match a map, the rule walks with the map's library and expects the
    map's moves (`rules.rebased`).  A damage stays diagnosed until another
    map matches better.

    Under the trial rule the candidates are the map's cells (the library's
    repertoire) and, after them, every map of `move_maps` (maps of damaged
    robots, each turned onto every leg); the diagnosis picks one of those,
    and only while the moves miss (`rules.trial_exploring`)."""

    def __init__(
        self,
        path: PathSpec,
        library: Sequence[Primitive],
        robot: RobotLayout,
        sensing: SensingConfig | None = None,
        repertoire: Sequence[Primitive] = (),
        damage_maps: Sequence[DamageMap] | DamageMaps = (),
        move_maps: Sequence[MoveMap] = (),
    ):
        super().__init__()
        self._sensing = sensing or SensingConfig()
        # The recovery rule chooses among the library and, after it, the repertoire.
        library_size = len(library)
        if path.selection in REPERTOIRE_RULES:
            library = list(library) + list(repertoire)
        if path.selection != "recovery":
            damage_maps = ()
        # The trial rule's maps: the intact one (the library and its repertoire), then each damaged one.
        move_maps = list(move_maps) if path.selection in TRIAL_RULES else []
        self._map_sets = [np.arange(len(library))]
        for m in move_maps:
            self._map_sets.append(np.arange(len(library), len(library) + len(m.cells)))
            library = library + list(m.cells)
        if move_maps:
            damage_maps = [DamageMap(m.name, m.modules, (), {}) for m in move_maps]
        intact = Candidates.of(library, library_size)
        self._maps = list(damage_maps)
        # Per candidate, the modules it times out on the intact robot too (no evidence of damage).
        timeouts = damage_maps.intact_timeouts if isinstance(damage_maps, DamageMaps) else {}
        self._expected = np.zeros((len(library), robot.module_count), dtype=bool)
        for i, p in enumerate(library):
            for leg, module in timeouts.get(chromosome_key(p), ()):
                self._expected[i, leg * robot.modules_per_leg + module] = True
        # What the recovery rule chooses among: intact, then with each map (the trial rule: each map's cells).
        if move_maps:
            self._candidates = [
                dataclasses.replace(intact, library=tuple(map(int, s))) for s in self._map_sets
            ]
        else:
            self._candidates = [intact] + [intact.with_priors(*m.priors(library)) for m in self._maps]
        self._modules_per_leg = robot.modules_per_leg
        # The advance a step is charged for falling short of, intact and with
        # each map: longer under a map of one limp leg (rules.MAP_GOOD_ADVANCE_M).
        self._good_advance = [GOOD_ADVANCE_M] + [
            MAP_GOOD_ADVANCE_M if m.is_one_whole_leg(robot.modules_per_leg) else GOOD_ADVANCE_M
            for m in self._maps
        ]
        module_count, max_states, levels = robot.module_count, robot.max_states, robot.levels
        self._path, self._library = path, list(library)
        self._count, self._max_steps = module_count, max_states + 1
        self._programs = [
            chromosome_from_hex(list(p.chromosome), module_count, 1, max_states, levels)
            for p in self._library
        ]
        self._q0 = robot.body_q_start
        # The adaptive rule steps with translations only (turns are the heading rule's).
        self._translations = [i for i, p in enumerate(self._library) if not p.rotation]
        # The map rule's view: every cell's map move, and which are turns.
        self._map_moves = np.array([[p.dx_mm, p.dy_mm, p.yaw_deg] for p in self._library], dtype=float)
        self._map_turns = np.array([bool(p.rotation) for p in self._library])
        self._map_swings = np.array([np.nan if p.swing_mm is None else p.swing_mm for p in self._library])
        self._status_port = self.DeclareVectorInputPort(name="sequencer_status", size=4)
        self._unsettled_port = self.DeclareVectorInputPort(name="unsettled_modules", size=module_count)
        self._plant_state_port = self.DeclareVectorInputPort(name="plant_state", size=robot.plant_state_size)
        self._request = self.DeclareDiscreteState(np.zeros(2 + self._max_steps * module_count))
        self._status = self.DeclareDiscreteState(np.zeros(6))
        # The learning rules' memory (n x n pairs: too large to keep for a map's thousands of cells).
        learning = path.selection in LEARNING_RULES
        self._memory = self.DeclareDiscreteState(
            Memory.initial(self._library).to_vector() if learning else [0.0]
        )
        self._log = self.DeclareDiscreteState(np.full(len(LOG_COLUMNS) * (path.max_primitives + 1), np.nan))
        # [timeout flags of the last WINDOW primitives (rows), map in use + 1 (0: none), step diagnosed].
        self._diagnosis = self.DeclareDiscreteState(
            np.concatenate([np.zeros(diagnosis.WINDOW * module_count), [0.0, -1.0]])
        )
        self._estimate = self.DeclareDiscreteState(np.full(pose_filter.PoseEstimate.SIZE, np.nan))
        # The trial rule's: the move expected of the cell chosen, per decision point the last
        # move's error [mm], [deg] and the simulated time [s], then per map the sum of the
        # position errors of the moves made with it [mm] and their count.
        self._trial_errors_at = 3 + 3 * (path.max_primitives + 1)
        trial = np.concatenate([np.full(self._trial_errors_at, np.nan), np.zeros(2 * len(self._map_sets))])
        self._trial = self.DeclareDiscreteState(trial)
        self._filtering = self._sensing.pose_filter and path.selection in LEARNING_RULES
        self.DeclareStateOutputPort("program_request", self._request)
        self.DeclareStateOutputPort("selector_status", self._status)
        self.DeclarePeriodicUnrestrictedUpdateEvent(
            period_sec=robot.frame_period, offset_sec=0.0, update=self._update
        )

    def enable(self, context: Context) -> None:
        status = context.get_discrete_state(self._status).value().copy()
        status[_ENABLED] = 1.0
        context.SetDiscreteState(int(self._status), status)

    def measured(self, xy: np.ndarray, heading: float, step: int) -> tuple[np.ndarray, float]:
        """What the robot measures at decision point `step`: the true pose plus
        the scenario's Gaussian noise, drawn from (sensing.seed, step) so the
        same scenario gives the same result, and a pose is measured the same
        each time it is looked back at."""
        s = self._sensing
        if s.pose_noise_mm == 0 and s.heading_noise_deg == 0:
            return np.asarray(xy, dtype=float), float(heading)
        noise = np.random.default_rng([s.seed, step]).normal(size=3)
        xy_measured = np.asarray(xy, dtype=float) + noise[:2] * s.pose_noise_mm / 1000.0
        return xy_measured, float(heading) + math.radians(float(noise[2]) * s.heading_noise_deg)

    def pose(self, x: np.ndarray) -> tuple[np.ndarray, float]:
        q = x[self._q0 : self._q0 + 7]
        return q[4:6].copy(), float(yaw_of_quaternion(q[:4]))

    def _log_rows(self, context: Context) -> np.ndarray:
        return context.get_discrete_state(self._log).value().reshape(-1, len(LOG_COLUMNS))

    def decisions(self, context: Context) -> list[tuple[int, float, float, float]]:
        """(primitive index, x, y, heading) at each decision point (-1: stopped)."""
        return [(int(r[0]), *map(float, r[1:4])) for r in self._log_rows(context) if not math.isnan(r[0])]

    def decision_log(self, context: Context) -> list[dict]:
        """Every decision point: what was chosen and why, where, with what
        progress, the damage map in use (None: none) and whether the choice
        was from the library in use (not an alternative tried)."""
        rows = []
        for r in self._log_rows(context):
            if math.isnan(r[0]):
                continue
            row = dict(zip(LOG_COLUMNS, map(float, r), strict=True))
            row["index"], row["reason"] = int(r[0]), STOP_REASONS[int(r[5])]
            in_use = int(r[6])
            row["damage_map"] = self._maps[in_use - 1].name if in_use else None
            row["from_library"] = row["index"] < 0 or row["index"] in self._candidates[in_use].library
            rows.append(row)
        if self._path.selection in TRIAL_RULES:  # each step's move against what the rule expected of it
            errors = context.get_discrete_state(self._trial).value()[3 : self._trial_errors_at].reshape(-1, 3)
            for k, row in enumerate(rows):
                mm, deg, t = errors[k]
                row["move_error_mm"] = None if math.isnan(mm) else float(mm)
                row["move_error_deg"] = None if math.isnan(deg) else float(deg)
                row["t_s"] = float(t)
        return rows

    def memory(self, context: Context) -> Memory:
        return Memory.from_vector(context.get_discrete_state(self._memory).value(), len(self._library))

    def diagnosis(self, context: Context) -> tuple[str | None, int | None]:
        """(the damage map in use, the step it was diagnosed at), or (None, None)."""
        d = context.get_discrete_state(self._diagnosis).value()
        in_use = int(d[-2])
        return (self._maps[in_use - 1].name, int(d[-1])) if in_use else (None, None)

    def _pushed_window(self, context: Context, played: int) -> tuple[np.ndarray, np.ndarray]:
        """The diagnosis state with the timeouts of the primitive just played
        (`played`) added to its window, and that window."""
        d = context.get_discrete_state(self._diagnosis).value().copy()
        n = len(d) - 2
        window = diagnosis.pushed(
            d[:n].reshape(diagnosis.WINDOW, -1), self._unsettled_port.Eval(context), self._expected[played]
        )
        d[:n] = window.reshape(-1)
        return d, window

    def _diagnosed(self, context: Context, steps: int, in_use: int, played: int):
        """The timeouts of the primitive just played (`played`) added to the
        window, the map in use after them, and whether it changed."""
        d, window = self._pushed_window(context, played)
        found = diagnosis.diagnose(diagnosis.broken_modules(window, self._modules_per_leg), self._maps)
        changed = found is not None and found + 1 != in_use
        if changed:
            in_use = found + 1
            d[-1] = steps
        d[-2] = in_use
        return d, in_use, changed

    def _predicting(
        self,
        estimate: pose_filter.PoseEstimate,
        memory: Memory,
        previous: int | None,
        decision: Decision,
        heading: float,
    ) -> pose_filter.PoseEstimate:
        """The estimate with its prediction for the next decision point: the
        chosen move, with the variance the rule's spread for it implies."""
        noise = self._sensing.pose_noise_mm
        spread = predictions(memory, previous, tried_floor_mm=0.0)[1][decision.index]
        # The rate `observe` learns it with: the recovery rule weighs the library's move by the noise.
        prior_weight = prior_weight_for_noise(noise) if self._path.selection == "recovery" else 0.0
        variance = pose_filter.move_variance_mm2(float(spread), noise, least_learning_rate(prior_weight))
        return pose_filter.predicting(estimate, heading, decision.move, variance)

    def _observed_moves(self, log: np.ndarray, steps: int, xy, heading: float) -> list[tuple[int, tuple]]:
        """(cell, measured move) of every step so far, from the poses the
        selector measured at its decision points (the log keeps the true ones)."""
        poses = [self.measured(log[k, 1:3], log[k, 3], k) for k in range(steps)] + [(xy, heading)]
        return [
            (int(log[k, 0]), move_in_frame((*poses[k][0], poses[k][1]), (*poses[k + 1][0], poses[k + 1][1])))
            for k in range(steps)
        ]

    def _trial_diagnosed(
        self,
        context,
        steps: int,
        in_use: int,
        played: int,
        errors: np.ndarray,
        tolerance: float,
        exploring: bool,
    ):
        """The trial rule's diagnosis: the window with the play's timeouts and,
        after a move that missed (`exploring`), the maps that explain them best
        and the map to walk with (`rules.trial_map`: trial and error among
        those maps and the intact one, by how far the moves made with each
        have missed)."""
        d, window = self._pushed_window(context, played)
        if not exploring:
            return d, in_use, False
        broken = diagnosis.broken_modules(window, self._modules_per_leg, diagnosis.TRIAL_BROKEN_IN)
        explained = [k + 1 for k in diagnosis.best_explained(broken, self._maps)]
        chosen = trial_map(in_use, errors, explained, tolerance)
        changed = chosen != in_use
        if changed:
            d[-2], d[-1] = chosen, steps
        return d, chosen, changed

    def _trial_decision(self, context, state, log, steps, previous, xy, heading, xy_seen, s_now):
        """The trial rule's step: the last move's error, the diagnosis (a new
        map only while exploring), then the choice on the map in use."""
        trial = context.get_discrete_state(self._trial).value().copy()
        d = context.get_discrete_state(self._diagnosis).value()
        in_use, since = int(d[-2]), max(int(d[-1]), 0)
        noise = self._sensing.pose_noise_mm
        tolerances = fail_tolerances_for_noise(noise, self._sensing.heading_noise_deg)
        observed = self._observed_moves(log, steps, xy, heading)
        exploring = False
        trial[3 + 3 * steps + 2] = context.get_time()
        errors = trial[self._trial_errors_at :].reshape(-1, 2)  # a view: updated in `trial`
        if previous is not None:
            error = move_error(trial[:3], observed[-1][1])
            trial[3 + 3 * steps : 3 + 3 * steps + 2] = error
            errors[in_use] += (error[0], 1.0)  # the move was made with the map in use
            exploring = trial_exploring(error, tolerances)
            if self._maps:
                diagnosed, in_use, changed = self._trial_diagnosed(
                    context, steps, in_use, previous, errors, tolerances[0], exploring
                )
                state.get_mutable_discrete_state(self._diagnosis).set_value(diagnosed)
                since = steps if changed else since
        cells = self._map_sets[in_use]
        local = {int(g): k for k, g in enumerate(cells)}
        seen = [(local[i], m) for k, (i, m) in enumerate(observed) if k >= since and i in local]
        decision = choose_trial(
            self._map_moves[cells],
            self._map_turns[cells],
            seen,
            exploring,
            xy_seen,
            heading,
            self._path,
            s_now,
            steps,
            noise_std_mm=math.hypot(MAP_MOVE_NOISE_MM, math.sqrt(2.0) * noise),
            swings_mm=self._map_swings[cells],
            cautious=in_use == 0,
            settings=SAFE if self._path.selection == "safe" else TRIAL,
        )
        if decision.index is not None:
            decision = dataclasses.replace(decision, index=int(cells[decision.index]))
            trial[:3] = decision.move
        state.get_mutable_discrete_state(self._trial).set_value(trial)
        return decision, in_use

    def outcome(self, context: Context) -> tuple[bool, str, float]:
        """(finished, stop reason, faults seen over all played primitives)."""
        s = context.get_discrete_state(self._status).value()
        return bool(s[_FINISHED]), STOP_REASONS[int(s[_REASON])], float(s[_FAULTS])

    def _update(self, context: Context, state: State) -> EventStatus:
        status = context.get_discrete_state(self._status).value().copy()
        if not status[_ENABLED] or status[_FINISHED]:
            return EventStatus.DidNothing()
        phase, _, faults, started = self._status_port.Eval(context)
        request = context.get_discrete_state(self._request).value()
        waiting = int(started) != int(request[0])
        if waiting or int(phase) not in (fsm.SequencerPhase.IDLE, fsm.SequencerPhase.DONE):
            return EventStatus.DidNothing()
        true_xy, true_heading = self.pose(self._plant_state_port.Eval(context))
        steps = int(status[_STEPS])
        xy, heading = self.measured(true_xy, true_heading, steps)
        if self._filtering:  # decide from the estimate; moves are still learned as measured
            last = pose_filter.PoseEstimate.from_vector(context.get_discrete_state(self._estimate).value())
            estimate = pose_filter.corrected(last, xy, self._sensing.pose_noise_mm)
            xy_seen = estimate.xy
        else:
            xy_seen = xy
        s_now, _ = self._path.project(xy_seen, near_s=float(status[_PROGRESS]))
        log = self._log_rows(context).copy()
        previous = int(log[steps - 1, 0]) if steps else None
        in_use = 0  # the damage map in use (0: none; only the recovery rule diagnoses)
        if self._path.selection in LEARNING_RULES:
            memory = self.memory(context)
            in_use = int(context.get_discrete_state(self._diagnosis).value()[-2])
            if previous is not None:
                before = int(log[steps - 2, 0]) if steps >= 2 else None
                start_xy, start_heading = self.measured(log[steps - 1, 1:3], log[steps - 1, 3], steps - 1)
                observed = move_in_frame((*start_xy, start_heading), (xy[0], xy[1], heading))
                if self._path.selection == "recovery":
                    memory = observe(
                        memory, before, previous, observed, steps, trust_prior=False,
                        prior=self._candidates[in_use].priors[previous],
                        prior_weight=prior_weight_for_noise(self._sensing.pose_noise_mm),
                        fail_tolerances=fail_tolerances_for_noise(
                            self._sensing.pose_noise_mm, self._sensing.heading_noise_deg
                        ),
                    )  # fmt: skip
                    if self._maps:
                        diagnosed, in_use, changed = self._diagnosed(context, steps, in_use, previous)
                        if changed:
                            memory = rebased(memory, self._candidates[in_use].priors)
                        state.get_mutable_discrete_state(self._diagnosis).set_value(diagnosed)
                else:
                    memory = observe(memory, before, previous, observed, steps)
                state.get_mutable_discrete_state(self._memory).set_value(memory.to_vector())
            recent = [*log[:steps, 4], s_now]
            if self._path.selection == "heading":
                decision: Decision = choose_heading(
                    memory, self._library, xy_seen, heading, self._path, s_now, steps, previous, recent
                )
            elif self._path.selection == "recovery":
                decision = choose_recovery(
                    memory, self._candidates[in_use], xy_seen, heading, self._path, s_now, steps,
                    previous, recent, self._sensing.pose_noise_mm, self._sensing.heading_noise_deg,
                    self._good_advance[in_use],
                )  # fmt: skip
            else:
                decision = choose_adaptive(
                    memory, xy_seen, heading, self._path, s_now, steps, previous, recent, self._translations
                )
            if self._filtering:
                if decision.index is not None:
                    estimate = self._predicting(estimate, memory, previous, decision, heading)
                state.get_mutable_discrete_state(self._estimate).set_value(estimate.to_vector())
        elif self._path.selection == "map":
            # A measured move is noisy by both its ends' pose noise, besides its own scatter.
            noise = math.hypot(MAP_MOVE_NOISE_MM, math.sqrt(2.0) * self._sensing.pose_noise_mm)
            expected = corrected_moves(self._map_moves, self._observed_moves(log, steps, xy, heading), noise)
            decision = choose_map(
                expected,
                self._map_turns,
                xy_seen,
                heading,
                self._path,
                s_now,
                steps,
                swings_mm=self._map_swings,
            )
        elif self._path.selection in TRIAL_RULES:
            decision, in_use = self._trial_decision(
                context, state, log, steps, previous, xy, heading, xy_seen, s_now
            )
        else:
            decision = choose_primitive(xy, heading, self._path, self._library, steps, s_now)
        status[_FAULTS] = faults if steps == 0 else status[_FAULTS] + faults
        status[_PROGRESS] = s_now
        log[steps] = [  # where the robot truly is (the metrics' view); the rules saw `measured`
            -1 if decision.index is None else decision.index,
            true_xy[0],
            true_xy[1],
            true_heading,
            s_now,
            STOP_REASONS.index(decision.reason),
            in_use,
        ]
        state.get_mutable_discrete_state(self._log).set_value(log.reshape(-1))
        if decision.index is None:
            status[_FINISHED], status[_REASON] = 1.0, STOP_REASONS.index(decision.reason)
            state.get_mutable_discrete_state(self._status).set_value(status)
            return EventStatus.ReachedTermination(self, f"path following: {decision.reason}")
        program = program_vector(self._programs[decision.index], self._max_steps, self._count)
        state.get_mutable_discrete_state(self._request).set_value(np.concatenate([[request[0] + 1], program]))
        status[_STEPS] = steps + 1
        state.get_mutable_discrete_state(self._status).set_value(status)
        return EventStatus.Succeeded()
