"""Self-collision pairs of a packaged robot as MoveIt's setup assistant finds them (dev script).

Writes src/smmdesign/robot/<robot>.srdf (MoveIt format, <disable_collisions .../>) for the Panda and
the iiwa7, sampled as the setup assistant does: on the real collision geometry, not on our capsules
(tools/mesh_collision.py: coal triangle meshes of the source URDF's collision meshes; for the
xArm7, the official meshes). The packaged URDF gives the links, limits and adjacency (PyBullet).
Over the base and the 7 moving links, a pair is disabled, in this order, as
- "Adjacent": parent and child (and, as MoveIt does, the neighbours of a link without collision
  geometry, e.g. a link and its grandparent when the middle link has no shapes),
- "Default" (only with default_rule=True, off here): in collision at the default configuration
  (0 where 0 is within the limits, else the middle of the range: MoveIt's default for revolute
  joints). Off because the Panda's coarse hull meshes of links 5 and 7 intersect at its default
  configuration, and that rule would leave a pair unchecked that collides in 7.6 % of the random
  configurations; such a pair is sampled like any other,
- "Always": in collision in >= ALWAYS_FRACTION of N_SAMPLES random in-limit configurations,
- "Never": in collision in none of them.
Configurations: numpy default_rng(SEED).random((N, 7)) scaled to the limits, so a run with fewer
samples checks a prefix of the same stream. The SRDF records seed, sample count and the collision
count of every pair. For the xArm7 it writes the SRDF of MoveIt's official list and prints how this
sampler's result compares.

Run: python tools/collision_pairs.py [panda iiwa7 xarm7] [--samples N]
"""

from __future__ import annotations

import itertools
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pybullet as pb
from mesh_collision import MeshArm, mesh_arm, robots_and_samples

SEED = 20261215
N_SAMPLES = 10_000
ALWAYS_FRACTION = 0.95
REPO = Path(__file__).resolve().parents[1]
ROBOT_DIR = REPO / "src" / "smmdesign" / "robot"
# MoveIt's official xArm7 SRDF keeps these pairs enabled (0 = base, i = link i).
XARM7_ENABLED = ((0, 4), (0, 5), (0, 6), (0, 7), (1, 5), (1, 6), (1, 7),
                 (2, 4), (2, 5), (2, 6), (2, 7))


@dataclass(frozen=True)
class Arm:
    """A packaged URDF loaded into PyBullet for collision checks.

    Attributes:
        client: PyBullet client id.
        body: Body id.
        names: Link names, base first then links 1..7 (as PyBullet reports them).
        limits: (7, 2) joint limits [rad].
        adjacent: Pairs (i, j), i < j, of link indices that MoveIt calls adjacent.
        mesh: The arm's collision meshes (the collision check), or None: capsules in PyBullet.
    """

    client: int
    body: int
    names: tuple[str, ...]
    limits: np.ndarray
    adjacent: frozenset[tuple[int, int]]
    mesh: MeshArm | None = None


def load_arm(urdf: Path, robot: str | None = None) -> Arm:
    """Load a 7-revolute-joint URDF (visuals removed) into a new DIRECT client; with a packaged
    robot's name, its collision meshes (tools/mesh_collision.py) are the collision check."""
    import re

    client = pb.connect(pb.DIRECT)
    text = re.sub(r"<visual\b.*?</visual>", "", urdf.read_text(), flags=re.S)
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / urdf.name
        path.write_text(text)
        body = pb.loadURDF(str(path), useFixedBase=True, flags=pb.URDF_IGNORE_VISUAL_SHAPES,
                           physicsClientId=client)
    n = pb.getNumJoints(body, physicsClientId=client)
    infos = [pb.getJointInfo(body, j, physicsClientId=client) for j in range(n)]
    assert [i[2] for i in infos[:7]] == [pb.JOINT_REVOLUTE] * 7, urdf
    names = [pb.getBodyInfo(body, physicsClientId=client)[0].decode()]
    names += [i[12].decode() for i in infos]
    limits = np.array([i[8:10] for i in infos[:7]], dtype=float)
    # MoveIt's connection graph over every link: joint edges, then the neighbours of each link
    # without collision geometry are connected to each other.
    edges = {(i[16] + 1, j + 1) for j, i in enumerate(infos)}
    graph: dict[int, set[int]] = {k: set() for k in range(n + 1)}
    for a, b in edges:
        graph[a].add(b)
        graph[b].add(a)
    for link in range(n + 1):
        if not pb.getCollisionShapeData(body, link - 1, physicsClientId=client):
            for a, b in itertools.combinations(sorted(graph[link]), 2):
                graph[a].add(b)
                graph[b].add(a)
    adjacent = frozenset((a, b) for a in range(8) for b in graph[a] if a < b < 8)
    mesh = mesh_arm(robot) if robot is not None else None
    return Arm(client, body, tuple(names[:8]), limits, adjacent, mesh)


def default_configuration(limits: np.ndarray) -> np.ndarray:
    """MoveIt's default revolute position: 0 if within the limits, else the range's middle."""
    zero_ok = (limits[:, 0] <= 0.0) & (limits[:, 1] >= 0.0)
    return np.where(zero_ok, 0.0, limits.mean(axis=1))


def sample_configurations(limits: np.ndarray, n: int, seed: int = SEED) -> np.ndarray:
    """n configurations uniform within the limits, (n, 7): a prefix of one seeded stream."""
    u = np.random.default_rng(seed).random((n, 7))
    return limits[:, 0] + (limits[:, 1] - limits[:, 0]) * u


