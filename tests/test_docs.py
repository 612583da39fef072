"""The README and docs stay true: every link resolves to a file in the
repository (and a `#section` to a heading of that page), nothing points to
a document that is not here, and every
```console example (a `$ ` command, then exactly what it prints) is run and
its output compared with what the page shows."""

import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

from bsdrake.evaluation.record import LOG_FILE, read_log

ROOT = Path(__file__).resolve().parents[1]
ROBUSTNESS = ROOT / "studies" / "results" / "robustness"
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md")), ROBUSTNESS / "README.md"]
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")


def anchors(page: Path) -> set[str]:
    """GitHub's anchors of a Markdown page's headings."""
    headings = re.findall(r"^#+ (.+)$", page.read_text(), flags=re.M)
    return {re.sub(r"[^\w\- ]", "", h.strip().lower()).replace(" ", "-") for h in headings}


def console_examples(page: Path) -> list[tuple[str, str]]:
    """(command, expected output) of every ```console block of a page."""
    examples = []
    for block in re.findall(r"```console\n(.*?)```", page.read_text(), flags=re.S):
        command, output = None, []
        for line in block.splitlines():
            if line.startswith("$ "):
                if command is not None:
                    examples.append((command, "\n".join(output)))
                command, output = line[2:], []
            else:
                output.append(line)
        if command is not None:
            examples.append((command, "\n".join(output)))
    return examples


EXAMPLES = [(page.name, cmd, out) for page in PAGES for cmd, out in console_examples(page)]


def test_the_readme_is_a_front_page():
    text = (ROOT / "README.md").read_text()
    assert len(text.encode()) < 10_500
    quick = re.search(r"## Quick start\n(.*?)\n## ", text, flags=re.S).group(1)
    commands = re.findall(r"```bash\n(.*?)```", quick, flags=re.S)[0].strip().splitlines()
    assert len(commands) == 2
    assert commands[1] in (ROOT / ".ci" / "run").read_text()  # CI runs the test command


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_every_link_resolves_to_a_file_in_the_repository(page):
    for target in LINK.findall(page.read_text()):
        if target.startswith(("http://", "https://", "#")):
            continue
        file, _, anchor = target.partition("#")
        path = (page.parent / file).resolve()
        assert path.exists(), f"{page.name}: {target}"
        assert ROOT in path.parents or path == ROOT
        if anchor and path.suffix == ".md":
            assert anchor in anchors(path), f"{page.name}: {target}: no such heading"


def test_the_robustness_index_names_every_folder_of_results():
    """A folder of robustness results that its index leaves out is one a reader cannot find."""
    linked = {target.split("/")[0] for target in LINK.findall((ROBUSTNESS / "README.md").read_text())}
    entries = {p.name for p in ROBUSTNESS.iterdir()} - {"README.md"}
    assert entries - linked == set(), "not in studies/results/robustness/README.md"


def test_nothing_refers_to_a_document_that_is_not_here():
    files = [
        p
        for p in ROOT.rglob("*")
        if p.suffix in (".py", ".md", ".yaml", ".toml", ".sdf")
        and not any(part in (".venv", "results", ".git") for part in p.parts)
    ]
    for path in files:
        text = path.read_text()
        forbidden = "DESIGN" + ".md"  # the starting spec, which is not in the repository
        assert forbidden not in text and not re.search(r"\bDESIGN D\d", text), path


def test_there_are_examples_to_check():
    assert len(EXAMPLES) >= 4


@pytest.mark.parametrize("page, command, expected", EXAMPLES, ids=[e[1][:60] for e in EXAMPLES])
def test_console_examples_print_what_the_page_shows(page, command, expected, tmp_path):
    argv = shlex.split(command)
    assert argv[0] == "bsdrake", f"{page}: only bsdrake commands are run"
    result = subprocess.run(
        [sys.executable, "-m", "bsdrake", *argv[1:]], capture_output=True, text=True, cwd=ROOT
    )
    shown = (result.stdout + result.stderr).replace("INFO:drake:Meshcat listening", "").strip()
    assert shown == expected.strip(), f"{page}: {command}"


def readme_table_row(text: str, label: str) -> list[str]:
    """The cells after the label of the README table row that starts with it."""
    (line,) = [line for line in text.splitlines() if line.startswith(f"| {label} |")]
    return [cell.strip() for cell in line.split("|")[2:-1]]


