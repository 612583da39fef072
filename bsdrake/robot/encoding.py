"""Chromosome encoding (docs/ga.md): robot states <-> bits <-> hex.

A robot state is one level per module, leg major, module minor (leg 0
module 0 first, module 0 next to the body).  In bits each level is 4 bits,
plain binary, most significant bit first, so a 30-module state is 120 bits;
written out it is 30 hex digits, one per module.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from bsdrake.core.errors import EncodingError
from bsdrake.core.hex_states import HEX_DIGITS, hex_state_problem

BITS_PER_MODULE = 4


def state_from_hex(text: str, module_count: int, levels: int = 16) -> tuple[int, ...]:
    """Parse one robot state; anything but `module_count` hex digits is an error."""
    problem = hex_state_problem(text, module_count, levels)
    if problem:
        raise EncodingError(problem)
    return tuple(HEX_DIGITS.index(digit) for digit in text.strip().lower())


def state_to_hex(state: Sequence[int]) -> str:
    return "".join(HEX_DIGITS[int(level)] for level in state)


def chromosome_from_hex(
    texts: Sequence[str], module_count: int, n_min: int, n_max: int, levels: int = 16
) -> tuple[tuple[int, ...], ...]:
    """Parse a chromosome of q robot states, N_min <= q <= N_max."""
    if not n_min <= len(texts) <= n_max:
        raise EncodingError(f"chromosome has {len(texts)} robot states, expected {n_min}..{n_max}")
    return tuple(state_from_hex(t, module_count, levels) for t in texts)


def chromosome_to_hex(chromosome: Sequence[Sequence[int]]) -> list[str]:
    return [state_to_hex(s) for s in chromosome]


def chromosome_to_bits(chromosome: Sequence[Sequence[int]]) -> np.ndarray:
    """The chromosome as a flat uint8 array of 0/1, 4 bits per module, MSB first."""
    levels = np.asarray(chromosome, dtype=np.uint8).reshape(-1)
    shifts = np.arange(BITS_PER_MODULE - 1, -1, -1, dtype=np.uint8)
    return ((levels[:, None] >> shifts) & 1).astype(np.uint8).reshape(-1)


def chromosome_from_bits(bits: np.ndarray, module_count: int) -> tuple[tuple[int, ...], ...]:
    """Inverse of chromosome_to_bits; the length must be whole robot states."""
    bits = np.asarray(bits, dtype=np.uint8).reshape(-1)
    state_bits = module_count * BITS_PER_MODULE
    if bits.size == 0 or bits.size % state_bits:
        raise EncodingError(
            f"bit string of length {bits.size} is not a whole number of {state_bits}-bit states"
        )
    if np.any(bits > 1):
        raise EncodingError("bit string holds values other than 0 and 1")
    weights = 1 << np.arange(BITS_PER_MODULE - 1, -1, -1)
    levels = bits.reshape(-1, BITS_PER_MODULE) @ weights
    return tuple(tuple(int(x) for x in row) for row in levels.reshape(-1, module_count))
