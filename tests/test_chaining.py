"""The chaining matrix and the library builder.

Two tests run the real plant (a one-primitive library); the rest use a
stand-in back end that returns hand-made moves, to test the pure logic of
scoring pairs and choosing candidates (no plant there, by design)."""

import json
import math

import pytest
import yaml

from bsdrake.library.builder import Candidate, build_chaining_library, read_candidates
from bsdrake.library.chaining import SECOND_PLAYS, chain_matrix, pair_result, write_chain
from bsdrake.library.primitives import Primitive
from bsdrake.robot.encoding import chromosome_from_hex
from bsdrake.search.executors import SerialBackend
from tests.conftest import run_bsdrake
from tests.test_follow import PRIMITIVE


class MovesBackend:
    """Stand-in back end (pure logic only): `moves(first, second)` gives the
    second's move after the first; the first always moves as in its record."""

    def __init__(self, moves):
        self.moves, self.calls = moves, 0

    def map(self, task, arg_tuples):
        out = []
        for (programs,) in arg_tuples:
            self.calls += 1
            first, second = programs[0][0], programs[1][0]
            out.append(
                {
                    "moves": [[20.0, 0.0, 0.0]] + [list(self.moves(first, second))] * SECOND_PLAYS,
                    "faults": [[]] * (1 + SECOND_PLAYS),
                }
            )
        return out


def primitive(name, dx, dy, fitness=1.0, chromosome=None):
    return Primitive(float(name), (chromosome or f"{int(name):030x}",), dx, dy, 0.0, fitness=fitness)


def hand_record(
    digit: str, fitness: float, direction: float = 45.0, failed: bool = False, off_home: int = 0, **extra
):
    """A made-up evaluation record (pure logic tests): one state of 30 `digit`s."""
    from bsdrake.evaluation.record import EvaluationRecord

    return EvaluationRecord(
        direction, [digit * 30], 1, fitness, 1.0, 1.0, 0, off_home, 1.0, 1.0, 0.0, 2, 1.0, [], failed, **extra
    )


def test_a_synthetic_matrix_flags_the_pair_that_breaks(tmp_path):
    a, b = primitive(0, 20, 0), primitive(90, 0, 20)

    def moves(first, second):  # b, after a, moves 6 mm short; everything else as in the library
        if (first, second) == (a.chromosome[0], b.chromosome[0]):
            return (0.0, 14.0, 0.5)
        return (20.0, 0.0, 0.0) if second == a.chromosome[0] else (0.0, 20.0, 0.0)

    matrix = chain_matrix(MovesBackend(moves), [a, b])
    summary = matrix.summary(3.0, 2.0)
    assert summary["pairs"] == 4 and summary["bad_pairs"] == ["0->90"]
    assert summary["max_error_mm"] == pytest.approx(6.0) and summary["median_error_mm"] == 0.0
    written = write_chain(tmp_path, matrix, "synthetic")
    data = json.loads((tmp_path / "chain.json").read_text())
    assert data["primitives"] == ["0", "90"] and len(data["pairs"]) == 4
    assert all(p.stat().st_size > 2000 for p in written if p.suffix in (".png", ".svg"))
    # A heading error alone makes a pair bad too.
    assert pair_result(a, a, {"moves": [[20, 0, 0], [20, 0, 2.5], [20, 0, 0]], "faults": []}).is_bad(3.0, 2.0)


