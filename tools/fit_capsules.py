"""Fit collision capsules to a robot's link meshes (dev script, not part of the package).

For every link, refines an initial design (1-3 segments) with Powell's method. The radii follow
from the segments: the smallest radii, found by alternating assignment, that put every mesh vertex
MARGIN inside the union. The cost is the union volume on a grid, not counted beyond the faces that
mate with a neighbouring link (MATING, xArm7 only), plus RADIUS_WEIGHT * sum of radii (keeps
capsules slender rather than fat spheres).

Two sources of meshes and initial designs:
- the xArm7 (default): the official meshes in robot/meshes/xarm7 and a hand-made initial design
  (INITIAL: segments along the joint housings and tubes); prints the coverage numbers and a
  CAPSULES table to paste into tools/make_urdf.py (visual roles are added by hand). A few minutes.
- a pybullet_data robot (`--robot panda` or `--robot iiwa7`, tools/robot_sources.py): the
  collision meshes of the source URDF in each link frame, as PyBullet places them (collision
  origin, mesh scale); initial designs are automatic (auto_initial: k-means clusters of the
  vertices split along the principal axis, one segment per cluster along its principal axis,
  k = 1, 2, 3, the smallest k within K_TOLERANCE of the best cost kept). Writes
  tools/capsules/<robot>.json, read by tools/make_description.py.

Run: python tools/fit_capsules.py [MESH_DIR [LINK ...]]   (xArm7; default mesh dir
     src/smmdesign/robot/meshes/xarm7)
     python tools/fit_capsules.py --robot panda|iiwa7 [--quick] [LINK ...]  (only these
     links refitted, the others kept from tools/capsules/<robot>.json)
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from scipy.optimize import minimize
from scipy.spatial import ConvexHull

LINKS = ["link_base"] + [f"link{i}" for i in range(1, 8)]
MARGIN = 0.004  # [m] required clearance between every vertex and its capsule surface
RADIUS_WEIGHT = 0.02  # [m^2] cost per metre of radius
# Initial segments per link (link frame, m): along the joint housings and the tubes between.
INITIAL = {
    "link_base": [[(0, 0, 0.06), (0, 0, 0.155)], [(-0.075, -0.01, 0.022), (-0.075, 0.01, 0.022)]],
    "link1": [[(0, 0, -0.112), (0, 0, -0.02)], [(0, -0.03, 0), (0, 0.0753, 0)]],
    "link2": [[(0, 0, 0.0), (0, -0.1, 0.07)], [(0, -0.12, 0), (0, -0.16, 0)]],
    "link3": [[(0, 0, -0.101), (0, 0, -0.04)], [(0.0525, -0.067, 0), (0.0525, 0.03, 0)],
              [(0.0, 0.0, -0.03), (0.03, 0.03, 0.0)]],
    "link4": [[(0, 0, 0.085), (0.07, -0.06, 0.085)], [(0.0775, -0.06, 0), (0.0775, -0.169, 0)]],
    "link5": [[(0, 0.02, -0.173), (0, 0.04, -0.06)], [(0, 0, 0), (0, 0.086, 0)]],
    "link6": [[(0, 0, 0), (0, 0, 0.02)], [(0.076, 0, 0), (0.076, 0.069, 0)]],
    "link7": [[(0, 0, -0.014), (0, -0.005, -0.014)]],
}
# Bbox sides (-x, -y, -z, +x, +y, +z) that mate with a neighbouring link: protrusion there goes
# into the neighbour's volume (or, for the base's -z, the mounting plate) and is not counted.
MATING = {"link_base": "-z +z", "link1": "-z +y", "link2": "-z -y", "link3": "-z -y",
          "link4": "-z -y", "link5": "-z -y", "link6": "-z -y +y", "link7": "-z +z"}
SIDES = ["-x", "-y", "-z", "+x", "+y", "+z"]


def penalised_sides(name: str) -> np.ndarray:
    """(6,) bool: True for bbox sides that do not mate with a neighbour (volume counted there).

    Links without a MATING entry (robots other than the xArm7) count every side."""
    mating = MATING.get(name, "").split()
    return np.array([s not in mating for s in SIDES])


def read_stl_vertices(path: Path) -> np.ndarray:
    """Unique vertices of a binary STL file [file units], (V, 3)."""
    data = path.read_bytes()
    n = int(np.frombuffer(data, dtype="<u4", count=1, offset=80)[0])
    rec = np.dtype([("normal", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
    tri = np.frombuffer(data, dtype=rec, count=n, offset=84)
    return np.unique(tri["v"].reshape(-1, 3).astype(float), axis=0)


def segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distances of points p (N, 3) to segments a-b (K, 3) -> (K, N)."""
    ab = b - a
    den = np.maximum(np.einsum("ki,ki->k", ab, ab), 1e-18)
    t = np.clip(np.einsum("kni,ki->kn", p[None] - a[:, None], ab) / den[:, None], 0.0, 1.0)
    close = a[:, None] + t[..., None] * ab[:, None]
    return np.linalg.norm(p[None] - close, axis=-1)


