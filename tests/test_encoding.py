"""Chromosome encoding (docs/ga.md) (pure logic: no plant)."""

import numpy as np
import pytest

from bsdrake.core.errors import EncodingError
from bsdrake.robot.encoding import (
    chromosome_from_bits,
    chromosome_from_hex,
    chromosome_to_bits,
    chromosome_to_hex,
    state_from_hex,
)


def test_hex_digit_order_is_leg_major_module_minor_msb_first():
    state = state_from_hex("0123456789abcdef0123456789abcd", 30)
    assert state[0] == 0 and state[5] == 5 and state[6] == 6 and state[15] == 15
    bits = chromosome_to_bits([state])
    assert bits.size == 120
    assert list(bits[:8]) == [0, 0, 0, 0, 0, 0, 0, 1]  # module 0 = 0, module 1 = 1
    assert list(bits[4 * 10 : 4 * 11]) == [1, 0, 1, 0]  # module 10 = 0xa


def test_bits_and_hex_round_trip():
    rng = np.random.default_rng(3)
    for q in range(1, 7):
        chromosome = tuple(tuple(int(x) for x in rng.integers(0, 16, 30)) for _ in range(q))
        assert chromosome_from_bits(chromosome_to_bits(chromosome), 30) == chromosome
        assert chromosome_from_hex(chromosome_to_hex(chromosome), 30, 1, 6) == chromosome


@pytest.mark.parametrize(
    "text, fragment",
    [
        ("0123456789abcdef0123456789abcg", "'g' at position 29 is not a hex digit"),
        ("0123456789abcdef0123456789abc", "has 29 digits, expected 30"),
        ("0123456789abcdef0123456789abcde", "has 31 digits, expected 30"),
        ("", "has 0 digits"),
    ],
)
def test_bad_robot_states_are_errors(text, fragment):
    with pytest.raises(EncodingError, match=fragment):
        state_from_hex(text, 30)


def test_levels_beyond_the_state_space_are_errors():
    with pytest.raises(EncodingError, match="level 15 at position 0 is out of range 0..7"):
        state_from_hex("f" + "0" * 29, 30, levels=8)


@pytest.mark.parametrize("q", [0, 7])
def test_wrong_number_of_states_is_an_error(q):
    with pytest.raises(EncodingError, match=f"has {q} robot states, expected 1..6"):
        chromosome_from_hex(["0" * 30] * q, 30, 1, 6)


def test_partial_bit_strings_are_errors():
    with pytest.raises(EncodingError, match="not a whole number of 120-bit states"):
        chromosome_from_bits(np.zeros(119, dtype=np.uint8), 30)