def test_the_builder_prefers_a_chaining_candidate_over_a_better_f_one(tmp_path):
    """90's best-F candidate breaks when played after 0; its second candidate,
    0.5 mm worse in F, chains.  The builder must choose the second."""
    zero = Candidate(primitive(0, 20, 0, 1.0, "a" * 30), "a" * 30)
    best = Candidate(primitive(90, 0, 20, 2.0, "b" * 30), "b" * 30)
    second = Candidate(primitive(90, 0, 20, 2.5, "c" * 30), "c" * 30)

    def moves(first, then):
        if (first, then) == ("a" * 30, "b" * 30):
            return (5.0, 12.0, 0.0)  # best-F 90 after 0: 9.4 mm off
        return {"a": (20.0, 0.0, 0.0), "b": (0.0, 20.0, 0.0), "c": (0.0, 20.0, 0.0)}[then[0]]

    backend = MovesBackend(moves)
    result = build_chaining_library(
        {"0": [zero], "90": [best, second]},
        backend,
        3.0,
        2.0,
        max_swaps=5,
        pairs_file=tmp_path / "pairs.jsonl",
        progress=lambda line: None,
    )
    assert result.chains
    assert [p.chromosome[0] for p in result.library] == ["a" * 30, "c" * 30]
    assert [p.rank for p in result.library] == [None, None]  # ranks come from read_candidates
    assert "0->90" in result.log[0]["bad_pairs"] and result.log[0]["swapped"] == "90"
    assert result.log[-1]["bad_pairs"] == []
    # The pair log makes a second build simulate nothing.
    again = MovesBackend(moves)
    build_chaining_library(
        {"0": [zero], "90": [best, second]},
        again,
        3.0,
        2.0,
        5,
        tmp_path / "pairs.jsonl",
        progress=lambda line: None,
    )
    assert backend.calls == 7 and again.calls == 0


def test_a_pair_log_measured_on_another_robot_stops_the_build(tmp_path):
    """Pure logic (a stand-in backend): the pair log names the robot its
    moves were measured on; a build on another robot in the same folder is
    a one-line error naming the log and the first key that differs, not a
    library chosen by moves of the other robot."""
    from bsdrake.core.errors import UserError
    from bsdrake.core.scenario import load_scenario
    from bsdrake.library.builder import measured_on

    zero = Candidate(primitive(0, 20, 0, 1.0, "a" * 30), "a" * 30)
    log = tmp_path / "pairs.jsonl"
    own = measured_on(load_scenario())
    args = ({"0": [zero]}, MovesBackend(lambda first, then: (20.0, 0.0, 0.0)), 3.0, 2.0, 5, log)
    build_chaining_library(*args, progress=lambda line: None, scenario=own)
    assert json.loads(log.read_text().splitlines()[0]) == {"measured_on": own}
    build_chaining_library(*args, progress=lambda line: None, scenario=own)  # the same robot: reused
    # How the selector reads its pose does not change a pair's move: reused too.
    filtered = measured_on(load_scenario(overrides={"sensing": {"pose_filter": True}}))
    assert filtered == own
    other = measured_on(load_scenario(overrides={"robot": {"leg_bumpers": True}}))
    with pytest.raises(UserError, match="robot.leg_bumpers = False there, True here") as error:
        build_chaining_library(*args, progress=lambda line: None, scenario=other)
    assert str(log) in str(error.value) and "\n" not in str(error.value)


def test_a_bad_pair_swaps_its_second_whose_move_it_measured(tmp_path):
    """Pure logic (a stand-in backend): 90 played after 0 is off, after 90 or
    180 it is not.  0 and 90 are each in that one bad pair and both have a next
    candidate; the pair measured 90's move, so 90 is swapped, although 0's F is
    the smaller."""
    zero = Candidate(primitive(0, 20, 0, 1.0, "a" * 30), "a" * 30)
    other_zero = Candidate(primitive(0, 20, 0, 1.5, "d" * 30), "d" * 30)
    best = Candidate(primitive(90, 0, 20, 2.0, "b" * 30), "b" * 30)
    second = Candidate(primitive(90, 0, 20, 2.5, "c" * 30), "c" * 30)
    back = Candidate(primitive(180, -20, 0, 2.0, "e" * 30), "e" * 30)
    own = {"a": (20.0, 0.0, 0.0), "d": (20.0, 0.0, 0.0), "b": (0.0, 20.0, 0.0), "c": (0.0, 20.0, 0.0)}
    own["e"] = (-20.0, 0.0, 0.0)

    def moves(first, then):
        return (5.0, 12.0, 0.0) if (first[0], then[0]) == ("a", "b") else own[then[0]]

    result = build_chaining_library(
        {"0": [zero, other_zero], "90": [best, second], "180": [back]},
        MovesBackend(moves),
        3.0,
        2.0,
        max_swaps=5,
        progress=lambda line: None,
    )
    assert result.log[0]["bad_pairs"] == ["0->90"] and result.log[0]["swapped"] == "90"
    assert result.chains and [p.chromosome[0] for p in result.library] == ["a" * 30, "c" * 30, "e" * 30]


