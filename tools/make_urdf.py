"""Write src/smmdesign/robot/xarm7.urdf: xArm7 kinematics (DESIGN.md §3) with capsule collisions.

The URDF is the model's single source of truth; this script only keeps its numbers in one table.
Run: python tools/make_urdf.py
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

HALF_PI = repr(math.pi / 2)  # '1.5707963267948966'

# (name, xyz, roll as text, lower, upper): joint i connects link i-1 to link i.
JOINTS = [
    ("joint1", (0.0, 0.0, 0.267), "0", -2 * math.pi, 2 * math.pi),
    ("joint2", (0.0, 0.0, 0.0), "-" + HALF_PI, -2.059, 2.0944),
    ("joint3", (0.0, -0.293, 0.0), HALF_PI, -2 * math.pi, 2 * math.pi),
    ("joint4", (0.0525, 0.0, 0.0), HALF_PI, -0.19198, 3.927),
    ("joint5", (0.0775, -0.3425, 0.0), HALF_PI, -2 * math.pi, 2 * math.pi),
    ("joint6", (0.0, 0.0, 0.0), HALF_PI, -1.69297, math.pi),
    ("joint7", (0.076, 0.097, 0.0), "-" + HALF_PI, -2 * math.pi, 2 * math.pi),
]

# Capsules per link in the link frame: (end a, end b, radius) in metres.
CAPSULES: dict[str, list[tuple[tuple[float, float, float], tuple[float, float, float], float]]] = {
    "link_base": [((-0.015, 0.0, 0.06), (-0.015, 0.0, 0.10), 0.08)],
    "link1": [((0.0, 0.0, -0.07), (0.0, 0.0, 0.0), 0.06)],
    "link2": [((0.0, 0.0, 0.0), (0.0, -0.15, 0.06), 0.055)],
    "link3": [((0.0, 0.0, -0.06), (0.05, 0.0, 0.0), 0.055)],
    "link4": [((0.0, 0.0, 0.0), (0.08, -0.13, 0.05), 0.055)],
    "link5": [((0.0, 0.0, -0.14), (0.0, 0.03, 0.0), 0.045)],
    "link6": [((0.0, 0.0, 0.0), (0.075, 0.03, 0.0), 0.045)],
    "link7": [((0.0, 0.0, -0.02), (0.0, 0.0, -0.005), 0.04)],
}

COLOURS = {
    "link_base": ("white", "0.92 0.92 0.92 1"),
    "link1": ("white", "0.92 0.92 0.92 1"),
    "link2": ("grey", "0.55 0.57 0.60 1"),
    "link3": ("white", "0.92 0.92 0.92 1"),
    "link4": ("grey", "0.55 0.57 0.60 1"),
    "link5": ("white", "0.92 0.92 0.92 1"),
    "link6": ("grey", "0.55 0.57 0.60 1"),
    "link7": ("black", "0.15 0.15 0.15 1"),
}

MASS = {"link_base": 2.7, "link1": 2.4, "link2": 1.7, "link3": 1.3,
        "link4": 1.6, "link5": 1.2, "link6": 1.0, "link7": 0.4}


def _capsule_origin(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, tuple[float, float, float], float]:
    """Centre, URDF rpy that maps local z onto b - a, and cylinder length."""
    axis = b - a
    length = float(np.linalg.norm(axis))
    centre = (a + b) / 2
    if length < 1e-12:
        return centre, (0.0, 0.0, 0.0), 0.0
    u = axis / length
    # Rotation z -> u as R = Rz(yaw) Ry(pitch): u = (cos yaw sin pitch, sin yaw sin pitch, cos pitch).
    pitch = math.acos(max(-1.0, min(1.0, u[2])))
    yaw = math.atan2(u[1], u[0]) if abs(math.sin(pitch)) > 1e-12 else 0.0
    return centre, (0.0, pitch, yaw), length


def _fmt(v: object) -> str:
    return " ".join(repr(float(x)) for x in v)  # type: ignore[attr-defined]


def _link(name: str) -> str:
    colour, rgba = COLOURS[name]
    parts = [f'  <link name="{name}">',
             "    <inertial>",
             '      <origin xyz="0 0 0" rpy="0 0 0"/>',
             f'      <mass value="{MASS[name]}"/>',
             '      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.005"/>',
             "    </inertial>"]
    for a, b, r in CAPSULES[name]:
        centre, rpy, length = _capsule_origin(np.array(a), np.array(b))
        geom = f'<capsule radius="{r!r}" length="{length!r}"/>'
        origin = f'<origin xyz="{_fmt(centre)}" rpy="{_fmt(rpy)}"/>'
        parts += ["    <visual>", f"      {origin}", f"      <geometry>{geom}</geometry>",
                  f'      <material name="{colour}"><color rgba="{rgba}"/></material>',
                  "    </visual>",
                  "    <collision>", f"      {origin}", f"      <geometry>{geom}</geometry>",
                  "    </collision>"]
    parts.append("  </link>")
    return "\n".join(parts)


def urdf_text() -> str:
    links = ["link_base"] + [f"link{i}" for i in range(1, 8)]
    out = ['<?xml version="1.0"?>',
           "<!-- xArm7 for smmdesign: kinematics of UFACTORY xarm_description (BSD) with exact",
           "     right angles; collision and visual geometry are capsules. Written by",
           "     tools/make_urdf.py; edit the table there, not this file. -->",
           '<robot name="xarm7">']
    out += [_link(n) for n in links]
    for i, (name, xyz, roll, lo, hi) in enumerate(JOINTS):
        out += [f'  <joint name="{name}" type="revolute">',
                f'    <parent link="{links[i]}"/>',
                f'    <child link="{links[i + 1]}"/>',
                f'    <origin xyz="{_fmt(xyz)}" rpy="{roll} 0 0"/>',
                '    <axis xyz="0 0 1"/>',
                f'    <limit lower="{lo!r}" upper="{hi!r}" effort="50" velocity="3.14"/>',
                "  </joint>"]
    out.append("</robot>")
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    path = Path(__file__).resolve().parents[1] / "src" / "smmdesign" / "robot" / "xarm7.urdf"
    path.write_text(urdf_text())
    print(f"wrote {path}")