def radii_for(segs: np.ndarray, verts: np.ndarray, margin: float) -> np.ndarray:
    """Smallest radii (found by alternating assignment) so the capsules cover every vertex."""
    a, b = segs[:, 0], segs[:, 1]
    d = segment_distance(verts, a, b)  # (K, V)
    k = len(segs)
    owner = np.argmin(d, axis=0)
    r = np.full(k, np.inf)
    for _ in range(20):
        mask = owner[None] == np.arange(k)[:, None]  # (K, V)
        r_new = np.where(mask, d, 0.0).max(axis=1) + margin
        if np.allclose(r_new, r, atol=1e-7):
            break
        r = r_new
        owner = np.argmin(d - r[:, None], axis=0)
    return r_new


def union_fraction(samples: np.ndarray, segs: np.ndarray, r: np.ndarray) -> float:
    """Fraction of the sample points inside the capsule union."""
    d = segment_distance(samples, segs[:, 0], segs[:, 1])
    return float(np.mean(np.any(d <= r[:, None], axis=0)))


def capsule_boxes(segs: np.ndarray, r: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Axis-aligned lower and upper corners of the capsule union, (3,) each."""
    lo = (np.minimum(segs[:, 0], segs[:, 1]) - r[:, None]).min(axis=0)
    hi = (np.maximum(segs[:, 0], segs[:, 1]) + r[:, None]).max(axis=0)
    return lo, hi


def fit_link(name: str, verts: np.ndarray, init: np.ndarray,
             maxfev: int = 2500, h: float = 0.006, pad: float = 0.05,
             excess_weight: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Refine segments (K, 2, 3) from init; returns segments and radii (K,) [m].

    The union volume is counted on an h [m] grid over the vertices' bounding box, widened by
    pad [m] on the sides that do not mate with a neighbour; with excess_weight [m^2] > 0 the
    capsules' protrusion beyond the box by more than FREE_EXCESS on those sides costs too."""
    pen = penalised_sides(name)
    lo = verts.min(axis=0) - np.where(pen[:3], pad, 0.0)
    hi = verts.max(axis=0) + np.where(pen[3:], pad, 0.0)
    axes = [np.arange(lo_i + h / 2, hi_i, h) for lo_i, hi_i in zip(lo, hi, strict=True)]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    k = len(init)

    def cost(x: np.ndarray) -> float:
        segs = x.reshape(k, 2, 3)
        r = radii_for(segs, verts, MARGIN)
        d = segment_distance(grid, segs[:, 0], segs[:, 1])
        union = np.any(d <= r[:, None], axis=0).sum() * h**3
        length = np.linalg.norm(segs[:, 1] - segs[:, 0], axis=-1)
        smooth = np.sum(np.pi * r**2 * length + 4 / 3 * np.pi * r**3)  # breaks grid plateaus
        cost = float(union + 0.01 * smooth + RADIUS_WEIGHT * np.sum(r))
        if excess_weight > 0.0:
            clo, chi = capsule_boxes(segs, r)
            excess = np.concatenate([verts.min(axis=0) - clo, chi - verts.max(axis=0)])
            cost += excess_weight * float(np.sum(np.clip(excess[pen] - FREE_EXCESS, 0.0, None)))
        return cost

    res = minimize(cost, np.asarray(init, dtype=float).ravel(), method="Powell",
                   options={"xtol": 2e-4, "ftol": 1e-10, "maxfev": maxfev})
    segs = np.round(res.x.reshape(k, 2, 3), 4)
    return segs, np.ceil(radii_for(segs, verts, MARGIN) * 1e4) / 1e4


def report(name: str, verts: np.ndarray, segs: np.ndarray, r: np.ndarray,
           rng: np.random.Generator) -> str:
    """One line of coverage numbers for a link."""
    d = segment_distance(verts, segs[:, 0], segs[:, 1]) - r[:, None]
    outside = d.min(axis=0).max()
    lo, hi = capsule_boxes(segs, r)
    vlo, vhi = verts.min(axis=0), verts.max(axis=0)
    box_lo, box_hi = lo - 0.01, hi + 0.01
    samples = box_lo + (box_hi - box_lo) * rng.random((200000, 3))
    vol = union_fraction(samples, segs, r) * float(np.prod(box_hi - box_lo))
    hull = ConvexHull(verts).volume
    bbox = float(np.prod(vhi - vlo))
    excess = np.concatenate([vlo - lo, hi - vhi])
    pen = penalised_sides(name)
    return (f"{name:9s} caps={len(r)} max_outside={outside * 1e3:5.2f} mm "
            f"union={vol * 1e6:5.0f} cm3 hull={hull * 1e6:5.0f} bbox={bbox * 1e6:5.0f} "
            f"union/hull={vol / hull:4.2f} union/bbox={vol / bbox:4.2f} "
            f"excess free={excess[pen].max() * 1e3:4.1f} mm "
            f"mating={excess[~pen].max(initial=0.0) * 1e3:4.1f} mm")


# ---- any robot: automatic initial designs (pybullet_data sources, tools/robot_sources.py) -------
GENERIC_PAD = 0.08  # [m] grid beyond the mesh box: protrusion up to this far is counted
FREE_EXCESS = 0.02  # [m] protrusion beyond the mesh box allowed before EXCESS_WEIGHT applies
EXCESS_WEIGHT = 0.05  # [m^2] cost per metre of protrusion beyond FREE_EXCESS, per box side
K_TOLERANCE = 0.10  # keep the fewest capsules whose cost is within this fraction of the best


def auto_initial(verts: np.ndarray, k: int, seeds: np.ndarray | None = None,
                 iterations: int = 30) -> np.ndarray:
    """Initial segments (k, 2, 3) [m]: k-means clusters of the vertices, each one segment.

    The clusters start from `seeds` (k points, e.g. the link's joint origins) or, without
    seeds, as k slices along the vertices' principal axis, and are refined by Lloyd
    iterations; each segment runs along its cluster's principal axis between the 10th and 90th
    percentiles of the projections onto it. Deterministic.
    """
    centre = verts.mean(axis=0)
    if seeds is None:
        axis = np.linalg.svd(verts - centre, full_matrices=False)[2][0]
        t = (verts - centre) @ axis
        edges = np.quantile(t, np.linspace(0, 1, k + 1))
        label = np.clip(np.searchsorted(edges, t, side="right") - 1, 0, k - 1)
    else:
        label = np.argmin(np.linalg.norm(verts[:, None] - seeds[None], axis=-1), axis=1)
    for _ in range(iterations):
        means = np.array([verts[label == c].mean(axis=0) if np.any(label == c) else centre
                          for c in range(k)])
        new = np.argmin(np.linalg.norm(verts[:, None] - means[None], axis=-1), axis=1)
        if np.array_equal(new, label):
            break
        label = new
    segs = []
    for c in range(k):
        pts = verts[label == c] if np.sum(label == c) >= 3 else verts
        mid = pts.mean(axis=0)
        u = np.linalg.svd(pts - mid, full_matrices=False)[2][0]
        proj = (pts - mid) @ u
        lo, hi = np.quantile(proj, [0.1, 0.9])
        segs.append([mid + lo * u, mid + hi * u])
    return np.array(segs)


def initial_designs(verts: np.ndarray, k: int,
                    child_origin: np.ndarray | None) -> list[tuple[str, np.ndarray]]:
    """Automatic initial designs with k segments: principal-axis slices, and for k = 2, 3
    clusters seeded at the link's joint origin and its child joint's origin (and midpoint)."""
    out = [("principal axis", auto_initial(verts, k))]
    if child_origin is not None and k > 1:
        seeds = np.linspace(np.zeros(3), child_origin, k)
        out.append(("joint origins", auto_initial(verts, k, seeds)))
    return out


def fit_auto(name: str, verts: np.ndarray, child_origin: np.ndarray | None, maxfev: int,
             h: float) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """Fit 1, 2 and 3 capsules from each initial design; per k keep the smallest union, then
    the fewest capsules within K_TOLERANCE of the best union volume.

    Returns:
        Segments (K, 2, 3), radii (K,) [m] and one note per fit.
    """
    fits, notes = [], []
    box_lo, box_hi = verts.min(axis=0) - 0.12, verts.max(axis=0) + 0.12
    samples = box_lo + (box_hi - box_lo) * np.random.default_rng(1).random((200000, 3))
    for k in (1, 2, 3):
        best_k = None
        for label, init in initial_designs(verts, k, child_origin):
            segs, r = fit_link(name, verts, init, maxfev=maxfev, h=h, pad=GENERIC_PAD,
                               excess_weight=EXCESS_WEIGHT)
            keep = r > MARGIN + 1e-6  # a capsule that owns no vertex has radius MARGIN
            segs, r = segs[keep], r[keep]
            vol = union_fraction(samples, segs, r) * float(np.prod(box_hi - box_lo))
            notes.append(f"k={k} from {label}: {len(r)} capsules, union {vol * 1e6:.0f} cm3, "
                         f"radii {np.round(r, 4).tolist()}")
            if best_k is None or vol < best_k[0]:
                best_k = (vol, segs, r)
        assert best_k is not None
        fits.append(best_k)
    best = min(f[0] for f in fits)
    vol, segs, r = next(f for f in fits if f[0] <= (1 + K_TOLERANCE) * best)
    return segs, r, notes


def fit_robot(robot: str, quick: bool = False, only: list[str] | None = None) -> None:
    """Fit every arm link (or those in `only`, keeping the others' fits) of a
    tools/robot_sources.py robot; write tools/capsules/<robot>.json.

    Every side counts, the base's -z too: the shoulder check tests the base capsules against
    the ground, so protrusion below the mounting face is not free.
    """
    import json

    from robot_sources import CAPSULE_DIR, SOURCES, child_joint_origins, collision_vertices

    source = SOURCES[robot]
    meshes = collision_vertices(source)
    children = child_joint_origins(source)
    maxfev, h = (300, 0.012) if quick else (1500, 0.008)
    rng = np.random.default_rng(0)
    out = CAPSULE_DIR / f"{robot}.json"
    table: dict[str, list] = {}
    lines: list[str] = []
    if only:
        old = json.loads(out.read_text())
        table = {n: c for n, c in old["links"].items() if n not in only}
        current = ""
        for line in old["report"]:  # a link's line, then its notes (indented)
            current = current if line.startswith(" ") else line.split(" ")[0]
            if current not in only:
                lines.append(line)
    for name in only or source.links:
        segs, r, notes = fit_auto(name, meshes[name], children.get(name), maxfev, h)
        lines.append(report(name, meshes[name], segs, r, rng))
        lines += [f"    {n}" for n in notes]
        print("\n".join([lines[-len(notes) - 1]] + lines[-len(notes):]), flush=True)
        table[name] = [[s[0].tolist(), s[1].tolist(), float(ri)]
                       for s, ri in zip(segs, r, strict=True)]
    CAPSULE_DIR.mkdir(exist_ok=True)
    table = {n: table[n] for n in source.links}
    out.write_text(json.dumps({
        "robot": robot, "source": source.urdf, "margin_m": MARGIN,
        "fit": {"maxfev": maxfev, "grid_m": h, "k_tolerance": K_TOLERANCE, "pad_m": GENERIC_PAD,
                "free_excess_m": FREE_EXCESS, "excess_weight_m2": EXCESS_WEIGHT},
        "links": table, "report": lines}, indent=1) + "\n")
    print(f"wrote {out}")


def main() -> None:
    if len(sys.argv) > 1 and sys.argv[1] == "--robot":
        links = [a for a in sys.argv[3:] if not a.startswith("--")]
        fit_robot(sys.argv[2], quick="--quick" in sys.argv[3:], only=links or None)
        return
    here = Path(__file__).resolve().parents[1]
    mesh_dir = Path(sys.argv[1]) if len(sys.argv) > 1 else \
        here / "src" / "smmdesign" / "robot" / "meshes" / "xarm7"
    only = sys.argv[2:] or LINKS
    rng = np.random.default_rng(0)
    lines, rows = [], []
    for name in only:
        verts = read_stl_vertices(mesh_dir / f"{name}.stl")
        segs, r = fit_link(name, verts, np.array(INITIAL[name], dtype=float))
        lines.append(report(name, verts, segs, r, rng))
        caps = ", ".join(f"({tuple(s[0].tolist())}, {tuple(s[1].tolist())}, {ri})"
                         for s, ri in zip(segs, r, strict=True))
        rows.append(f'    "{name}": [{caps}],')
    print("\n".join(lines))
    print("CAPSULES = {\n" + "\n".join(rows) + "\n}")


if __name__ == "__main__":
    main()