def test_candidates_are_the_runs_records_in_order_of_f(tmp_path):
    from bsdrake.evaluation.record import append_log

    records = [
        hand_record("1", 5.0),
        hand_record("2", 3.0, off_home=2),  # off HOME
        hand_record("3", 4.0),
        hand_record("4", 1000.0, failed=True, off_home=30),
    ]
    append_log(tmp_path / "evaluations.jsonl", records)
    candidates = read_candidates(tmp_path, 10, "run")
    assert [c.key for c in candidates] == ["3" * 30, "1" * 30]
    assert [(c.primitive.rank, c.primitive.run) for c in candidates] == [(0, "run"), (1, "run")]


def test_a_compressed_log_reads_as_the_plain_one_and_is_made_plain_to_append(tmp_path):
    """Pure logic (hand-made records): committed logs are kept as evaluations.jsonl.gz."""
    import gzip

    from bsdrake.core.errors import UserError
    from bsdrake.evaluation.record import append_log, has_log, log_file, read_log

    plain = tmp_path / "evaluations.jsonl"
    append_log(plain, [hand_record("1", 5.0), hand_record("3", 4.0)])
    records = list(read_log(plain))
    packed = tmp_path / "evaluations.jsonl.gz"
    packed.write_bytes(gzip.compress(plain.read_bytes(), mtime=0))
    plain.unlink()
    assert has_log(tmp_path) and log_file(plain) == packed
    assert list(read_log(plain)) == records and read_candidates(tmp_path, 10, "run")
    append_log(plain, [hand_record("5", 3.0)], keep_lines=2)  # a run extended from it
    assert not packed.exists() and [k[0] for k, _ in read_log(plain)] == ["1", "3", "5"]
    packed.write_bytes(gzip.compress(plain.read_bytes())[:-20])  # cut short
    plain.unlink()
    with pytest.raises(UserError, match="evaluations.jsonl.gz: corrupt evaluation log"):
        list(read_log(plain))


def test_a_swing_cap_leaves_out_lunges_and_ranks_the_rest_by_f(tmp_path):
    """Pure logic (hand-made records): with library.max_swing_mm the cap stands in
    for the swing term; without it, the run's objective ranks."""
    from bsdrake.evaluation.record import append_log

    records = [
        hand_record("1", 1.0, d_swing_mm=30.0, objective=6.0),  # the best F, but a lunge
        hand_record("2", 3.0, d_swing_mm=12.0, objective=3.5),
        hand_record("3", 2.0, d_swing_mm=14.0, objective=4.0),  # a better F than "2", a worse objective
        hand_record("4", 0.5),  # no swing measured: cannot show it stays under
    ]
    append_log(tmp_path / "evaluations.jsonl", records)
    assert [c.key[0] for c in read_candidates(tmp_path, 10, "run")] == ["4", "2", "3", "1"]
    capped = read_candidates(tmp_path, 10, "run", max_swing_mm=15.0)
    assert [c.key[0] for c in capped] == ["3", "2"]
    assert [c.score for c in capped] == [2.0, 3.0]


