"""A map-of-moves run folder: seeded from records, then MAP-Elites, resumable.

    OUT/config.yaml   the resolved scenario (the robot the map is made on)
    OUT/seeds.json    the seeds, chosen from the records once, and where from
    OUT/moves.jsonl   every measurement, in order ({"origin": "seed" | "search", ...})
    OUT/map.json      the checkpoint: measurements logged, rounds done

A round is `map.batch` candidates simulated together (on every worker): the
seeds in order, then candidates varied from the elites with a random stream
of (map.seed, round), so the map is the same on any number of workers. A
round's measurements are appended, then the checkpoint is written: after a
Ctrl-C or a killed run, `--resume` drops what a cut-short round wrote and
goes on from the last checkpoint, and ends with the same files.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
import yaml

from bsdrake.core.atomic import append_lines, write_json_atomic, write_text_atomic
from bsdrake.core.errors import Interrupted, UserError, interrupts_as_keyboard_interrupt
from bsdrake.core.json_files import read_json_object
from bsdrake.core.scenario import Scenario, load_scenario, scenario_to_dict
from bsdrake.mapping import variation
from bsdrake.mapping.archive import MoveArchive
from bsdrake.robot.encoding import chromosome_from_hex

FORMAT = "bsdrake-map/1"
LOG = "moves.jsonl"
CHECKPOINT = "map.json"
SEEDS = "seeds.json"


def measure_task(evaluator, hex_states: list[str]) -> dict:
    """One candidate's measurement (a back-end task, bsdrake.search.executors)."""
    s = evaluator.scenario
    chromosome = chromosome_from_hex(
        hex_states, s.module_count, s.fitness.n_min, s.fitness.n_max, s.states.levels
    )
    return evaluator.measure_move(chromosome)


class MapInterrupted(Interrupted):
    def __init__(self, out: Path, logged: int):
        super().__init__(f"interrupted; {logged} measurements are in {out}/{LOG}. Resume with --resume {out}")


