"""Campaigns: many GA runs at once over one executor.

A campaign runs every (goal, seed) pair of a study concurrently: each run
puts its generation's missing evaluations on one task queue, and while one
run waits for its slowest evaluation the others' keep the workers busy.
Each run is an ordinary run folder (bsdrake.search.runs) and ends byte-identical
to a separate `bsdrake evolve` with the same goal and seed: runs draw no
random numbers while they wait, and a generation's records are logged in
population order, never in the order they finished.

    OUT/campaign.json      goals, seeds, layout (what --resume reads)
    OUT/config.yaml        the resolved scenario every run starts from
    OUT/seed_S/GOAL/       one run folder per (goal, seed)
    OUT/trials.csv, .md    per goal: best, median and worst F over the seeds
"""

from __future__ import annotations

import dataclasses
import statistics
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path

import yaml

from bsdrake.core.atomic import write_csv_atomic, write_json_atomic, write_text_atomic
from bsdrake.core.errors import Interrupted, UserError, interrupts_as_keyboard_interrupt
from bsdrake.core.json_files import read_json_object
from bsdrake.core.scenario import Scenario, load_scenario, scenario_differences, scenario_to_dict
from bsdrake.evaluation.goals import Goal, Rotation, Translation
from bsdrake.evaluation.record import EvaluationRecord
from bsdrake.search.executors import evaluate_task
from bsdrake.search.runs import CHECKPOINT, EvolutionRun, format_duration

CAMPAIGN_FORMAT = "bsdrake-campaign/1"


class CampaignInterrupted(Interrupted):
    """Ctrl-C or SIGTERM during a campaign; every run's last generation is on disk."""

    def __init__(self, command: str):
        super().__init__(
            f"interrupted; every run is checkpointed at its last finished generation. Resume with: {command}"
        )


Layout = Callable[[Path, Goal, int], Path]


def seed_layout(out: Path, goal: Goal, seed: int) -> Path:
    return Path(out) / f"seed_{seed}" / goal.folder


def flat_layout(out: Path, goal: Goal, seed: int) -> Path:
    """One seed: the run folders side by side (a Table 2 folder)."""
    return Path(out) / goal.folder


def table2_layout(first_seed: int) -> Layout:
    """A Table 2 folder: the first seed's runs side by side, further trial
    seeds in seed_S/ (so a one-seed Table 2 folder keeps its shape)."""

    def layout(out: Path, goal: Goal, seed: int) -> Path:
        return flat_layout(out, goal, seed) if seed == first_seed else seed_layout(out, goal, seed)

    return layout


@dataclasses.dataclass
class _Active:
    run: EvolutionRun
    state: object
    cache: object
    missing: dict
    results: dict
    started: float
    generations_here: int = 0