def test_a_swing_cap_that_empties_a_goal_is_a_user_error(tmp_path):
    """Pure logic (hand-made records): a goal whose every record lunges must
    not drop out of the library unnoticed."""
    from bsdrake.core.errors import UserError
    from bsdrake.evaluation.record import append_log
    from bsdrake.library.builder import candidates_by_goal

    for direction, swing in ((45.0, 12.0), (180.0, 30.0)):
        run = tmp_path / f"run_{int(direction)}"
        run.mkdir()
        (run / "run.json").write_text(json.dumps({"direction_deg": direction, "seed": 1}))
        append_log(run / "evaluations.jsonl", [hand_record("1", 1.0, direction, d_swing_mm=swing)])
    runs = sorted(tmp_path.glob("run_*"))
    assert [len(c) for c in candidates_by_goal(tmp_path, runs, 10, 35.0).values()] == [1, 1]
    with pytest.raises(UserError, match=r"library.max_swing_mm = 15: .*direction_180"):
        candidates_by_goal(tmp_path, runs, 10, 15.0)


def test_runs_whose_records_all_left_modules_off_home_are_one_line_naming_the_folder(tmp_path):
    """Pure logic (hand-made records): when no record of any run can be
    chained, write_library names the library folder and writes nothing."""
    from bsdrake.core.errors import UserError
    from bsdrake.core.scenario import LibraryConfig
    from bsdrake.evaluation.record import append_log
    from bsdrake.library.builder import write_library

    runs = []
    for direction in (45.0, 135.0):
        run = tmp_path / f"run_{int(direction)}"
        run.mkdir()
        (run / "run.json").write_text(json.dumps({"direction_deg": direction, "seed": 1}))
        append_log(run / "evaluations.jsonl", [hand_record("1", 9.0, direction, off_home=2)])
        append_log(run / "evaluations.jsonl", [hand_record("2", 1000.0, direction, failed=True)])
        runs.append(run)
    out = tmp_path / "library"
    with pytest.raises(UserError, match=r"library: no chaining library: every record of the 2 runs"):
        write_library(out, runs, None, LibraryConfig())
    assert not (out / "primitives.yaml").exists()


def test_a_library_built_on_another_robot_records_it_and_one_on_the_default_does_not(tmp_path):
    """Pure logic (hand-made records, the stand-in back end): the library's
    `scenario:` names the robot keys that differ from models/default.yaml."""
    import yaml

    from bsdrake.core.scenario import LibraryConfig, load_scenario
    from bsdrake.evaluation.record import append_log
    from bsdrake.library.builder import write_library
    from bsdrake.library.primitives import library_scenario

    run = tmp_path / "run_0"
    run.mkdir()
    (run / "run.json").write_text(json.dumps({"direction_deg": 0.0, "seed": 1}))
    append_log(run / "evaluations.jsonl", [hand_record("1", 1.0, 0.0)])
    backend = MovesBackend(lambda first, second: (20.0, 0.0, 0.0))
    bumpers = load_scenario(overrides={"robot": {"leg_bumpers": True, "friction": 0.6}})
    write_library(tmp_path / "bumpers", [run], backend, LibraryConfig(), scenario=bumpers)
    assert library_scenario(tmp_path / "bumpers" / "primitives.yaml") == {
        "robot": {"leg_bumpers": True, "friction": 0.6}
    }
    write_library(tmp_path / "default", [run], backend, LibraryConfig(), scenario=load_scenario())
    assert "scenario" not in yaml.safe_load((tmp_path / "default" / "primitives.yaml").read_text())