class MapRun:
    """The map of one run folder: its scenario, seeds, log and archive."""

    def __init__(self, out: Path, scenario: Scenario, seeds: list[list[str]], seeded_from: list[str]):
        self.out, self.scenario = Path(out), scenario
        self.seeds, self.seeded_from = seeds, seeded_from
        self.archive = MoveArchive(scenario.map)
        self.rounds = 0
        # Simulations the run is to reach: the seeds and map.simulations (more with --simulations).
        self.target = len(seeds) + scenario.map.simulations
        self.origins: list[str] = []

    @classmethod
    def create(cls, out: Path, scenario: Scenario, seeds: list[list[str]], seeded_from: list[str]) -> MapRun:
        out = Path(out)
        if (out / CHECKPOINT).exists():
            raise UserError(f"{out} already holds a map ({CHECKPOINT}); continue it with --resume")
        run = cls(out, scenario, seeds, seeded_from)
        out.mkdir(parents=True, exist_ok=True)
        run._write_config()
        write_json_atomic(out / SEEDS, {"seeded_from": seeded_from, "seeds": seeds})
        write_text_atomic(out / LOG, "")
        run._save()
        return run

    @classmethod
    def open(cls, out: Path) -> MapRun:
        """A map run folder as its checkpoint left it; a corrupt file is one line naming it."""
        out = Path(out)
        for name in ("config.yaml", SEEDS, CHECKPOINT, LOG):
            if not (out / name).exists():
                raise UserError(f"{out / name}: missing; is {out} a bsdrake map folder?")
        state = read_json_object(out / CHECKPOINT)
        seeds = read_json_object(out / SEEDS)
        try:
            if state["format"] != FORMAT:
                raise ValueError
            logged, rounds, target = int(state["logged"]), int(state["rounds"]), int(state["target"])
            run = cls(out, load_scenario(out / "config.yaml"), seeds["seeds"], seeds["seeded_from"])
        except (KeyError, TypeError, ValueError):
            raise UserError(
                f"{out / CHECKPOINT}: corrupt (not a {FORMAT} checkpoint); left untouched"
            ) from None
        run.rounds, run.target = rounds, target
        lines = (out / LOG).read_text().splitlines()
        if len(lines) < logged:
            raise UserError(
                f"{out / LOG}: {len(lines)} lines, the checkpoint counts {logged}; left untouched"
            )
        for number, line in enumerate(lines[:logged], start=1):
            try:
                item = json.loads(line)
                run.origins.append(str(item.pop("origin")))
                run.archive.add(item)
            except (ValueError, KeyError, TypeError, AttributeError):
                raise UserError(f"{out / LOG}: corrupt measurement (line {number}); left untouched") from None
        return run

    def change_improvement(self, scenario: Scenario, given: str) -> bool:
        """Take the improvement settings (map.improve_*) of `scenario`, the
        map's own with `given` files over it, for the rounds still to come;
        anything else changed, or a change that would reach back into rounds
        already simulated, is one line. Whether anything changed."""
        from bsdrake.core.scenario import scenario_differences

        changed = scenario_differences(self.scenario, scenario)
        other = [c for c in changed if not c.startswith("map.improve_")]
        if other:
            raise UserError(
                f"--resume {given}: changes {other[0]}; a map goes on as it was made "
                "(only map.improve_* may change)"
            )
        if not changed:
            return False
        old, new, done = self.scenario.map, scenario.map, self.simulations
        started = done > 0 and old.improves_at(done - 1)  # a round already made could have improved
        if started or new.improve_from < done:
            raise UserError(
                f"--resume {given}: map.improve_from = {new.improve_from}: the map holds {done} simulations"
                + (" and its improvement has begun" if started else f"; give {done} or more")
                + " (rounds already simulated stay as they were)"
            )
        self.scenario = scenario
        self._write_config()
        return True

    def _write_config(self) -> None:
        text = yaml.safe_dump(scenario_to_dict(self.scenario), sort_keys=False)
        write_text_atomic(self.out / "config.yaml", text)

    def _save(self) -> None:
        write_json_atomic(
            self.out / CHECKPOINT,
            {
                "format": FORMAT,
                "logged": len(self.archive.measurements),
                "rounds": self.rounds,
                "target": self.target,
                "stats": self.archive.stats(),
            },
        )

    @property
    def simulations(self) -> int:
        return len(self.archive.measurements)

    def next_candidates(self) -> tuple[list[list[str]], str]:
        """The next round's candidates and their origin: seeds first, then varied elites."""
        batch = self.scenario.map.batch
        left = self.target - self.simulations
        if self.simulations < len(self.seeds):
            return self.seeds[self.simulations : self.simulations + min(batch, left)], "seed"
        rng = np.random.default_rng([self.scenario.map.seed, self.rounds])
        elites = [m["chromosome"] for _, m in self.archive.elites()]
        qualities = [m["quality"] for _, m in self.archive.elites()]
        measured = {tuple(m["chromosome"]) for m in self.archive.measurements}
        if not elites:  # nothing to vary yet: random chromosomes of the GA's first generation
            from bsdrake.robot.encoding import chromosome_to_hex
            from bsdrake.search.ga import random_chromosome

            s = self.scenario
            draws = [
                chromosome_to_hex(
                    random_chromosome(rng, s.module_count, s.fitness.n_min, s.fitness.n_max, s.states.levels)
                )
                for _ in range(min(batch, left))
            ]
            return [d for d in draws if tuple(d) not in measured], "search"
        m = self.scenario.map
        improvable = (
            [e["chromosome"] for e in self.archive.improvable(m.improve_max_fitness_mm)]
            if m.improves_at(self.simulations)
            else []
        )
        return variation.candidates(
            rng, elites, qualities, min(batch, left), self.scenario, measured, improvable
        ), "search"

    def run(self, backend, progress: Callable[[str], None], simulations: int | None = None) -> dict:
        """Simulate rounds until the target (the seeds and map.simulations, or
        `simulations` in all, to extend a finished map)."""
        if simulations is not None:
            if simulations < self.simulations:
                raise UserError(f"--simulations {simulations}: the map already holds {self.simulations}")
            self.target = simulations
        started, done = time.monotonic(), 0
        with interrupts_as_keyboard_interrupt():
            try:
                while self.simulations < self.target:
                    batch, origin = self.next_candidates()
                    if not batch:
                        progress("[map] no new candidate to simulate: stopping early")
                        break
                    results = backend.map(measure_task, [(c,) for c in batch])
                    lines = [json.dumps({"origin": origin, **r}, sort_keys=True) + "\n" for r in results]
                    append_lines(self.out / LOG, lines, keep_lines=self.simulations)
                    for r in results:
                        self.archive.add(r)
                        self.origins.append(origin)
                    self.rounds += 1
                    self._save()
                    done += len(batch)
                    progress(self.progress_line(done / max(time.monotonic() - started, 1e-9)))
            except KeyboardInterrupt:
                raise MapInterrupted(self.out, self.simulations) from None
        return self.archive.stats()

    def progress_line(self, rate: float) -> str:
        from bsdrake.search.runs import format_duration

        st = self.archive.stats()
        seeded = min(self.simulations, len(self.seeds))
        eta = (self.target - self.simulations) / rate if rate > 0 else 0.0
        return (
            f"[map] {self.simulations}/{self.target} simulations (seeds {seeded}/{len(self.seeds)}), "
            f"{st['step_cells']} step cells ({st['good_step_cells']} with F <= 3 mm), "
            f"{st['turn_cells']} turn cells, QD {st['qd_score']:.0f}, {rate:.1f} sim/s, "
            f"ETA {format_duration(eta)}"
        )

    def history(self) -> list[dict]:
        """Coverage and QD score after each measurement, replayed from the log."""
        archive = MoveArchive(self.scenario.map)
        rows = []
        for k, m in enumerate(self.archive.measurements, start=1):
            archive.add(m)
            if k % self.scenario.map.batch == 0 or k == len(self.archive.measurements):
                st = archive.stats()
                rows.append({"simulations": k, "origin": self.origins[k - 1], **{
                    key: st[key] for key in ("step_cells", "good_step_cells", "turn_cells", "qd_score")
                }})  # fmt: skip
        return rows


def is_map_folder(path: Path) -> bool:
    return (Path(path) / CHECKPOINT).is_file() and (Path(path) / LOG).is_file()


def seeds_for(scenario: Scenario, roots: Sequence[Path]) -> tuple[list[list[str]], list[str]]:
    """The seeds: the elites of every map folder among `roots` (to be
    simulated again on this map's robot, `map.max_seeds` at most from each),
    then the records of every run folder at or under the other roots."""
    import os

    from bsdrake.mapping.seeding import records_of, run_folders, seeds_from_elites, seeds_from_records

    maps = [Path(r) for r in roots if is_map_folder(Path(r))]
    others = [Path(r) for r in roots if not is_map_folder(Path(r))]
    seeds: list[list[str]] = []
    for m in maps:
        seeds += seeds_from_elites(MapRun.open(m).archive.elites(), scenario.map.max_seeds)
    folders = run_folders(others)
    if others and not folders:
        raise UserError(f"--from {' '.join(map(str, others))}: no run folder (no evaluation log) there")
    if folders:
        seeds += seeds_from_records(records_of(folders), scenario, MoveArchive(scenario.map))
    unique = list({tuple(c): c for c in seeds}.values())
    return unique, [os.path.relpath(f) for f in [*maps, *folders]]
