"""Fit collision capsules to a robot's link meshes (dev script; the fit is
smmdesign.robot.capsule_fit).

Every point of a link's collision SURFACE (not only its vertices) ends up at least
capsule_fit.MARGIN - capsule_fit.SAMPLE_SPACING (2 mm) inside the link's capsules: the radii come
from surface samples whose spacing bounds the distance of any surface point to a sample.

Two sources of meshes and initial designs:
- the xArm7 (default): the official meshes in robot/meshes/xarm7 and a hand-made initial design
  (INITIAL: segments along the joint housings and tubes); the volume is not counted beyond the
  faces that mate with a neighbouring link (MATING). Prints the coverage numbers and a CAPSULES
  table to paste into tools/make_urdf.py (visual roles are added by hand). A few minutes.
- a pybullet_data robot (`--robot panda` or `--robot iiwa7`, tools/robot_sources.py): the
  collision meshes of the source URDF in each link frame, as PyBullet places them (collision
  origin, mesh scale); initial designs are automatic (capsule_fit.fit_auto: k = 1, 2, 3 k-means
  designs, plus the link's previous fit in tools/capsules/<robot>.json as a warm start). With
  `--radii-only` the previous segments are kept and only the radii recomputed from the surface.
  Writes tools/capsules/<robot>.json, read by tools/make_description.py.

Run: python tools/fit_capsules.py [MESH_DIR [LINK ...]]   (xArm7; default mesh dir
     src/smmdesign/robot/meshes/xarm7)
     python tools/fit_capsules.py --robot panda|iiwa7 [--quick] [--radii-only] [--maxfev N]
            [--out JSON] [LINK ...]
     (only these links refitted, the others kept from tools/capsules/<robot>.json; --out
     writes elsewhere, e.g. to run links in parallel)
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
from scipy.spatial import ConvexHull

from smmdesign.artifacts import atomic_path
from smmdesign.robot import capsule_fit as cf

LINKS = ["link_base"] + [f"link{i}" for i in range(1, 8)]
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


def penalised_sides(name: str) -> np.ndarray:
    """(6,) bool: True for bbox sides that do not mate with a neighbour (volume counted there)."""
    mating = MATING.get(name, "").split()
    return np.array([s not in mating for s in cf.SIDES])


def report(name: str, tri: np.ndarray, segs: np.ndarray, r: np.ndarray) -> str:
    """One line of coverage and tightness numbers for a link."""
    cov = cf.coverage(tri, segs, r)
    verts = tri.reshape(-1, 3)
    vol = cf.union_volume(segs, r)
    hull = ConvexHull(verts).volume
    return (f"{name:9s} caps={len(r)} surface_outside<={cov.bound * 1e3:5.2f} mm "
            f"(samples {cov.sampled * 1e3:5.2f} mm at {cov.spacing * 1e3:.1f} mm spacing) "
            f"union={vol * 1e6:5.0f} cm3 hull={hull * 1e6:5.0f} union/hull={vol / hull:4.2f}")


def fit_robot(robot: str, quick: bool = False, only: list[str] | None = None,
              radii_only: bool = False, maxfev: int | None = None,
              out: Path | None = None) -> None:
    """Refit every arm link (or those in `only`) of a tools/robot_sources.py robot; write
    tools/capsules/<robot>.json. Every side counts, the base's -z too (the shoulder check tests
    the base capsules against the ground)."""
    from robot_sources import CAPSULE_DIR, SOURCES, child_joint_origins, collision_triangles

    source = SOURCES[robot]
    meshes = collision_triangles(source)
    children = child_joint_origins(source)
    fev, grid = (300, 0.012) if quick else (1500, 0.008)
    maxfev = maxfev or fev
    src = CAPSULE_DIR / f"{robot}.json"
    out = out or src
    old = json.loads(src.read_text()) if src.exists() else {"links": {}, "report": []}
    table: dict[str, list] = dict(old["links"])
    lines: dict[str, list[str]] = {}
    current = ""
    for line in old["report"]:  # a link's line, then its notes (indented)
        current = current if line.startswith(" ") else line.split(" ")[0]
        lines.setdefault(current, []).append(line)
    for name in only or source.links:
        prev = table.get(name)
        prev_segs = np.array([[c[0], c[1]] for c in prev]) if prev else None
        before = "    before: no fit"
        if prev_segs is not None and prev:
            prev_r = np.array([c[2] for c in prev])
            before = f"    before: {report(name, meshes[name], prev_segs, prev_r)}"
        if radii_only:
            if prev_segs is None:
                raise SystemExit(f"--radii-only: {name} has no previous fit in {out}")
            segs, r = prev_segs, cf.final_radii(prev_segs, meshes[name])
            notes: tuple[str, ...] = ("segments kept from the previous fit, radii from the "
                                      "surface",)
        else:
            warm = [("previous fit", prev_segs)] if prev_segs is not None else []
            fit = cf.fit_auto(meshes[name], children.get(name), maxfev, grid, warm)
            segs, r, notes = fit.segs, fit.radii, fit.notes
        lines[name] = [report(name, meshes[name], segs, r), before] + [f"    {n}" for n in notes]
        print("\n".join(lines[name]), flush=True)
        table[name] = [[s[0].tolist(), s[1].tolist(), float(ri)]
                       for s, ri in zip(segs, r, strict=True)]
    CAPSULE_DIR.mkdir(exist_ok=True)
    table = {n: table[n] for n in source.links}
    text = json.dumps({
        "robot": robot, "source": source.urdf,
        "fit": {"margin_m": cf.MARGIN, "sample_spacing_m": cf.SAMPLE_SPACING,
                "fit_spacing_m": cf.FIT_SPACING, "maxfev": maxfev, "grid_m": grid,
                "k_tolerance": cf.K_TOLERANCE, "pad_m": cf.GENERIC_PAD,
                "free_excess_m": cf.FREE_EXCESS, "excess_weight_m2": cf.EXCESS_WEIGHT,
                "radii_only": radii_only},
        "links": table, "report": [ln for n in source.links for ln in lines.get(n, [])]},
        indent=1) + "\n"
    with atomic_path(out) as tmp:
        Path(tmp).write_text(text)
    print(f"wrote {out}")


def fit_xarm7(mesh_dir: Path, only: list[str]) -> None:
    """Fit the xArm7 links from INITIAL; print the report and a CAPSULES table."""
    lines, rows = [], []
    for name in only:
        tri = cf.read_mesh_triangles(mesh_dir / f"{name}.stl")
        init = np.array(INITIAL[name], dtype=float)
        segs = cf.fit_link(cf.surface_samples(tri, cf.FIT_SPACING), init,
                           penalised=penalised_sides(name))
        r = cf.final_radii(segs, tri)
        lines.append(report(name, tri, segs, r))
        caps = ", ".join(f"({tuple(s[0].tolist())}, {tuple(s[1].tolist())}, {ri})"
                         for s, ri in zip(segs, r, strict=True))
        rows.append(f'    "{name}": [{caps}],')
    print("\n".join(lines))
    print("CAPSULES = {\n" + "\n".join(rows) + "\n}")


def main() -> None:
    args = sys.argv[1:]
    if args and args[0] == "--robot":
        opts = {}
        for key in ("--maxfev", "--out"):
            if key in args:
                k = args.index(key)
                opts[key] = args[k + 1]
                del args[k:k + 2]
        links = [a for a in args[2:] if not a.startswith("--")]
        fit_robot(args[1], quick="--quick" in args, only=links or None,
                  radii_only="--radii-only" in args,
                  maxfev=int(opts["--maxfev"]) if "--maxfev" in opts else None,
                  out=Path(opts["--out"]) if "--out" in opts else None)
        return
    here = Path(__file__).resolve().parents[1]
    mesh_dir = Path(args[0]) if args else here / "src" / "smmdesign" / "robot" / "meshes" / "xarm7"
    fit_xarm7(mesh_dir, args[1:] or LINKS)


if __name__ == "__main__":
    main()
