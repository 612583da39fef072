"""The README and docs stay true: every link resolves to a file in the
repository (and a `#section` to a heading of that page), nothing points to
a document that is not here, and every
```console example (a `$ ` command, then exactly what it prints) is run and
its output compared with what the page shows."""

import json
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

from bsdrake.evaluation.record import LOG_FILE, read_log

ROOT = Path(__file__).resolve().parents[1]
ROBUSTNESS = ROOT / "studies" / "results" / "robustness"
PAGES = [
    ROOT / "README.md",
    *sorted((ROOT / "docs").glob("*.md")),
    *sorted((ROOT / "docs" / "journal").glob("*.md")),
    ROOT / "studies" / "README.md",
    ROOT / "studies" / "experiments" / "README.md",
    ROBUSTNESS / "README.md",
]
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


def test_the_results_page_says_what_stands_in_at_most_40_kb():
    """How results were reached goes to docs/journal/, not to the results page."""
    assert len((ROOT / "docs" / "results.md").read_bytes()) <= 40_000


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
    # The results page holds the standing Table 2 whole, and the others' F.
    results_page = (ROOT / "docs" / "results.md").read_text()
    rows = [
        line for line in (results / "table2-paper-c30" / "table2.md").read_text().splitlines() if "°" in line
    ]
    assert len(rows) == 8 and all(row in results_page for row in rows)
    c100 = ", ".join(f"{expected['F, C = 100 (best of the run)'][d]:.2f}" for d in DIRECTIONS_DEG)
    assert f"F {c100} at 0°" in " ".join(results_page.split())
    local = " | ".join(f"{expected['F, local search (ours)'][d]:.2f}" for d in DIRECTIONS_DEG)
    assert f"| F, local search | {local} |" in results_page


def test_the_readme_trials_numbers_are_the_committed_study():
    """The median best F of each variant, in the study table's order."""
    text = (ROOT / "README.md").read_text()
    table = re.search(r"\*\*Trials\*\* .*?\n\n(.*?)\n\n", text, flags=re.S).group(1)
    study = (ROOT / "studies" / "results" / "trials" / "trials_study.md").read_text()
    medians = [line.split("|")[6].strip() for line in study.splitlines()[2:]]
    assert len(medians) == 6
    assert re.findall(r"\d+\.\d\d", table.splitlines()[-1]) == medians


def test_the_library_that_does_not_lunge_is_what_the_readme_says():
    """The README's no-lunge figures are copied by hand; they must match the
    committed library, its runs' records and the path suite run with it (and
    the map's row, the suite run with the map rule)."""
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
    text = (ROOT / "README.md").read_text()
    suite_paths = {f.stem for f in (ROOT / "studies" / "paths").glob("*.yaml")}
    assert len(suite_paths) == 10
    for label, suite, rule, centre in (
        ("no-lunge library", "path-suite-no-lunge", "adaptive", "{:.1f}"),
        ("C = 30 library", "path-suite-c30", "adaptive", "{:.0f}"),
        ("map of moves, map rule", "map/suite", "map", "{:.1f}"),
    ):
        with open(ROOT / "studies" / "results" / suite / "suite.csv") as f:
            runs = [r for r in csv.DictReader(f) if r["rule"] == rule and r["path"] in suite_paths]
        assert len(runs) == 10, suite
        reached = sum(r["reached"] == "True" for r in runs)
        step_ends = max(float(r["max_step_end_cross_track_mm"]) for r in runs)
        deviation = centre.format(max(float(r["max_cross_track_mm"]) for r in runs))
        row = f"| {reached} of {len(runs)} | {step_ends:.1f} mm | {deviation} mm |"
        assert readme_table_row(text, label) == row.strip("| ").split(" | "), label


RULES_OF_HOLDOUT9 = ("nominal+paper", "robust+recovery", "map+trial")
RULES_OF_HOLDOUT10 = ("nominal+paper", "robust+recovery", "map+safe")


