"""How long a controller takes to adapt, read from a run's decision log
(the trial rule's: each decision point's move error and simulated time).

Intelligent Trial and Error's figure: from the first move that missed what
the rule expected of it by more than the tolerances, the plays (and the
simulated seconds) until a move lands within them again.
"""

from __future__ import annotations

from collections.abc import Sequence


def adaptation(decisions: Sequence[dict], tolerances: tuple[float, float]) -> tuple[int, float] | None:
    """(plays, simulated seconds) from the first wrong move to the next one
    within `tolerances` [mm, deg]; None if no move was wrong or the log has
    no move errors; plays to the end of the run if none came back."""
    rows = [r for r in decisions if r.get("move_error_mm") is not None]
    wrong = [k for k, r in enumerate(rows) if _missed(r, tolerances)]
    if not wrong:
        return None
    first = wrong[0]
    back = next((k for k in range(first + 1, len(rows)) if not _missed(rows[k], tolerances)), len(rows) - 1)
    return back - first, float(rows[back]["t_s"] - rows[first]["t_s"])


def _missed(row: dict, tolerances: tuple[float, float]) -> bool:
    return row["move_error_mm"] > tolerances[0] or row["move_error_deg"] > tolerances[1]
