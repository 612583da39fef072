"""The committed diagrams are current and show what they claim."""

from pathlib import Path

from bsdrake.core.scenario import Scenario
from bsdrake.output.diagram_svg import diagram_dots, module_fsm_dot, render_svg
from bsdrake.output.package_diagram import package_dot

DIAGRAMS = Path(__file__).resolve().parent.parent / "diagrams"


def current_dots():
    return diagram_dots(Scenario())


def test_committed_dot_files_are_current():
    for stem, dot in current_dots().items():
        committed = (DIAGRAMS / f"{stem}.dot").read_text()
        assert committed == dot, f"diagrams/{stem}.dot is stale: run `bsdrake diagram --out diagrams`"
        assert (DIAGRAMS / f"{stem}.svg").exists()


def test_committed_package_diagram_is_current_and_points_only_downward():
    dot = package_dot()
    assert (DIAGRAMS / "packages.dot").read_text() == dot, (
        "diagrams/packages.dot is stale: run `bsdrake diagram --out diagrams`"
    )
    assert '"core" -> ' not in dot  # the bottom imports nothing
    assert '"robot" -> "core"' in dot and '"cli" -> "search"' in dot


def test_committed_following_diagram_is_current_and_wires_the_selector():
    from bsdrake.following.follower import following_systems_dot

    dot = following_systems_dot(Scenario())
    assert (DIAGRAMS / "systems_following.dot").read_text() == dot, (
        "diagrams/systems_following.dot is stale: run `bsdrake diagram --out diagrams`"
    )
    for name in ("name=direction_selector", "program_request", "unsettled_modules", "sequencer_status"):
        assert name in dot, name


def test_systems_diagram_shows_the_parts_with_named_ports():
    dot = current_dots()["systems"]
    for name in (
        "name=plant",
        "name=scene_graph",
        "name=sequencer",
        "name=touch_sensors",
        "name=module_state_machines",
        "name=modules",
        "name=servo_references",
        "contact_results",
        "module_modes",
        "servo_setpoint",
        "brittle_star_desired_state",
        ">touch<",
        ">command<",
    ):
        assert name in dot, name


def test_every_module_machine_is_drawn_in_the_per_module_diagram():
    dot = current_dots()["systems_per_module"]
    for leg in range(5):
        assert f"name=leg{leg}\n" in dot
        for m in range(6):
            assert f"name=leg{leg}_module{m}\n" in dot


def test_svg_renders_after_the_pip_install_alone(tmp_path):
    svg = render_svg(module_fsm_dot(), tmp_path / "m.svg").read_text()
    assert svg.lstrip().startswith("<?xml") and "SETTLED(1)" in svg and "MOVING(HOME)" in svg
