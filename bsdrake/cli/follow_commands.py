"""Commands that follow paths with a primitive library: follow."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

from bsdrake.cli.options import add_output_options, add_scenario_options, scenario_of
from bsdrake.following.paths import RULES, TRIAL_RULES


def follow_path(
    scenario,
    path,
    library,
    out: Path,
    replay_file: Path | None = None,
    repertoire=(),
    damage_maps=(),
    move_maps=(),
):
    """Follow a path, write its outputs (and a replay); returns (result, files written)."""
    from bsdrake.cli.robot_commands import new_replay
    from bsdrake.following.follower import PathFollower, write_follow_outputs

    replay = new_replay(replay_file)
    meshcat = replay.meshcat if replay else None
    follower = PathFollower(
        scenario,
        path,
        library,
        meshcat=meshcat,
        repertoire=repertoire,
        damage_maps=damage_maps,
        move_maps=move_maps,
    )
    result, trajectory, log = replay.record(follower.run, path) if replay else follower.run()
    written = write_follow_outputs(
        Path(out), result, trajectory, log, path, follower.candidates, len(follower.library)
    )
    if replay is not None:
        written.append(replay.save(replay_file))
    return result, written


def follow_summary(path, result) -> str:
    return (
        f"{path.name} ({path.selection} rule): "
        f"{'reached' if result.reached else 'stopped: ' + result.stop_reason}, "
        f"final error {result.final_error_mm:.1f} mm, cross-track max "
        f"{result.max_cross_track_mm:.1f} mm / RMS {result.rms_cross_track_mm:.1f} mm "
        f"(at step ends {result.max_step_end_cross_track_mm:.1f} mm), "
        f"{result.steps} primitives, {result.transitions} transitions, "
        f"{result.sim_time_s:.1f} s sim"
    )


def cmd_follow(args) -> int:
    from bsdrake.following.follower import check_end_heading, load_primitives
    from bsdrake.following.paths import load_path
    from bsdrake.library.move_maps import library_move_maps

    path = load_path(args.path)  # a bad path file is named before the library is read
    scenario = scenario_of(args, [args.library])
    if args.selection:
        path = dataclasses.replace(path, selection=args.selection)
    library, repertoire, maps = load_primitives(args.library, scenario)
    check_end_heading(path, library, args.path, args.library)
    move_maps = library_move_maps(args.library, scenario) if path.selection in TRIAL_RULES else []
    result, written = follow_path(
        scenario, path, library, Path(args.out), args.replay, repertoire, maps, move_maps
    )
    if args.json:
        print(json.dumps(result.to_json(), sort_keys=True))
    else:
        print(follow_summary(path, result))
        print(f"wrote {', '.join(str(p) for p in written)}")
    return 0


def add_commands(sub) -> None:
    fol = sub.add_parser("follow", help="follow a path by chaining the evolved primitives")
    fol.add_argument("--path", type=Path, required=True, help="path YAML")
    fol.add_argument("--library", type=Path, required=True, help="primitives.yaml")
    add_scenario_options(fol)
    fol.add_argument("--out", type=Path, required=True, help="output folder")
    fol.add_argument(
        "--selection",
        choices=RULES,
        default=None,
        help="the selector's rule (default: the path file's, else paper)",
    )
    add_output_options(fol)
    fol.set_defaults(func=cmd_follow)