def table2_fitness(results: Path) -> tuple[dict[float, float], dict[float, float]]:
    """A Table 2 folder's best F per direction and its chaining library's F."""
    import csv

    import yaml

    with open(results / "table2.csv") as f:
        best = {float(r["direction_deg"]): float(r["fitness"]) for r in csv.DictReader(f)}
    library = yaml.safe_load((results / "primitives.yaml").read_text())["primitives"]
    chained = {p["direction_deg"]: p["fitness"] for p in library if p["kind"] == "translation"}
    return best, chained


def test_the_readme_table2_is_what_the_committed_results_hold():
    """The headline numbers are copied by hand; they must match the files."""
    from bsdrake.search.table2 import DIRECTIONS_DEG, PAPER_TABLE2

    text = (ROOT / "README.md").read_text()
    results = ROOT / "studies" / "results"
    expected = {"F, paper": {d: PAPER_TABLE2[d][0] for d in DIRECTIONS_DEG}}
    for c, folder in (("100", "table2-paper"), ("30", "table2-paper-c30")):
        best, chained = table2_fitness(results / folder)
        expected[f"F, C = {c} (best of the run)"] = best
    expected["F, C = 30 (library that chains)"] = table2_fitness(results / "table2-paper-c30")[1]
    expected["F, local search (ours)"] = table2_fitness(results / "beyond")[0]
    for label, values in expected.items():
        assert readme_table_row(text, label) == [f"{values[d]:.2f}" for d in DIRECTIONS_DEG], label
    results_page = (ROOT / "docs" / "results.md").read_text()
    for folder in ("table2-paper", "table2-paper-c30", "beyond"):
        rows = [line for line in (results / folder / "table2.md").read_text().splitlines() if "°" in line]
        assert len(rows) == 8 and all(row in results_page for row in rows), folder


def test_the_readme_trials_numbers_are_the_committed_study():
    """The median best F of each variant, in the study table's order."""
    text = (ROOT / "README.md").read_text()
    paragraph = re.search(r"\*\*Trials\*\* .*?\n\n", text, flags=re.S).group(0)
    study = (ROOT / "studies" / "results" / "trials" / "trials_study.md").read_text()
    medians = [line.split("|")[6].strip() for line in study.splitlines()[2:]]
    assert len(medians) == 6
    assert re.findall(r"\d+\.\d\d", paragraph) == medians


def test_the_library_that_does_not_lunge_is_what_the_readme_says():
    """The README's no-lunge figures are copied by hand; they must match the
    committed library, its runs' records and the path suite run with it."""
    import csv
    import json
    import os

    import yaml

    folder = ROOT / "studies" / "results" / "beyond" / "no-lunge"
    library = yaml.safe_load((folder / "primitives.yaml").read_text())
    assert library["chain"]["chains"] and library["chain"]["bad_pairs"] == []
    kinds = [p.get("rotation") or p["direction_deg"] for p in library["primitives"]]
    assert kinds == [0.0, 45.0, 90.0, 135.0, 180.0, 225.0, 270.0, 315.0, "cw", "ccw"]
    for p in library["primitives"]:
        run = Path(os.path.normpath(folder / p["run"]))
        records = [r.to_json() for _, r in read_log(run / LOG_FILE)]
        (record,) = {json.dumps(r): r for r in records if r["chromosome"] == p["chromosome"]}.values()
        assert record["d_swing_mm"] <= 15.0, p["run"]
    with open(ROOT / "studies" / "results" / "path-suite-no-lunge" / "suite.csv") as f:
        adaptive = [r for r in csv.DictReader(f) if r["rule"] == "adaptive"]
    assert len(adaptive) == 10 and all(r["reached"] == "True" for r in adaptive)
    deviation = [float(r["max_cross_track_mm"]) for r in adaptive]
    step_ends = [float(r["max_step_end_cross_track_mm"]) for r in adaptive]
    text = (ROOT / "README.md").read_text()
    assert f"within {min(deviation):.1f}-{max(deviation):.1f} mm of every path" in text
    assert f"step ends within {max(step_ends):.1f} mm" in text


