"""The package layout (docs/architecture.md): imports run only downward, each
package says what it owns, and no command-line function is over 80 lines.
Pure static checks of the source; nothing is imported or simulated."""

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "bsdrake"
# A package may import only packages of a lower rank (and itself); equal
# ranks are siblings that do not import each other.
RANKS = {
    "core": 0,
    "robot": 1,
    "output": 2,
    "evaluation": 2,
    "library": 3,
    "search": 4,
    "following": 4,
    "robustness": 5,
    "mapping": 5,
    "cli": 6,
}


def modules() -> list[Path]:
    return sorted(p for p in PACKAGE.rglob("*.py") if p.parent != PACKAGE)


def package_of(path: Path) -> str:
    return path.relative_to(PACKAGE).parts[0]


def imported_packages(path: Path) -> set[str]:
    """The bsdrake packages a module imports (anywhere in it, lazily too)."""
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        names = []
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names = [node.module]
        for name in names:
            parts = name.split(".")
            if parts[0] == "bsdrake" and len(parts) > 1:
                found.add(parts[1])
    return found


def test_every_package_has_a_rank_and_nothing_sits_at_the_top_level():
    packages = {p.name for p in PACKAGE.iterdir() if p.is_dir() and (p / "__init__.py").exists()}
    assert packages - set(RANKS) == set(), "a package without a rank"
    loose = sorted(p.name for p in PACKAGE.glob("*.py") if p.name not in ("__init__.py", "__main__.py"))
    assert loose == [], f"modules outside a package: {loose}"


@pytest.mark.parametrize("path", modules(), ids=lambda p: str(p.relative_to(PACKAGE)))
def test_imports_run_only_downward(path):
    own = package_of(path)
    upward = {
        other for other in imported_packages(path) - {own} if other not in RANKS or RANKS[other] >= RANKS[own]
    }
    assert not upward, f"{path.relative_to(PACKAGE)} ({own}) imports {sorted(upward)}, not below it"


def test_each_package_says_in_two_lines_what_it_owns_and_may_import():
    for init in PACKAGE.glob("*/__init__.py"):
        doc = ast.get_docstring(ast.parse(init.read_text()))
        assert doc and len(doc.splitlines()) == 2, f"{init}: docstring of two lines"
        assert "import" in doc.lower(), f"{init}: says what it may import"


def test_no_command_line_function_is_over_80_lines():
    long = []
    for path in (PACKAGE / "cli").glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                length = node.end_lineno - node.lineno + 1
                if length > 80:
                    long.append(f"{path.name}:{node.name} ({length} lines)")
    assert not long, long
