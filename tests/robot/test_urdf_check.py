"""The URDF structure check of config validation against the engine (PyBullet's read_robot).

Random mutations of the packaged arms (joint types, axes, limits, collision shapes, extra or
missing joints and links): the XML check must refuse exactly the files `load_robot` refuses.
"""

from __future__ import annotations

import copy
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from smmdesign.config import validate_config
from smmdesign.errors import ConfigError, SmmDesignError
from smmdesign.robot import load_robot
from smmdesign.robot.registry import packaged_file
from smmdesign.robot.urdf_check import urdf_problems

ARMS = ("xarm7", "panda", "iiwa7")


def _tree(arm: str) -> ET.Element:
    """The packaged URDF without comments and visuals (mesh paths are relative to the package)."""
    raw = re.sub(rb"<!--.*?-->", b"", packaged_file(f"{arm}.urdf").read_bytes(), flags=re.S)
    root = ET.fromstring(raw)
    for link in root.findall("link"):
        for visual in link.findall("visual"):
            link.remove(visual)
    return root


def _chain(root: ET.Element) -> tuple[list[ET.Element], list[ET.Element]]:
    """The arm's joints 1..7 and links 0..7, in chain order."""
    joints = [j for j in root.findall("joint") if j.get("type") == "revolute"][:7]
    links = {link.get("name"): link for link in root.findall("link")}
    chain = [links[joints[0].find("parent").get("link")]]
    chain += [links[j.find("child").get("link")] for j in joints]
    return joints, chain


def _add_link(root: ET.Element, parent: str, kind: str, name: str) -> None:
    ET.SubElement(root, "link", name=name)
    joint = ET.SubElement(root, "joint", name=f"{name}_joint", type=kind)
    ET.SubElement(joint, "parent", link=parent)
    ET.SubElement(joint, "child", link=name)
    ET.SubElement(joint, "origin", xyz="0 0 0.05", rpy="0 0 0")
    ET.SubElement(joint, "axis", xyz="0 0 1")
    ET.SubElement(joint, "limit", lower="-1", upper="1", effort="1", velocity="1")


def _mutate(root: ET.Element, rng: np.random.Generator) -> str:
    """Apply one random mutation in place; its description. (No mutation leaves two root
    links: PyBullet crashes on those, which test_broken_files covers.)"""
    joints, links = _chain(root)
    k = int(rng.integers(7))
    kind = str(rng.choice(["type", "axis", "no_axis", "limits", "shape", "no_collision",
                           "no_limit", "branch", "tail_fixed", "tail_revolute", "drop_joint",
                           "none"]))
    joint = joints[k]
    if kind == "type":
        joint.set("type", str(rng.choice(["fixed", "prismatic", "continuous"])))
    elif kind == "axis":
        axis = rng.choice([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0],
                           rng.normal(size=3).tolist()])
        joint.find("axis").set("xyz", " ".join(f"{v:.6f}" for v in axis))
    elif kind == "no_axis":
        joint.remove(joint.find("axis"))  # URDF default axis: x
    elif kind == "limits":
        limit = joint.find("limit")
        lower, upper = limit.get("lower"), limit.get("upper")
        limit.set("lower", upper)
        limit.set("upper", lower)
    elif kind == "no_limit":
        joint.remove(joint.find("limit"))
        joint.set("type", str(rng.choice(["revolute", "continuous"])))
    elif kind == "shape":
        link = links[int(rng.integers(8))]
        geometry = link.find("collision").find("geometry")
        for child in list(geometry):
            geometry.remove(child)
        shape = str(rng.choice(["box", "sphere", "cylinder"]))
        attrs = {"box": {"size": "0.1 0.1 0.1"}, "sphere": {"radius": "0.05"},
                 "cylinder": {"radius": "0.05", "length": "0.1"}}[shape]
        ET.SubElement(geometry, shape, **attrs)
        kind = f"shape {shape} on link {links.index(link)}"
    elif kind == "no_collision":
        link = links[int(rng.integers(8))]
        for col in link.findall("collision"):
            link.remove(col)
    elif kind == "branch":  # a side link on a middle link: two child joints
        _add_link(root, links[1 + k % 6].get("name"), "fixed", "camera")
    elif kind == "tail_fixed":  # beyond link 7: allowed
        _add_link(root, links[7].get("name"), "fixed", "flange_extra")
    elif kind == "tail_revolute":  # an eighth revolute joint
        _add_link(root, links[7].get("name"), "revolute", "wrist_extra")
    elif kind == "drop_joint":  # a 6-DOF arm: joint 7 and link 7 gone, link 6 the flange
        root.remove(joints[6])
        root.remove(links[7])
        for other in root.findall("joint"):
            if other.find("parent").get("link") == links[7].get("name"):
                other.find("parent").set("link", links[6].get("name"))
    return f"{kind} (joint {k + 1})"


def _engine_refuses(path: Path) -> bool:
    try:
        load_robot(str(path))
    except SmmDesignError:
        return True
    return False


@pytest.mark.parametrize("arm", ARMS)
def test_packaged_arms_pass(arm: str) -> None:
    assert urdf_problems(packaged_file(f"{arm}.urdf")) == []


@pytest.mark.parametrize("arm", ARMS)
def test_check_agrees_with_the_engine_on_random_mutations(arm: str, tmp_path: Path) -> None:
    rng = np.random.default_rng(sum(map(ord, arm)))
    base = _tree(arm)
    verdicts = set()
    for case in range(30):
        root = copy.deepcopy(base)
        what = _mutate(root, rng)
        path = tmp_path / f"{arm}_{case}.urdf"
        ET.ElementTree(root).write(path)
        problems = urdf_problems(path)
        refused = _engine_refuses(path)
        assert bool(problems) == refused, (what, problems)
        verdicts.add(refused)
    assert verdicts == {True, False}  # the mutations include usable and unusable files


@pytest.mark.parametrize(("text", "message"), [
    ("<robot name='a'><link name='l0'/>", "is not well-formed XML"),
    ("<html/>", "root element is <html>"),
    ("<robot name='a'><link name='a'/><link name='b'/></robot>", "expected one base link"),
])
def test_broken_files(tmp_path: Path, text: str, message: str) -> None:
    path = tmp_path / "arm.urdf"
    path.write_text(text)
    assert any(message in p for p in urdf_problems(path))


def test_six_joint_arm_stops_validation(tmp_path: Path) -> None:
    """A 6-DOF arm is refused by validate_config, naming the field and what is expected."""
    root = _tree("xarm7")
    joints, links = _chain(root)
    root.remove(joints[6])
    root.remove(links[7])  # xArm7: nothing hangs from link 7
    path = tmp_path / "six.urdf"
    ET.ElementTree(root).write(path)
    with pytest.raises(ConfigError) as info:
        validate_config({"robot": {"urdf": str(path)}})
    text = str(info.value)
    assert "'robot.urdf'" in text and "has 6 revolute joints; expected a 7-DOF arm" in text
    assert _engine_refuses(path)