def test_the_robustness_figures_are_the_committed_studies():
    """The README's and the results page's ok counts of the study and the
    held-out files are copied by hand from the committed tables."""
    import csv

    def ok_of(study: str, rule: str) -> tuple[int, int]:
        with open(ROBUSTNESS / study / "robustness.csv") as f:
            runs = [r for r in csv.DictReader(f) if r["rule"] == rule]
        return sum(r["ok"] == "True" for r in runs), len(runs)

    files = ("holdout", "holdout2", "holdout3", "holdout4", "holdout5", "holdout6", "holdout8")
    best = [ok_of(h, "robust+recovery") for h in files]
    paper = [ok_of("holdout5-paper" if h == "holdout5" else h, "nominal+paper") for h in files]
    assert [n for _, n in best] == [n for _, n in paper]
    runs, best_ok, paper_ok = sum(n for _, n in best), sum(k for k, _ in best), sum(k for k, _ in paper)
    study_best, study_paper = (
        ok_of("study-evolved2", "robust+recovery"),
        ok_of("study-bumpers", "nominal+paper"),
    )
    held_paper, held_best, held_trial = (ok_of("holdout9", rule) for rule in RULES_OF_HOLDOUT9)
    new_paper, new_best, new_safe = (ok_of("holdout10", rule) for rule in RULES_OF_HOLDOUT10)
    study_trial, study_safe = ok_of("study-trial", "map+trial"), ok_of("study-safe", "map+safe")
    readme = (ROOT / "README.md").read_text()
    assert readme_table_row(readme, "nominal library, the paper's rule") == [
        f"{study_paper[0]} of {study_paper[1]}",
        f"{paper_ok} of {runs}",
        f"{held_paper[0]} of {held_paper[1]}",
        f"{new_paper[0]} of {new_paper[1]}",
    ]
    (row,) = [line for line in readme.splitlines() if line.startswith("| recovery rule, [best library]")]
    assert row.endswith(
        f"| {study_best[0]} of {study_best[1]} | {best_ok} of {runs} ({100 * best_ok / runs:.0f}%) "
        f"| {held_best[0]} of {held_best[1]} | {new_best[0]} of {new_best[1]} |"
    )
    (row,) = [line for line in readme.splitlines() if line.startswith("| trial rule, [map of moves]")]
    assert row.endswith(
        f"| {study_trial[0]} of {study_trial[1]} | - | {held_trial[0]} of {held_trial[1]} | - |"
    )
    (row,) = [line for line in readme.splitlines() if line.startswith("| safe rule,")]
    assert row.endswith(f"| {study_safe[0]} of {study_safe[1]} | - | - | {new_safe[0]} of {new_safe[1]} |")
    page = (ROOT / "docs" / "results.md").read_text()
    for h, (k, n), (j, _) in zip(files, best, paper, strict=True):
        (line,) = [line for line in page.splitlines() if line.startswith(f"| [`{h}.yaml`]")]
        cells = [c.strip() for c in line.split("|")[2:-1]]
        assert (
            cells[0] == str(n) and cells[1] == str(k) and re.sub(r"\[(\d+)\].*", r"\1", cells[2]) == str(j)
        ), h
    # The safe rule's table: the study's four controllers, then holdout10's three.
    (line,) = [line for line in page.splitlines() if line.startswith("| **all** |") and line.count("|") == 9]
    counts = [study_paper, study_best, study_trial, study_safe, new_paper, new_best, new_safe]
    assert [c.strip().strip("*") for c in line.split("|")[2:-1]] == [f"{k} of {n}" for k, n in counts]
    totals = f"| **all seven** | **{runs}** | **{best_ok} ({100 * best_ok / runs:.0f}%)** |"
    assert totals in page and f"**{paper_ok} ({100 * paper_ok / runs:.0f}%)**" in page
    assert (
        f"| **{study_best[1] - (study_best[1] - ok_of('study-evolved2', 'robust+recovery')[0])}** |" in page
    )


def test_the_map_of_moves_is_what_the_results_page_says():
    """The results page holds the committed map's own tables (map.md) row for
    row, and its suite table the committed suites' rows."""
    import csv

    folder = ROOT / "studies" / "results" / "map"
    page = (ROOT / "docs" / "results.md").read_text()
    rows = [line for line in (folder / "map.md").read_text().splitlines() if line.startswith("| ")]
    assert len(rows) >= 14 and all(row in page for row in rows)
    stats = json.loads((folder / "map.json").read_text())["stats"]
    headline = (ROOT / "README.md").read_text().split("**The map of moves**")[1].split("\n\n")[0]
    assert f"{stats['measurements']:,} simulations" in headline
    assert f"{stats['step_cells']:,} cells of 5-40 mm" in headline
    assert f"{stats['good_step_cells']} with F <= 3 mm" in headline
    section = page.split("## The map of moves")[1].split("\n## ")[0]
    for suite, rule in (("suite", "map"), ("suite-no-lunge", "adaptive")):
        with open(folder / suite / "suite.csv") as f:
            for r in csv.DictReader(f):
                (line,) = [line for line in section.splitlines() if line.startswith(f"| {r['path']} |")]
                cells = [c.strip() for c in line.split("|")[2:-1]]
                at = 0 if rule == "map" else 4
                assert ("not reached" in cells[at]) == (r["reached"] != "True"), (suite, r["path"])
                assert [cells[at].split(",")[0], *cells[at + 1 : at + 4]] == [
                    r["steps"],
                    f"{float(r['max_step_end_cross_track_mm']):.1f}",
                    f"{float(r['max_cross_track_mm']):.1f}",
                    f"{float(r['rms_cross_track_mm']):.1f}",
                ], (suite, r["path"])
