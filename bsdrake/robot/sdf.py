"""SDFormat generation for the brittle-star robot from its YAML config (docs/model.md).

The checked-in ``models/brittle_star.sdf`` is this module's output for the
default config; ``tests/test_model.py`` keeps the two in sync.  Every name
that other code looks up (links, joints, touch pads) comes from the helpers
below, so the naming convention lives in one place.
"""

from __future__ import annotations

import math
from pathlib import Path
from xml.sax.saxutils import escape

from bsdrake.core.scenario import MODELS_DIR, RobotConfig, StateSpaceConfig

MODEL_NAME = "brittle_star"
BODY_LINK = "body"
DEFAULT_SDF_PATH = MODELS_DIR / "brittle_star.sdf"


def module_link_name(leg: int, module: int) -> str:
    return f"leg{leg}_module{module}"


def module_joint_name(leg: int, module: int) -> str:
    return f"leg{leg}_joint{module}"


def touch_pad_name(leg: int, module: int, side: str) -> str:
    """Collision geometry name of a module's touch pad; side is 'left' or 'right'."""
    return f"{module_link_name(leg, module)}_touch_{side}"


def leg_azimuth(robot: RobotConfig, leg: int) -> float:
    """Leg i points along azimuth 2 pi i / legs from world +x (leg 0 along +x)."""
    return 2.0 * math.pi * leg / robot.legs


def _fmt(*values: float) -> str:
    return " ".join(f"{v:.9g}" for v in values)


def _box_inertia(mass: float, x: float, y: float, z: float) -> tuple[float, float, float]:
    return (
        mass * (y * y + z * z) / 12.0,
        mass * (x * x + z * z) / 12.0,
        mass * (x * x + y * y) / 12.0,
    )


def _inertial(mass: float, ixx: float, iyy: float, izz: float, pose: str) -> str:
    return f"""      <inertial>
        <pose>{pose}</pose>
        <mass>{mass:.9g}</mass>
        <inertia>
          <ixx>{ixx:.9g}</ixx><iyy>{iyy:.9g}</iyy><izz>{izz:.9g}</izz>
          <ixy>0</ixy><ixz>0</ixz><iyz>0</iyz>
        </inertia>
      </inertial>"""


def _friction(mu: float) -> str:
    return (
        "<drake:proximity_properties>"
        f"<drake:mu_dynamic>{mu:.9g}</drake:mu_dynamic>"
        f"<drake:mu_static>{mu:.9g}</drake:mu_static>"
        "</drake:proximity_properties>"
    )


def _sphere_collision(name: str, pose: str, radius: float, mu: float) -> str:
    return f"""      <collision name="{escape(name)}">
        <pose>{pose}</pose>
        <geometry><sphere><radius>{radius:.9g}</radius></sphere></geometry>
        {_friction(mu)}
      </collision>"""


def _box(name: str, kind: str, pose: str, size: tuple[float, float, float], extra: str) -> str:
    return f"""      <{kind} name="{escape(name)}">
        <pose>{pose}</pose>
        <geometry><box><size>{_fmt(*size)}</size></box></geometry>
        {extra}
      </{kind}>"""


def pentagon_vertices(robot: RobotConfig) -> list[tuple[float, float]]:
    """Body outline: vertex i lies on leg i's azimuth."""
    r = robot.body_circumradius
    return [
        (r * math.cos(leg_azimuth(robot, i)), r * math.sin(leg_azimuth(robot, i))) for i in range(robot.legs)
    ]


def _body_link(robot: RobotConfig) -> str:
    r, t, m, n = robot.body_circumradius, robot.body_thickness, robot.body_mass, robot.legs
    # Polar moment of a regular n-gon plate about its centre.
    izz = m * r * r * (1.0 + 2.0 * math.cos(math.pi / n) ** 2) / 6.0 if n >= 3 else m * r * r / 2
    ixx = izz / 2.0 + m * t * t / 12.0
    parts = [f'    <link name="{BODY_LINK}">', _inertial(m, ixx, ixx, izz, "0 0 0 0 0 0")]
    # A regular polygon plate drawn as a cylinder with the same number of
    # sides is not available in SDF; the visual is the inscribed disc plus a
    # small marker on leg 0 so the heading is visible in replays.
    inscribed = r * math.cos(math.pi / n) if n >= 3 else r
    parts.append(f"""      <visual name="plate">
        <geometry><cylinder><radius>{inscribed:.9g}</radius><length>{t:.9g}</length></cylinder></geometry>
        <material><diffuse>0.85 0.55 0.2 1</diffuse></material>
      </visual>""")
    dark = "<material><diffuse>0.2 0.2 0.2 1</diffuse></material>"
    parts.append(
        _box(
            "heading_marker",
            "visual",
            _fmt(inscribed * 0.6, 0, t / 2, 0, 0, 0),
            (inscribed * 0.5, 0.01, 0.004),
            dark,
        )
    )
    sr = robot.contact_sphere_radius
    z = -t / 2 + sr
    for i, (x, y) in enumerate(pentagon_vertices(robot)):
        scale = (r - sr) / r
        parts.append(
            _sphere_collision(f"body_contact{i}", _fmt(x * scale, y * scale, z, 0, 0, 0), sr, robot.friction)
        )
    parts.append("    </link>")
    return "\n".join(parts)