def run_all(
    runs: Sequence[tuple[EvolutionRun, bool]],
    backend,
    progress: Callable[[str], None],
    label_seed: bool = False,
) -> None:
    """Evolve every (run, resume) concurrently over the back end's task queue."""
    queue = backend.queue()
    active: dict[int, _Active] = {}
    total = len(runs)
    started = time.monotonic()
    simulated = 0

    def next_generation(index: int) -> None:
        a = active[index]
        while not a.run.finished(a.state.completed, a.state.logged, a.state.population):
            a.missing = a.cache.missing(a.state.population)
            a.results = {}
            if a.missing:
                for key, chromosome in a.missing.items():
                    queue.put((index, key), evaluate_task, (chromosome, a.run.goal))
                return
            finish_generation(index)  # all cached: nothing to simulate
        del active[index]

    def finish_generation(index: int) -> None:
        nonlocal simulated
        a = active[index]
        fresh = [EvaluationRecord.from_json(a.results[k]) for k in a.missing]
        a.cache.records.update(zip(a.missing, fresh, strict=True))
        records = a.cache.lookup(a.state.population)
        row = a.run.end_generation(a.state, records, fresh, len(records) - len(fresh), a.cache)
        simulated += len(fresh)
        a.generations_here += 1
        elapsed = time.monotonic() - a.started
        remaining = a.run.rounds_left(a.state)
        line = a.run.progress_line(
            row,
            len(fresh) / max(elapsed / a.generations_here, 1e-9),
            elapsed / a.generations_here * remaining,
            a.state.logged,
        )
        if label_seed:
            line = line.replace("]", f" seed {a.run.seed}]", 1)
        progress(line)
        finished = total - len(active) + (1 if remaining == 0 else 0)
        rate = simulated / max(time.monotonic() - started, 1e-9)
        left = sum(x.run.rounds_left(x.state) for x in active.values())
        per_generation = simulated / max(sum(x.generations_here for x in active.values()), 1)
        progress(
            f"[campaign] {finished}/{total} runs finished  {rate:.1f} eval/s  "
            f"ETA {format_duration(left * per_generation / max(rate, 1e-9))}"
        )

    with interrupts_as_keyboard_interrupt():
        try:
            for index, (run, resume) in enumerate(runs):
                state, cache = run.begin(resume)
                active[index] = _Active(run, state, cache, {}, {}, time.monotonic())
                next_generation(index)
            while queue:
                (index, key), result = queue.get()
                a = active[index]
                a.results[key] = result
                if len(a.results) == len(a.missing):
                    finish_generation(index)
                    next_generation(index)
        except KeyboardInterrupt:
            queue.cancel()
            raise


def prepare_runs(
    out: Path,
    scenario: Scenario,
    goals: Sequence[Goal],
    seeds: Sequence[int],
    layout: Layout,
    resume: bool,
    starts: dict | None = None,
) -> list[tuple[EvolutionRun, bool]]:
    """The run folders of a campaign: created, reopened, or (finished) skipped.
    `starts` gives a local search's starting points by goal:
    (chromosomes, the folders they come from)."""
    runs = []
    for seed in seeds:
        for goal in goals:
            folder = layout(out, goal, seed)
            if (folder / CHECKPOINT).exists():
                if not resume:
                    raise UserError(f"{folder} already holds a run; continue with --resume")
                run = EvolutionRun.open(folder)
                run.load_state()  # a corrupt checkpoint stops us before any simulation
                warn_if_config_differs(run, scenario)
                if not run.is_complete():
                    runs.append((run, True))
            else:
                chromosomes, origins = (starts or {}).get(goal, (None, None))
                runs.append((EvolutionRun.create(folder, scenario, goal, seed, chromosomes, origins), False))
    return runs


def warn_if_config_differs(run: EvolutionRun, scenario: Scenario) -> None:
    """A reopened run keeps its own config.yaml, so that it ends as it began;
    say so when the config given now is another one."""
    changes = scenario_differences(run.scenario, scenario)
    if changes:
        shown = "; ".join(changes[:3]) + (f"; and {len(changes) - 3} more" if len(changes) > 3 else "")
        print(
            f"bsdrake: note: {run.dir / 'config.yaml'} is kept, not the config given now ({shown})",
            file=sys.stderr,
        )


def goals_of(directions: Sequence[float], rotations: Sequence[str]) -> list[Goal]:
    return [Translation(float(d)) for d in directions] + [Rotation(r) for r in rotations]


def check_unique(values: Sequence, what: str) -> None:
    seen = set()
    for v in values:
        if v in seen:
            raise UserError(
                f"{what} {v:g} is given twice" if isinstance(v, float) else f"{what} {v} is given twice"
            )
        seen.add(v)