def test_a_real_primitive_repeats_its_move_when_chained(scenario):
    """On the plant: the one-primitive library's matrix (the primitive after itself)."""
    from bsdrake.evaluation.evaluator import Evaluator

    evaluator = Evaluator(scenario)
    record = evaluator.evaluate(chromosome_from_hex(PRIMITIVE, 30, 1, 6), 0.0)
    lib = [Primitive(0.0, tuple(PRIMITIVE), record.dx_mm, record.dy_mm, record.yaw_deg)]
    matrix = chain_matrix(SerialBackend(scenario, evaluator), lib)
    pair = matrix.pairs[("0", "0")]
    assert len(pair.moves) == SECOND_PLAYS
    step = math.hypot(record.dx_mm, record.dy_mm)
    for dx, dy, _ in pair.moves:  # it really moves, each time about as it did from the start
        assert math.hypot(dx, dy) > 0.5 * step
    assert pair.error_mm < 3.0 and pair.error_deg < 2.0


def test_chain_command_prints_the_summary(tmp_path):
    result = run_bsdrake("simulate", "--direction", "0", "--chromosome", *PRIMITIVE, "--json")
    record = json.loads(result.stdout)
    library = {
        "primitives": [
            {
                "kind": "translation",
                "direction_deg": 0.0,
                "chromosome": PRIMITIVE,
                "dx_mm": record["dx_mm"],
                "dy_mm": record["dy_mm"],
                "yaw_deg": record["yaw_deg"],
            }
        ]
    }
    (tmp_path / "lib.yaml").write_text(yaml.safe_dump(library))
    chain = run_bsdrake(
        "chain", "--library", str(tmp_path / "lib.yaml"), "--out", str(tmp_path / "out"), "--json"
    )
    assert chain.returncode == 0, chain.stderr
    summary = json.loads(chain.stdout)
    assert summary["pairs"] == 1 and summary["bad_pairs"] == []
    assert summary["max_error_mm"] == summary["median_error_mm"] < 3.0
    assert (tmp_path / "out" / "chain.png").stat().st_size > 5000
    assert (tmp_path / "out" / "chain.svg").exists()


def test_the_builder_rejects_a_primitive_that_consistently_does_less_when_chained(tmp_path):
    """Pure logic: 90's best-F candidate repeats itself consistently once chained,
    but 6 mm short of the move it was evolved for; the builder takes the next one."""
    zero = Candidate(primitive(0, 20, 0, 1.0, "a" * 30), "a" * 30)
    short = Candidate(primitive(90, 0, 20, 2.0, "b" * 30), "b" * 30)
    full = Candidate(primitive(90, 0, 20, 3.0, "c" * 30), "c" * 30)

    def moves(first, then):
        return {"a": (20.0, 0.0, 0.0), "b": (0.0, 14.0, 0.0), "c": (0.0, 20.0, 0.0)}[then[0]]

    result = build_chaining_library(
        {"0": [zero], "90": [short, full]},
        MovesBackend(moves),
        3.0,
        2.0,
        max_swaps=3,
        progress=lambda line: None,
    )
    assert result.log[0]["bad_pairs"] == [] and result.log[0]["drifted"] == ["90"]
    assert result.chains and result.library[1].chromosome[0] == "c" * 30


# The first turn the local search found (beyond/rotation_ccw): +10.9 deg
# from the initial posture, about nothing when played again.
PRISTINE_TURN = ("6c8c23642950ba48df336094749a1d", "5c8c24653a607649cf626094739a4c")


