"""PyBullet reference path: the same kinematics and collision checks, one configuration at a time.

Slow by design; tests and the benchmark use it to prove the numpy fast path equal to PyBullet.
"""

from __future__ import annotations

import os
import re
import tempfile
from collections.abc import Sequence

import numpy as np
import pybullet as pb

from smmdesign.robot.model import N_JOINTS, Robot, load_urdf_body


def _load_body(robot: Robot, client: int, base_in_world: np.ndarray | None) -> int:
    """Load the robot's URDF (plus one fixed link per tool capsule) into `client`."""
    from smmdesign.environment.transforms import quaternion_xyzw
    from smmdesign.robot.tool import urdf_with_tool

    pose = np.eye(4) if base_in_world is None else np.asarray(base_in_world, dtype=float)
    position = tuple(float(x) for x in pose[:3, 3])
    orientation = tuple(quaternion_xyzw(pose[:3, :3]))
    if robot.tool is None:
        return load_urdf_body(client, robot.urdf_path, base_position=position,
                              base_orientation=orientation)
    # Collisions only: the copy drops the visual meshes (named relative to the package URDF).
    text = re.sub(r"<visual>.*?</visual>", "", robot.urdf_path.read_text(), flags=re.S)
    text = urdf_with_tool(text, robot.tool, parent=robot.link_names[7])
    fd, name = tempfile.mkstemp(suffix=".urdf")
    try:
        with os.fdopen(fd, "w") as fh:
            fh.write(text)
        return load_urdf_body(client, name, base_position=position,
                              base_orientation=orientation)
    finally:
        os.unlink(name)