def in_collision(arm: Arm, q: np.ndarray, pairs: list[tuple[int, int]]) -> np.ndarray:
    """(len(pairs),) bool: the links' meshes intersect (coal) at q, or without meshes, their
    capsules penetrate (PyBullet distance < 0)."""
    if arm.mesh is not None:
        return arm.mesh.collide(arm.mesh.robot.link_poses(q), pairs)
    for j in range(7):
        pb.resetJointState(arm.body, j, float(q[j]), physicsClientId=arm.client)
    out = np.zeros(len(pairs), dtype=bool)
    for k, (a, b) in enumerate(pairs):
        pts = pb.getClosestPoints(arm.body, arm.body, 0.0, linkIndexA=a - 1, linkIndexB=b - 1,
                                  physicsClientId=arm.client)
        out[k] = any(p[8] < 0.0 for p in pts)
    return out


@dataclass(frozen=True)
class PairReport:
    """The setup assistant's verdict on every link pair of an arm."""

    names: tuple[str, ...]
    reason: dict[tuple[int, int], str | None]  # None = enabled
    counts: dict[tuple[int, int], int]  # collisions over the samples (-1: not sampled)
    n_samples: int
    seed: int
    seconds: float


def classify_pairs(arm: Arm, n_samples: int = N_SAMPLES, seed: int = SEED,
                   default_rule: bool = False) -> PairReport:
    """Adjacent, (Default,) Always, Never or enabled (None) for every pair i < j of links 0..7."""
    start = time.perf_counter()
    pairs = list(itertools.combinations(range(8), 2))
    reason: dict[tuple[int, int], str | None] = {p: None for p in pairs}
    for p in arm.adjacent:
        reason[p] = "Adjacent"
    rest = [p for p in pairs if reason[p] is None]
    hit = in_collision(arm, default_configuration(arm.limits), rest)
    for p, h in zip(rest, hit, strict=True):
        if h and default_rule:
            reason[p] = "Default"
    sampled = [p for p in pairs if reason[p] is None]
    counts = np.zeros(len(sampled), dtype=int)
    for q in sample_configurations(arm.limits, n_samples, seed):
        counts += in_collision(arm, q, sampled)
    count_of = {p: -1 for p in pairs}
    for p, c in zip(sampled, counts, strict=True):
        count_of[p] = int(c)
        if c >= ALWAYS_FRACTION * n_samples:
            reason[p] = "Always"
        elif c == 0:
            reason[p] = "Never"
    return PairReport(arm.names, reason, count_of, n_samples, seed,
                      time.perf_counter() - start)


def srdf_text(robot: str, report: PairReport, note: str, geometry: str) -> str:
    """MoveIt SRDF with one <disable_collisions> per disabled pair and the counts as a comment."""
    names = report.names
    lines = ['<?xml version="1.0"?>', "<!--", f"  {note}",
             f"  seed = {report.seed}, samples = {report.n_samples}, in-limit uniform "
             "configurations (numpy default_rng(seed)); collision = triangles intersect,",
             f"  geometry = {geometry} (tools/mesh_collision.py);",
             "  pairs in collision in >= "
             f"{ALWAYS_FRACTION:.0%} of the samples: Always, in none: Never; pairs in collision",
             "  at the default configuration are sampled like the others (no Default rule).",
             "  Collision counts per pair (i-j: count, reason; - = not sampled):"]
    for (i, j), c in report.counts.items():
        lines.append(f"    {names[i]} - {names[j]}: {'-' if c < 0 else c}, "
                     f"{report.reason[(i, j)] or 'enabled'}")
    lines += ["  Written by tools/collision_pairs.py; do not edit.", "-->",
              f'<robot name="{robot}" pairs_sampled_on="{geometry}" '
              f'pairs_samples="{report.n_samples}" pairs_seed="{report.seed}">']
    for (i, j), r in report.reason.items():
        if r is not None:
            lines.append(f'  <disable_collisions link1="{names[i]}" link2="{names[j]}" '
                         f'reason="{r}"/>')
    lines.append("</robot>")
    return "\n".join(lines) + "\n"


def main() -> None:
    robots, n = robots_and_samples(N_SAMPLES)
    for robot in robots:
        arm = load_arm(ROBOT_DIR / f"{robot}.urdf", robot)
        assert arm.mesh is not None
        geometry = arm.mesh.geometry
        try:
            report = classify_pairs(arm, n)
        finally:
            pb.disconnect(arm.client)
        enabled = sorted(p for p, r in report.reason.items() if r is None)
        print(f"{robot}: {len(enabled)} enabled pairs {enabled}; sampling took "
              f"{report.seconds:.1f} s")
        if robot == "xarm7":
            official = PairReport(report.names, {
                p: (None if p in XARM7_ENABLED else
                    "Adjacent" if p in arm.adjacent else "Never")
                for p in report.reason}, report.counts, report.n_samples, report.seed,
                report.seconds)
            diff = [f"{report.names[i]}-{report.names[j]}: {report.reason[(i, j)] or 'enabled'}"
                    for i, j in report.reason if report.reason[(i, j)] != official.reason[(i, j)]]
            note = ("xArm7: the pairs are MoveIt's official xarm7 SRDF: 11 "
                    "enabled; the counts below are this sampler's on the meshes, for "
                    "comparison only. Sampler verdicts that differ: " + ", ".join(diff))
            text = srdf_text(robot, official, note, geometry)
            print("differences from the official list: " + ", ".join(diff))
        else:
            text = srdf_text(robot, report, f"{robot}: self-collision pairs as MoveIt's setup "
                             "assistant finds them, on the real collision meshes.", geometry)
        if n == N_SAMPLES:
            from smmdesign.artifacts import atomic_path

            with atomic_path(ROBOT_DIR / f"{robot}.srdf") as tmp:
                tmp.write_text(text)
            print(f"wrote {ROBOT_DIR / f'{robot}.srdf'}")


if __name__ == "__main__":
    main()
