"""Commands on the robot itself: simulate one chromosome, the demo, the diagrams, the SDF."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from bsdrake.cli.options import (
    add_goal_options,
    add_output_options,
    add_scenario_options,
    format_record,
    goal_of_args,
    records_csv,
    scenario_files,
    scenario_of,
)
from bsdrake.core.errors import UserError


def cmd_simulate(args) -> int:
    from bsdrake.evaluation.evaluator import Evaluator
    from bsdrake.robot.encoding import chromosome_from_hex

    goal = goal_of_args(args)
    scenario = scenario_of(args)
    f = scenario.fitness
    chromosome = chromosome_from_hex(
        args.chromosome, scenario.module_count, f.n_min, f.n_max, scenario.states.levels
    )
    replay = new_replay(args.replay)
    evaluator = Evaluator(scenario, meshcat=replay.meshcat if replay else None)
    if replay:
        record = replay.record(lambda: evaluator.evaluate(chromosome, goal))
    else:
        record = evaluator.evaluate(chromosome, goal)
    print(json.dumps(record.to_json(), sort_keys=True) if args.json else format_record(record))
    if replay is not None:
        print(f"wrote {replay.save(args.replay)} (Meshcat replay)", file=sys.stderr)
    return 0


def new_replay(file: Path | None):
    """A Meshcat replay recorder when a replay file is asked for, else None."""
    if file is None:
        return None
    from bsdrake.output.replay import Replay

    return Replay()


def cmd_diagram(args) -> int:
    """The scenario's systems and state-machine diagrams, and the package diagram."""
    from bsdrake.core.atomic import write_text_atomic
    from bsdrake.following.follower import following_systems_dot
    from bsdrake.output.diagram_svg import render_svg, write_diagrams
    from bsdrake.output.package_diagram import package_dot

    out = Path(args.out)
    scenario = scenario_of(args)
    written = write_diagrams(scenario, out)
    for stem, dot in (("systems_following", following_systems_dot(scenario)), ("packages", package_dot())):
        write_text_atomic(out / f"{stem}.dot", dot)
        written += [out / f"{stem}.dot", render_svg(dot, out / f"{stem}.svg")]
    for path in written:
        if path.suffix == ".svg":
            print(f"wrote {path}")
    return 0


def cmd_demo(args) -> int:
    """Evaluate the config's demo chromosome in every direction."""
    import yaml

    from bsdrake.core.atomic import write_json_atomic, write_text_atomic
    from bsdrake.core.scenario import scenario_to_dict
    from bsdrake.evaluation.evaluator import Evaluator
    from bsdrake.output.diagram_svg import write_diagrams
    from bsdrake.robot.encoding import chromosome_from_hex
    from bsdrake.robot.sdf import robot_sdf

    scenario = scenario_of(args)
    demo, f = scenario.demo, scenario.fitness
    source = " + ".join(str(p) for p in scenario_files(args)) or "models/default.yaml"
    try:
        chromosome = chromosome_from_hex(
            demo.chromosome, scenario.module_count, f.n_min, f.n_max, scenario.states.levels
        )
    except UserError as e:
        raise UserError(f"{source}: demo.chromosome: {e}") from None
    out = Path(args.out)
    write_text_atomic(out / "config.yaml", yaml.safe_dump(scenario_to_dict(scenario), sort_keys=False))
    write_text_atomic(out / "brittle_star.sdf", robot_sdf(scenario.robot, scenario.states))
    evaluator = Evaluator(scenario)
    print(
        f"demo chromosome {' '.join(demo.chromosome)} on the Drake plant "
        f"({scenario.plant.discrete_contact_approximation}, {scenario.plant.time_step * 1e3:g} ms):"
    )
    records = []
    for direction in demo.directions_deg:
        record = evaluator.evaluate(chromosome, direction)
        records.append(record)
        print("  " + format_record(record), flush=True)
    write_json_atomic(out / "records.json", [r.to_json() for r in records])
    write_text_atomic(out / "records.csv", records_csv(records))
    for path in write_diagrams(scenario, out / "diagrams"):
        if path.suffix == ".svg":
            print(f"wrote {path}")
    print(f"results in {out}/ (records.json, records.csv, config.yaml, diagrams/)")
    return 0


def cmd_sdf(args) -> int:
    from bsdrake.robot.sdf import write_robot_sdf

    scenario = scenario_of(args)
    print(f"wrote {write_robot_sdf(scenario.robot, scenario.states, args.out)}")
    return 0


def add_commands(sub) -> None:
    demo = sub.add_parser("demo", help="evaluate the config's demo chromosome in 8 directions")
    add_scenario_options(demo)
    demo.add_argument("--out", type=Path, default=Path("runs/demo"), help="run folder")
    demo.set_defaults(func=cmd_demo)

    sim = sub.add_parser("simulate", help="evaluate one chromosome for one direction or rotation")
    add_goal_options(sim, "score it as a turn")
    sim.add_argument(
        "--chromosome", nargs="+", required=True, metavar="HEX", help="robot states, one hex digit per module"
    )
    add_scenario_options(sim, fitness=True)
    add_output_options(sim)
    sim.set_defaults(func=cmd_simulate)

    dia = sub.add_parser("diagram", help="write the systems, state-machine and package diagrams as SVG")
    dia.add_argument("--out", type=Path, required=True, help="output folder")
    add_scenario_options(dia)
    dia.set_defaults(func=cmd_diagram)

    sdf = sub.add_parser("sdf", help="write the robot's SDFormat model for a config")
    sdf.add_argument("--out", type=Path, default=Path("models/brittle_star.sdf"))
    add_scenario_options(sdf)
    sdf.set_defaults(func=cmd_sdf)