def test_the_readme_robustness_figures_are_the_committed_study():
    """The README's reached / ok of the no-lunge study on the default robot,
    with leg bumpers and with diagnosis (the second limp-leg search's maps),
    the limp-leg step ratios with diagnosis, the limp legs within 1.5x in
    perturbed physics and on held-out paths, and the ok runs on the unseen
    and the held-out worlds, are copied by hand from the studies' files."""
    import csv

    def rows_of(study: str, name: str = "robustness.csv") -> list[dict]:
        with open(ROOT / "studies" / "results" / "robustness" / study / name) as f:
            return list(csv.DictReader(f))

    def figures(study: str, rules=("nominal+paper", "nominal+adaptive", "robust+recovery")):
        rows = rows_of(study)
        found = []
        for rule in rules:
            runs = [r for r in rows if r["rule"] == rule]
            assert len(runs) == 100
            reached, ok = (sum(r[key] == "True" for r in runs) for key in ("reached", "ok"))
            found.append(f"{reached} / {ok}")
        return found, rows

    def within_1_5x(rows: list[dict], library: str) -> int:
        return sum(r[f"{library}_reached"] == "True" and float(r[f"{library}_ratio"]) <= 1.5 for r in rows)

    text = " ".join((ROOT / "README.md").read_text().split())
    clean, _ = figures("study-no-lunge")
    assert (
        f"the paper's rule {clean[0]}, the adaptive rule {clean[1]}, a robust library with the "
        f"recovery rule {clean[2]}."
    ) in text
    bumpers, _ = figures("study-bumpers")
    assert f"(docs/model.md): {bumpers[0]}, {bumpers[1]} and {bumpers[2]}." in text
    diagnosed, rows = figures("study-evolved2", ("robust+recovery",))
    recovery = {(r["world"], r["path"]): r for r in rows}
    limp = [(r, recovery[("nominal", p)]) for (w, p), r in recovery.items() if w == "leg3_limp"]
    ok = sum(r["ok"] == "True" for r, _ in limp)
    ratios = [int(r["steps"]) / int(intact["steps"]) for r, intact in limp]
    assert (
        f"robot with a limp leg: {diagnosed[0]}; leg 3 limp, {ok} of {len(limp)} ok in "
        f"{min(ratios):.2f}x-{max(ratios):.2f}x;"
    ) in text
    perturbed = rows_of("limp_legs_evolved2", "diagnosis.csv")
    ok = sum(r["diagnosis_ok"] == "True" for r in perturbed)
    assert (
        f"{within_1_5x(perturbed, 'diagnosis')} of {len(perturbed)} paths within 1.5x "
        f"({within_1_5x(perturbed, 'robust')} without), {ok} ok;"
    ) in text
    heldout = rows_of("limp_legs_heldout_evolved2", "diagnosis.csv")
    assert f"on held-out paths, {within_1_5x(heldout, 'diagnosis')} of {len(heldout)}." in text
    recovery = [r["ok"] == "True" for r in rows_of("unseen-evolved2") if r["rule"] == "robust+recovery"]
    paper = [r["ok"] == "True" for r in rows_of("unseen-diagnosis") if r["rule"] == "nominal+paper"]
    assert (
        f"worlds written later, {sum(recovery)} of {len(recovery)} ok (the paper's rule: {sum(paper)})"
        in text
    )
    files = ("holdout", "holdout2", "holdout3", "holdout4", "holdout5", "holdout6", "holdout8")
    held_out = [r for h in files for r in rows_of(h)] + rows_of("holdout5-paper")
    every = [r["ok"] == "True" for r in held_out if r["rule"] == "robust+recovery"]
    paper = [r["ok"] == "True" for r in held_out if r["rule"] == "nominal+paper"]
    assert len(paper) == len(every)
    filtered = [r["ok"] == "True" for h in files for r in rows_of(f"{h}-pose-filter")]
    assert len(filtered) == len(every)
    held_out_figures = (
        f"on {len(every)} held out, {sum(every)} ({sum(paper)}), {sum(filtered)} with a pose filter"
    )
    assert held_out_figures in text
    recovery = [r["ok"] == "True" for h in files[:3] for r in rows_of(h) if r["rule"] == "robust+recovery"]
    # Told its world: the better of the robust library and the library
    # chosen again there, in each held-out world where a run failed.
    told = [
        r
        for h in ("holdout", "holdout2", "holdout3")
        for r in rows_of(f"damage_library-heldout/{h}", "damage_library.csv")
    ]
    better = sum("True" in (r["robust_ok"], r["chosen_again_ok"]) for r in told)
    told_ok = sum(r["robust_ok"] == "True" for r in told)
    # Every held-out run outside those worlds is ok, so the bound covers them all.
    assert told_ok == sum(recovery) - (len(recovery) - len(told))
    assert f"Told its world, at most {sum(recovery) - told_ok + better} of the first {len(recovery)}:" in text