def _module_link(robot: RobotConfig, leg: int, module: int) -> str:
    """A module link whose frame sits at its pivot (inner end), x along the leg."""
    length, width, height = robot.module_length, robot.module_width, robot.body_thickness
    azimuth = leg_azimuth(robot, leg)
    distance = robot.body_circumradius + module * length
    pose = _fmt(distance * math.cos(azimuth), distance * math.sin(azimuth), 0, 0, 0, azimuth)
    name = module_link_name(leg, module)
    ixx, iyy, izz = _box_inertia(robot.module_mass, length, width, height)
    parts = [
        f'    <link name="{name}">',
        f"      <pose>{pose}</pose>",
        _inertial(robot.module_mass, ixx, iyy, izz, _fmt(length / 2, 0, 0, 0, 0, 0)),
        _box(
            "shell",
            "visual",
            _fmt(length / 2, 0, 0, 0, 0, 0),
            (length * 0.96, width, height),
            "<material><diffuse>0.3 0.45 0.8 1</diffuse></material>",
        ),
    ]
    sr = robot.contact_sphere_radius
    count = robot.spheres_per_module
    for k in range(count):
        x = length * (k + 0.5) / count
        parts.append(
            _sphere_collision(f"{name}_contact{k}", _fmt(x, 0, -height / 2 + sr, 0, 0, 0), sr, robot.friction)
        )
    # Touch pads: thin boxes on the left (+y) and right (-y) faces, raised
    # off the ground and inset from the ends so that neighbours in the same
    # leg do not touch them when the joint between them bends.
    pad = robot.touch_pad_thickness
    pad_length = length * 0.7
    pad_height = height * 0.5
    for side, sign in (("left", 1.0), ("right", -1.0)):
        pose_pad = _fmt(length / 2, sign * (width / 2 + pad / 2), 0, 0, 0, 0)
        parts.append(
            _box(
                touch_pad_name(leg, module, side),
                "collision",
                pose_pad,
                (pad_length, pad, pad_height),
                _friction(robot.friction),
            )
        )
        parts.append(
            _box(
                f"{name}_pad_{side}",
                "visual",
                pose_pad,
                (pad_length, pad, pad_height),
                "<material><diffuse>0.9 0.9 0.9 1</diffuse></material>",
            )
        )
    if robot.leg_bumpers:
        parts += _bumpers(robot, name, module, pad_height, width / 2 + pad)
    parts.append("    </link>")
    return "\n".join(parts)


def _bumpers(robot: RobotConfig, name: str, module: int, height: float, radius: float) -> list[str]:
    """Upright cylinders round the module's pivot (and the leg's tip), as wide
    as the pads and as high: they close the pad-free ends of the modules, so
    that a neighbouring leg cannot slip in between two pads and lock there.
    A pivot's cylinder is round about the joint axis, so its own leg's
    modules never touch it."""
    xs = [0.0] + ([robot.module_length] if module == robot.modules_per_leg - 1 else [])
    return [
        f"""      <collision name="{escape(name)}_bumper{k}">
        <pose>{_fmt(x, 0, 0, 0, 0, 0)}</pose>
        <geometry><cylinder><radius>{radius:.9g}</radius><length>{height:.9g}</length></cylinder></geometry>
        {_friction(robot.friction)}
      </collision>"""
        for k, x in enumerate(xs)
    ]


def _module_joint(robot: RobotConfig, states: StateSpaceConfig, leg: int, module: int) -> str:
    parent = BODY_LINK if module == 0 else module_link_name(leg, module - 1)
    limit = states.angle_max + robot.joint_limit_margin
    return f"""    <joint name="{module_joint_name(leg, module)}" type="revolute">
      <parent>{parent}</parent>
      <child>{module_link_name(leg, module)}</child>
      <axis>
        <xyz>0 0 1</xyz>
        <limit>
          <lower>{-limit:.9g}</lower>
          <upper>{limit:.9g}</upper>
          <effort>{robot.effort_limit:.9g}</effort>
        </limit>
      </axis>
      <drake:rotor_inertia>{robot.servo_reflected_inertia:.9g}</drake:rotor_inertia>
      <drake:gear_ratio>1</drake:gear_ratio>
      <drake:controller_gains p="{robot.servo_kp:.9g}" d="{robot.servo_kd:.9g}"/>
    </joint>"""


def robot_sdf(robot: RobotConfig, states: StateSpaceConfig) -> str:
    """The robot's SDFormat text for a config (deterministic: same config, same text)."""
    parts = [
        '<?xml version="1.0"?>',
        "<!-- Generated by bsdrake.robot.sdf from the robot config; do not edit by hand. -->",
        '<sdf version="1.9" xmlns:drake="http://drake.mit.edu">',
        f'  <model name="{MODEL_NAME}">',
        _body_link(robot),
    ]
    for leg in range(robot.legs):
        for module in range(robot.modules_per_leg):
            parts.append(_module_link(robot, leg, module))
            parts.append(_module_joint(robot, states, leg, module))
    parts += ["  </model>", "</sdf>", ""]
    return "\n".join(parts)


def write_robot_sdf(robot: RobotConfig, states: StateSpaceConfig, path: Path) -> Path:
    """Write the SDF for a config (atomically) and return its path."""
    from bsdrake.core.atomic import write_text_atomic

    write_text_atomic(Path(path), robot_sdf(robot, states))
    return Path(path)
