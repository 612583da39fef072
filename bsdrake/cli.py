"""The `bsdrake` command line: run, simulate, diagram, sdf.

User mistakes (bad YAML, a malformed chromosome) print one line and exit 2;
Ctrl-C exits 130 without a traceback.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import math
import sys
from pathlib import Path

from bsdrake.errors import UserError

RECORD_COLUMNS = ["direction_deg", "fitness", "d_path_mm", "d_target_mm", "n_excess",
                  "dx_mm", "dy_mm", "yaw_deg", "transitions", "sim_time_s", "faults"]


def _finite_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"not a finite number: {text!r}")
    return value


class _Parser(argparse.ArgumentParser):
    """argparse that exits 2 with one line (it already does; keep usage short)."""

    def error(self, message: str) -> None:  # noqa: D401
        self.exit(2, f"{self.prog}: error: {message}\n")


def _format_record(record) -> str:
    faults = ", ".join(record.faults) if record.faults else "none"
    return (f"direction {record.direction_deg:6.1f} deg: F = {record.fitness:8.3f}  "
            f"D_path = {record.d_path_mm:7.3f} mm  D_target = {record.d_target_mm:7.3f} mm  "
            f"N = {record.n_excess}  moved ({record.dx_mm:+.2f}, {record.dy_mm:+.2f}) mm  "
            f"yaw {record.yaw_deg:+.2f} deg  {record.transitions} transitions  "
            f"{record.sim_time_s:.2f} s sim  faults: {faults}")


def _records_csv(records) -> str:
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=RECORD_COLUMNS, lineterminator="\n")
    writer.writeheader()
    for r in records:
        row = {k: getattr(r, k) for k in RECORD_COLUMNS}
        row["faults"] = ";".join(r.faults)
        writer.writerow(row)
    return buffer.getvalue()


def cmd_simulate(args) -> int:
    from bsdrake.config import load_scenario
    from bsdrake.encoding import chromosome_from_hex
    from bsdrake.evaluator import Evaluator

    scenario = load_scenario(args.config)
    chromosome = chromosome_from_hex(args.chromosome, scenario.module_count, scenario.fitness.n_min,
                                     scenario.fitness.n_max, scenario.states.levels)
    record = Evaluator(scenario).evaluate(chromosome, args.direction)
    print(json.dumps(record.to_json(), sort_keys=True) if args.json else _format_record(record))
    return 0


def cmd_diagram(args) -> int:
    from bsdrake.config import load_scenario
    from bsdrake.visualize import write_diagrams

    scenario = load_scenario(args.config)
    for path in write_diagrams(scenario, Path(args.out)):
        if path.suffix == ".svg":
            print(f"wrote {path}")
    return 0


def cmd_run(args) -> int:
    """The main job: evaluate the config's demo chromosome in every direction."""
    import yaml

    from bsdrake.atomic import write_json_atomic, write_text_atomic
    from bsdrake.config import load_scenario, scenario_to_dict
    from bsdrake.encoding import chromosome_from_hex
    from bsdrake.evaluator import Evaluator
    from bsdrake.model import robot_sdf
    from bsdrake.visualize import write_diagrams

    scenario = load_scenario(args.config)
    demo = scenario.demo
    source = str(args.config or "models/default.yaml")
    try:
        chromosome = chromosome_from_hex(demo.chromosome, scenario.module_count,
                                         scenario.fitness.n_min, scenario.fitness.n_max,
                                         scenario.states.levels)
    except UserError as e:
        raise UserError(f"{source}: demo.chromosome: {e}") from None
    out = Path(args.out)
    write_text_atomic(out / "config.yaml", yaml.safe_dump(scenario_to_dict(scenario), sort_keys=False))
    write_text_atomic(out / "brittle_star.sdf", robot_sdf(scenario.robot, scenario.states))
    evaluator = Evaluator(scenario)
    print(f"demo chromosome {' '.join(demo.chromosome)} on the Drake plant "
          f"({scenario.plant.discrete_contact_approximation}, {scenario.plant.time_step * 1e3:g} ms):")
    records = []
    for direction in demo.directions_deg:
        record = evaluator.evaluate(chromosome, direction)
        records.append(record)
        print("  " + _format_record(record), flush=True)
    write_json_atomic(out / "records.json", [r.to_json() for r in records])
    write_text_atomic(out / "records.csv", _records_csv(records))
    for path in write_diagrams(scenario, out / "diagrams"):
        if path.suffix == ".svg":
            print(f"wrote {path}")
    print(f"results in {out}/ (records.json, records.csv, config.yaml, diagrams/)")
    return 0


def cmd_sdf(args) -> int:
    from bsdrake.config import load_scenario
    from bsdrake.model import write_robot_sdf

    scenario = load_scenario(args.config)
    print(f"wrote {write_robot_sdf(scenario.robot, scenario.states, args.out)}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="bsdrake", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    run = sub.add_parser("run", help="the main job on a config (default: models/default.yaml)")
    run.add_argument("--config", type=Path, default=None, help="scenario YAML")
    run.add_argument("--out", type=Path, default=Path("runs/demo"), help="run folder")
    run.set_defaults(func=cmd_run)

    sim = sub.add_parser("simulate", help="evaluate one chromosome for one direction")
    sim.add_argument("--direction", type=_finite_float, required=True, help="degrees")
    sim.add_argument("--chromosome", nargs="+", required=True, metavar="HEX",
                     help="robot states, one hex digit per module")
    sim.add_argument("--config", type=Path, default=None, help="scenario YAML")
    sim.add_argument("--json", action="store_true", help="print one JSON object")
    sim.set_defaults(func=cmd_simulate)

    dia = sub.add_parser("diagram", help="write the systems and state-machine diagrams as SVG")
    dia.add_argument("--out", type=Path, required=True, help="output folder")
    dia.add_argument("--config", type=Path, default=None, help="scenario YAML")
    dia.set_defaults(func=cmd_diagram)

    sdf = sub.add_parser("sdf", help="write the robot's SDFormat model for a config")
    sdf.add_argument("--out", type=Path, default=Path("models/brittle_star.sdf"))
    sdf.add_argument("--config", type=Path, default=None, help="scenario YAML")
    sdf.set_defaults(func=cmd_sdf)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except UserError as e:
        print(f"bsdrake: error: {e}", file=sys.stderr)
        return e.exit_code
    except KeyboardInterrupt:
        print("bsdrake: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