def start_campaign(
    out: Path, scenario: Scenario, directions: Sequence[float], rotations: Sequence[str], seeds: Sequence[int]
) -> dict:
    """Write campaign.json and config.yaml of a new campaign (refusing to overwrite one)."""
    check_unique([float(d) for d in directions], "direction")
    check_unique(list(rotations), "rotation")
    check_unique(list(seeds), "seed")
    if not directions and not rotations:
        raise UserError("a campaign needs --directions or --rotations")
    out = Path(out)
    if (out / "campaign.json").exists():
        raise UserError(f"{out} already holds a campaign; continue it with --resume {out}")
    info = {
        "format": CAMPAIGN_FORMAT,
        "directions_deg": [float(d) for d in directions],
        "rotations": list(rotations),
        "seeds": [int(s) for s in seeds],
    }
    write_text_atomic(out / "config.yaml", yaml.safe_dump(scenario_to_dict(scenario), sort_keys=False))
    write_json_atomic(out / "campaign.json", info)
    return info


def open_campaign(out: Path) -> tuple[dict, Scenario]:
    out = Path(out)
    path = out / "campaign.json"
    if not path.exists():
        raise UserError(f"{out}: not a campaign folder (no campaign.json); nothing was changed")
    info = read_json_object(path)
    if info.get("format") != CAMPAIGN_FORMAT:
        raise UserError(f"{path}: format is {info.get('format')!r}, expected {CAMPAIGN_FORMAT!r}")
    try:
        info = {
            "directions_deg": [float(d) for d in info["directions_deg"]],
            "rotations": [str(r) for r in info["rotations"]],
            "seeds": [int(s) for s in info["seeds"]],
        }
    except (KeyError, TypeError, ValueError):
        raise UserError(f"{path}: corrupt (needs directions_deg, rotations, seeds)") from None
    return info, load_scenario(out / "config.yaml")


# -- the trials table ---------------------------------------------------------

TRIALS_COLUMNS = [
    "goal",
    "seeds",
    "best_fitness",
    "median_fitness",
    "worst_fitness",
    "fitness_by_seed",
    "paper_fitness",
]


def trials_rows(
    out: Path, goals: Sequence[Goal], seeds: Sequence[int], layout: Layout = seed_layout
) -> list[dict]:
    from bsdrake.search.table2 import PAPER_TABLE2, read_best

    rows = []
    for goal in goals:
        by_seed = {
            s: read_best(layout(out, goal, s))["record"]["fitness"]
            for s in seeds
            if (layout(out, goal, s) / "best.json").exists()
        }
        if not by_seed:
            continue
        values = list(by_seed.values())
        paper = PAPER_TABLE2.get(getattr(goal, "direction_deg", None), (float("nan"),))[0]
        rows.append(
            {
                "goal": goal.name,
                "seeds": len(values),
                "best_fitness": min(values),
                "median_fitness": statistics.median(values),
                "worst_fitness": max(values),
                "fitness_by_seed": ";".join(f"{s}:{v!r}" for s, v in by_seed.items()),
                "paper_fitness": paper,
            }
        )
    return rows


def trials_markdown(rows: list[dict], title: str) -> str:
    lines = [
        f"### {title}",
        "",
        "| goal | seeds | best F | median F | worst F | F by seed | F (paper) |",
        "| --- | ---: | ---: | ---: | ---: | --- | ---: |",
    ]
    for r in rows:
        by_seed = ", ".join(
            f"{s}: {float(v):.2f}" for s, v in (item.split(":") for item in r["fitness_by_seed"].split(";"))
        )
        lines.append(
            f"| {r['goal']} | {r['seeds']} | {r['best_fitness']:.2f} | "
            f"{r['median_fitness']:.2f} | {r['worst_fitness']:.2f} | {by_seed} | "
            f"{r['paper_fitness']:.2f} |"
        )
    return "\n".join(lines) + "\n"


def write_trials(
    out: Path, goals: Sequence[Goal], seeds: Sequence[int], title: str, layout: Layout = seed_layout
) -> list[Path]:
    rows = trials_rows(out, goals, seeds, layout)
    write_csv_atomic(Path(out) / "trials.csv", rows, TRIALS_COLUMNS)
    write_text_atomic(Path(out) / "trials.md", trials_markdown(rows, title))
    return [Path(out) / "trials.csv", Path(out) / "trials.md"]
