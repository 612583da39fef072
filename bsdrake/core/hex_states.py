"""Robot states as text: one hex digit per module (pure).

The one check of a state's text, shared by the chromosome reader
(bsdrake.robot.encoding) and the scenario's validation of
`fitness.played_after`, which sits below it."""

from __future__ import annotations

HEX_DIGITS = "0123456789abcdef"


def hex_state_problem(text: object, module_count: int, levels: int = 16) -> str | None:
    """What is wrong with `text` as a robot state of `module_count` digits
    below `levels` (surrounding blanks allowed), or None if nothing is."""
    if not isinstance(text, str):
        return f"robot state {text!r}: expected a string of {module_count} hex digits"
    digits = text.strip().lower()
    if len(digits) != module_count:
        return (
            f"robot state {text!r}: has {len(digits)} digits, expected {module_count} "
            "(one hex digit per module)"
        )
    for position, digit in enumerate(digits):
        if digit not in HEX_DIGITS:
            return f"robot state {text!r}: {digit!r} at position {position} is not a hex digit"
        level = HEX_DIGITS.index(digit)
        if level >= levels:
            return (
                f"robot state {text!r}: level {level} at position {position} is out of range 0..{levels - 1}"
            )
    return None