class PyBulletArm:
    """One arm (with its tool capsules as links 7, 8, ...) in its own DIRECT client, fixed base
    at the origin."""

    def __init__(self, robot: Robot) -> None:
        self.robot = robot
        self.client = pb.connect(pb.DIRECT)
        self.body = _load_body(robot, self.client, None)
        self._obstacle_bodies: list[int] = []

    @property
    def tool_links(self) -> list[int]:
        """PyBullet link indices of the tool capsules (one link each)."""
        n = self.robot.tool.n_capsules if self.robot.tool is not None else 0
        first = pb.getNumJoints(self.body, physicsClientId=self.client) - n  # appended last
        return [first + t for t in range(n)]

    def close(self) -> None:
        """Disconnect the client."""
        if self.client >= 0:
            pb.disconnect(self.client)
            self.client = -1

    def __enter__(self) -> PyBulletArm:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def set_q(self, q: np.ndarray) -> None:
        """Reset the joint angles (7,) [rad]."""
        for j in range(N_JOINTS):
            pb.resetJointState(self.body, j, float(q[j]), physicsClientId=self.client)

    def link_poses(self, q: np.ndarray) -> np.ndarray:
        """Frames of links 1..7 in the base frame from getLinkState, (7, 4, 4)."""
        self.set_q(q)
        out = np.tile(np.eye(4), (N_JOINTS, 1, 1))
        for j in range(N_JOINTS):
            st = pb.getLinkState(self.body, j, computeForwardKinematics=True,
                                 physicsClientId=self.client)
            out[j, :3, :3] = np.reshape(pb.getMatrixFromQuaternion(st[5]), (3, 3))
            out[j, :3, 3] = st[4]
        return out

    def jacobian(self, q: np.ndarray) -> np.ndarray:
        """Geometric Jacobian of the tool point from calculateJacobian, (6, 7)."""
        zeros = [0.0] * N_JOINTS
        lin, ang = pb.calculateJacobian(self.body, N_JOINTS - 1, self.robot.tool_offset.tolist(),
                                        [float(x) for x in q], zeros, zeros,
                                        physicsClientId=self.client)
        return np.vstack([np.asarray(lin), np.asarray(ang)])

    def manipulability(self, q: np.ndarray) -> float:
        """sqrt(det(J Jᵀ)) with PyBullet's Jacobian."""
        jac = self.jacobian(q)
        return float(np.sqrt(max(np.linalg.det(jac @ jac.T), 0.0)))

    def self_clearance(self, q: np.ndarray, pairs: Sequence[tuple[int, int]],
                       distance: float = 0.05) -> float:
        """Smallest getClosestPoints distance over link pairs (0 = base); `distance` if farther."""
        self.set_q(q)
        best = distance
        for la, lb in pairs:
            pts = pb.getClosestPoints(self.body, self.body, distance, linkIndexA=la - 1,
                                      linkIndexB=lb - 1, physicsClientId=self.client)
            for p in pts:
                best = min(best, p[8])
        return best

    def add_box(self, center: np.ndarray, half_extents: np.ndarray,
                orientation_xyzw: Sequence[float] = (0, 0, 0, 1)) -> int:
        """A static box obstacle in the arm's base frame; returns its body id."""
        shape = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=list(half_extents),
                                        physicsClientId=self.client)
        body = pb.createMultiBody(0, shape, basePosition=list(center),
                                  baseOrientation=list(orientation_xyzw),
                                  physicsClientId=self.client)
        pb.changeDynamics(body, -1, collisionMargin=0.0, physicsClientId=self.client)  # sharp box
        self._obstacle_bodies.append(body)
        return body

    def obstacle_clearance(self, q: np.ndarray, links: Sequence[int],
                           distance: float = 0.05) -> float:
        """Smallest distance of the given links (1..7) to every added obstacle body."""
        self.set_q(q)
        best = distance
        for body in self._obstacle_bodies:
            for link in links:
                pts = pb.getClosestPoints(self.body, body, distance, linkIndexA=link - 1,
                                          physicsClientId=self.client)
                for p in pts:
                    best = min(best, p[8])
        return best

    def tool_self_clearance(self, q: np.ndarray, distance: float = 0.05) -> float:
        """Smallest distance of each tool capsule to the links (0..7) it may not touch."""
        self.set_q(q)
        best = distance
        tool = self.robot.tool
        if tool is None:
            return best
        for t, link_t in enumerate(self.tool_links):
            for link in range(N_JOINTS + 1):
                if link in tool.allowed_links[t]:
                    continue
                pts = pb.getClosestPoints(self.body, self.body, distance, linkIndexA=link_t,
                                          linkIndexB=link - 1, physicsClientId=self.client)
                for p in pts:
                    best = min(best, p[8])
        return best

    def tool_obstacle_clearance(self, q: np.ndarray, distance: float = 0.05) -> float:
        """Smallest distance of the tool capsules to every added obstacle body."""
        self.set_q(q)
        best = distance
        for body in self._obstacle_bodies:
            for link in self.tool_links:
                pts = pb.getClosestPoints(self.body, body, distance, linkIndexA=link,
                                          physicsClientId=self.client)
                for p in pts:
                    best = min(best, p[8])
        return best


class PyBulletArmPair:
    """Two arms (each with its tool) at their base poses in the world, in one DIRECT client."""

    def __init__(self, robots: tuple[Robot, Robot], bases_in_world: np.ndarray) -> None:
        self.robots = robots
        self.client = pb.connect(pb.DIRECT)
        self.bodies = [_load_body(r, self.client, b)
                       for r, b in zip(robots, bases_in_world, strict=True)]

    def close(self) -> None:
        """Disconnect the client."""
        if self.client >= 0:
            pb.disconnect(self.client)
            self.client = -1

    def __enter__(self) -> PyBulletArmPair:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def clearance(self, q0: np.ndarray, q1: np.ndarray, distance: float = 0.05) -> float:
        """Smallest getClosestPoints distance between the two bodies (every link and tool
        capsule of arm 0 against every one of arm 1); `distance` if farther."""
        for body, q in zip(self.bodies, (q0, q1), strict=True):
            for j in range(N_JOINTS):
                pb.resetJointState(body, j, float(q[j]), physicsClientId=self.client)
        pts = pb.getClosestPoints(self.bodies[0], self.bodies[1], distance,
                                  physicsClientId=self.client)
        return min([distance] + [p[8] for p in pts])