def test_fitness_plays_scores_the_worse_play_in_its_own_frame(scenario):
    """On the plant: with fitness.plays 2 a record is the worse of two
    back-to-back plays, and that play's move is the one play_chain measures."""
    import dataclasses

    from bsdrake.core.planar import move_in_frame
    from bsdrake.evaluation.evaluator import Evaluator
    from bsdrake.evaluation.goals import Rotation

    twice = dataclasses.replace(scenario, fitness=dataclasses.replace(scenario.fitness, plays=2))
    once_evaluator, twice_evaluator = Evaluator(scenario), Evaluator(twice)
    turn = chromosome_from_hex(PRISTINE_TURN, 30, 1, 6)
    once = once_evaluator.evaluate(turn, Rotation("ccw"))
    both = twice_evaluator.evaluate(turn, Rotation("ccw"))
    poses, _ = twice_evaluator.play_chain([turn, turn])
    second = move_in_frame(poses[1], poses[2])
    assert once.yaw_deg > 10.0 and abs(second[2]) < 5.0  # it turns only from the initial posture
    assert both.fitness > once.fitness + 5.0
    assert math.hypot(both.dx_mm - second[0], both.dy_mm - second[1]) < 0.2
    assert abs(both.yaw_deg - second[2]) < 0.1
    assert any(f.startswith("play2:") for f in both.faults)
    # A primitive that repeats its move keeps about its F.
    step = chromosome_from_hex(PRIMITIVE, 30, 1, 6)
    assert abs(twice_evaluator.evaluate(step, 0.0).fitness - once_evaluator.evaluate(step, 0.0).fitness) < 3.0


def test_fitness_played_after_scores_the_candidate_after_each_listed_chromosome(scenario):
    """On the plant: with fitness.played_after a record is the worst of the
    candidate's plays, its first and the one after each listed chromosome,
    each in its own frame; the listed chromosome's own move is never scored."""
    import dataclasses

    from bsdrake.core.planar import move_in_frame
    from bsdrake.evaluation.evaluator import Evaluator

    after = dataclasses.replace(
        scenario, fitness=dataclasses.replace(scenario.fitness, played_after=[list(PRISTINE_TURN)])
    )
    once_evaluator, after_evaluator = Evaluator(scenario), Evaluator(after)
    step, turn = chromosome_from_hex(PRIMITIVE, 30, 1, 6), chromosome_from_hex(PRISTINE_TURN, 30, 1, 6)
    once = once_evaluator.evaluate(step, 0.0)
    scored = after_evaluator.evaluate(step, 0.0)
    poses, _ = after_evaluator.play_chain([step, turn, step])
    moves = [move_in_frame(poses[k], poses[k + 1]) for k in range(3)]
    # the listed chromosome's move is told apart from the step's
    assert min(math.hypot(moves[1][0] - m[0], moves[1][1] - m[1]) for m in (moves[0], moves[2])) > 5.0

    def is_move(m) -> bool:
        return math.hypot(scored.dx_mm - m[0], scored.dy_mm - m[1]) < 0.2 and abs(scored.yaw_deg - m[2]) < 0.1

    assert (is_move(moves[0]) or is_move(moves[2])) and not is_move(moves[1])
    assert scored.fitness >= once.fitness - 0.2  # the first play is the single play
    assert scored.sim_time_s > 2.5 * once.sim_time_s


def test_fitness_plays_score_mean_averages_the_plays(scenario):
    """On the plant: with fitness.plays_score mean, the record of two plays
    is their mean (F and move), not the worse one; the first play is the
    single play and the worse is the second (the turn that turns only from
    the initial posture)."""
    import dataclasses

    from bsdrake.evaluation.evaluator import Evaluator
    from bsdrake.evaluation.goals import Rotation

    def evaluator(**fitness) -> Evaluator:
        fitness_config = dataclasses.replace(scenario.fitness, **fitness)
        return Evaluator(dataclasses.replace(scenario, fitness=fitness_config))

    turn = chromosome_from_hex(PRISTINE_TURN, 30, 1, 6)
    once = evaluator().evaluate(turn, Rotation("ccw"))
    worst = evaluator(plays=2).evaluate(turn, Rotation("ccw"))
    mean = evaluator(plays=2, plays_score="mean").evaluate(turn, Rotation("ccw"))
    assert worst.fitness > once.fitness + 5.0  # the second play is the worse
    assert mean.fitness == pytest.approx((once.fitness + worst.fitness) / 2, abs=0.2)
    assert mean.yaw_deg == pytest.approx((once.yaw_deg + worst.yaw_deg) / 2, abs=0.1)
    assert mean.n_off_home == max(once.n_off_home, worst.n_off_home)
