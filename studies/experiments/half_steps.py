"""A library with half steps beside it: 1 cm primitives in its repertoire.

Most runs that fail the 15 mm corridor on a damaged robot reach the end
and miss by a few millimetres, at one or two step ends: the recovery rule
has only 2 cm moves, whose landings on that robot scatter by 5-10 mm.  A
half step scatters less, so where a 2 cm step would land near the edge
the rule can take a shorter one.  This script writes a library file with
the translations, damage maps and repertoire of `--library` and, in the
repertoire, the translations of a half-step library (`bsdrake library`
over `bsdrake rescore` folders with the `half-steps` profile).  The
recovery rule then weighs them like any alternative, once the library's
moves have not held; an intact robot walks as before.

Usage: python studies/experiments/half_steps.py --library LIB --half HALF_LIB --out FILE
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from bsdrake.cli.main import report_errors
from bsdrake.core.atomic import write_text_atomic
from bsdrake.core.errors import ConfigError
from bsdrake.core.typed_yaml import read_yaml_mapping
from bsdrake.library.primitives import library_yaml, load_library, load_repertoire


def with_half_steps(library_file: Path, half_file: Path, out: Path) -> tuple[str, int]:
    """The text of a library file, `library_file`'s with `half_file`'s
    translations added to its repertoire and its damage maps named from
    `out`, and how many were added."""
    library, repertoire = load_library(library_file), load_repertoire(library_file)
    half = [p for p in load_library(half_file) if not p.rotation]
    known = {tuple(p.chromosome) for p in [*library, *repertoire]}
    repeated = [p.name for p in half if tuple(p.chromosome) in known]
    if repeated:
        raise ConfigError(str(half_file), "primitives", repeated, f"already in {library_file}")
    header = {
        "source": f"{os.path.relpath(library_file)} with the half steps of {os.path.relpath(half_file)} "
        "in its repertoire (studies/half_steps.py)"
    }
    maps = read_yaml_mapping(library_file).get("damage_maps")
    if maps is not None:
        target = (library_file.parent / str(maps)).resolve()
        header["damage_maps"] = os.path.relpath(target, out.parent.resolve())
    return library_yaml(library, header, [*repertoire, *half]), len(half)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--library", type=Path, required=True)
    parser.add_argument("--half", type=Path, required=True, help="a half-step library file")
    parser.add_argument("--out", type=Path, required=True, help="the library file to write")
    args = parser.parse_args(argv)
    text, added = with_half_steps(args.library, args.half, args.out)
    write_text_atomic(args.out, text)
    print(f"wrote {args.out}: {args.library}'s library, and {added} half steps in its repertoire")
    return 0


if __name__ == "__main__":
    sys.exit(report_errors(lambda: main(), prog="half_steps.py"))
