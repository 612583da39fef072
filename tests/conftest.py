"""Shared fixtures: one real Evaluator (Drake plant with contact) per session,
and the one way tests run the `bsdrake` command."""

import subprocess
import sys

import pytest

from bsdrake.core.scenario import load_scenario
from bsdrake.evaluation.evaluator import Evaluator
from bsdrake.robot.encoding import state_from_hex

# A one-state chromosome that moves the robot without legs colliding:
# leg 0's base module to +pi/3, leg 0's outer modules to -pi/3, legs 1-4 slightly bent.
DEMO_STATE = "f00000777777777777777777777777"


@pytest.fixture(scope="session")
def scenario():
    return load_scenario()


@pytest.fixture(scope="session")
def traced_evaluator(scenario):
    return Evaluator(scenario, log_trace=True)


@pytest.fixture(scope="session")
def demo_chromosome():
    return [state_from_hex(DEMO_STATE, 30)]


def run_bsdrake(*args, **kwargs) -> subprocess.CompletedProcess:
    """`python -m bsdrake ARGS` as a user runs it, output captured as text."""
    return subprocess.run(
        [sys.executable, "-m", "bsdrake", *map(str, args)], capture_output=True, text=True, **kwargs
    )
