"""The package diagram: bsdrake's packages, their modules, and which imports which.

Read from the source itself (the import statements, as text), so the
picture in docs/architecture.md cannot drift from the code; a test keeps
the committed diagrams/packages.dot current.
"""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parents[1]


def package_imports(root: Path = PACKAGE_DIR) -> dict[str, dict[str, list[str]]]:
    """Package -> {module: [bsdrake packages it imports, other than its own]}."""
    packages: dict[str, dict[str, list[str]]] = {}
    for path in sorted(root.rglob("*.py")):
        parts = path.relative_to(root).parts
        if len(parts) < 2 or path.name == "__init__.py":
            continue
        own = parts[0]
        module = "/".join(parts[1:]).removesuffix(".py")
        imported = set()
        for node in ast.walk(ast.parse(path.read_text())):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else []
            if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                names = [node.module]
            imported |= {n.split(".")[1] for n in names if n.startswith("bsdrake.")}
        packages.setdefault(own, {})[module] = sorted(imported - {own})
    return packages


def package_dot(root: Path = PACKAGE_DIR) -> str:
    """A box per package listing its modules, an arrow to each package it
    imports; an import also reached through another package is drawn light."""
    packages = package_imports(root)
    edges = {
        (name, other) for name, modules in packages.items() for deps in modules.values() for other in deps
    }

    def reaches(start: str, goal: str) -> bool:
        frontier, seen = [start], set()
        while frontier:
            node = frontier.pop()
            if node == goal:
                return True
            seen.add(node)
            frontier += [b for a, b in edges if a == node and b not in seen]
        return False

    lines = [
        "digraph packages {",
        "rankdir=TB",
        'node [shape=box, style="rounded,filled", fillcolor="#eef3fb", fontname="Helvetica", '
        'fontsize=11, margin="0.3,0.12"]',
        'edge [color="#444444", arrowsize=0.7]',
        'labelloc="t"',
        'label="bsdrake packages and their modules\\nan arrow points to a package imported '
        '(light: also imported through another)"',
    ]
    for name, modules in packages.items():
        names = sorted(modules)
        rows = "\\n".join(", ".join(names[i : i + 2]) for i in range(0, len(names), 2))
        lines.append(f'"{name}" [label="bsdrake.{name}\\n\\n{rows}"]')
    for a, b in sorted(edges):
        indirect = any(reaches(c, b) for x, c in edges if x == a and c != b)
        lines.append(f'"{a}" -> "{b}"' + (' [color="#c8c8c8"]' if indirect else ""))
    lines.append("}")
    return "\n".join(lines) + "\n"
