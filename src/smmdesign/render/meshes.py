"""The arm's visual meshes as numpy triangle meshes: read from the URDF's STL or OBJ files (in
the package, or in pybullet_data for the packaged Panda and iiwa), decimated.

Used by the offline viewer, which draws them itself (PyBullet draws them for the renders).
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from smmdesign.environment.transforms import rpy_to_matrix
from smmdesign.errors import RobotModelError
from smmdesign.robot import default_urdf
from smmdesign.robot.pybullet_meshes import resolve_pybullet_data, uses_pybullet_data

Mesh = tuple[np.ndarray, np.ndarray]  # vertices (V, 3) [m], faces (F, 3) int


def read_stl(path: str | Path) -> Mesh:
    """A binary STL file as (vertices (V, 3) float, faces (F, 3) int), duplicates merged."""
    data = Path(path).read_bytes()
    if len(data) < 84:
        raise RobotModelError(f"STL file {str(path)!r} is too short ({len(data)} bytes)")
    n = int(np.frombuffer(data, dtype="<u4", count=1, offset=80)[0])
    rec = np.dtype([("normal", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
    if len(data) < 84 + n * rec.itemsize:
        raise RobotModelError(f"STL file {str(path)!r} is not a binary STL of {n} triangles")
    tri = np.frombuffer(data, dtype=rec, count=n, offset=84)["v"].reshape(-1, 3).astype(float)
    vertices, inverse = np.unique(tri, axis=0, return_inverse=True)
    return vertices, inverse.reshape(-1, 3)


def read_obj(path: str | Path) -> Mesh:
    """A Wavefront OBJ file's geometry as (vertices (V, 3), faces (F, 3)); polygons are split
    into triangle fans, texture and normal indices ignored."""
    vertices: list[list[float]] = []
    faces: list[list[int]] = []
    for line in Path(path).read_text(errors="replace").splitlines():
        parts = line.split()
        if not parts:
            continue
        if parts[0] == "v":
            vertices.append([float(v) for v in parts[1:4]])
        elif parts[0] == "f":
            idx = [int(p.split("/")[0]) for p in parts[1:]]
            idx = [i - 1 if i > 0 else len(vertices) + i for i in idx]
            faces += [[idx[0], idx[k], idx[k + 1]] for k in range(1, len(idx) - 1)]
    if not vertices or not faces:
        raise RobotModelError(f"OBJ file {str(path)!r} has no triangles")
    return np.array(vertices, float), np.array(faces, int)


def read_mesh(path: str | Path) -> Mesh:
    """An STL or OBJ mesh file (by its suffix)."""
    suffix = Path(path).suffix.lower()
    if suffix == ".stl":
        return read_stl(path)
    if suffix == ".obj":
        return read_obj(path)
    raise RobotModelError(f"mesh {str(path)!r}: only .stl and .obj meshes are read")


def _mesh_file(urdf: Path, filename: str) -> Path:
    """A URDF mesh filename as a path: relative to the URDF, or inside pybullet_data."""
    if uses_pybullet_data(filename):
        return Path(resolve_pybullet_data(filename))
    return urdf.parent / filename


def decimate(mesh: Mesh, cell: float) -> Mesh:
    """Vertex clustering: vertices in one cubic cell of size `cell` [m] merge into their mean;
    degenerate and duplicate faces are dropped."""
    vertices, faces = mesh
    if cell <= 0:
        return mesh
    keys = np.floor(vertices / cell).astype(np.int64)
    _, cluster = np.unique(keys, axis=0, return_inverse=True)
    cluster = cluster.reshape(-1)
    count = np.bincount(cluster)
    merged = np.stack([np.bincount(cluster, vertices[:, k]) / count for k in range(3)], axis=1)
    f = cluster[faces]
    keep = (f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2])
    f = f[keep]
    _, first = np.unique(np.sort(f, axis=1), axis=0, return_index=True)
    return merged, f[np.sort(first)]


def link_meshes(urdf: str | Path | None = None, cell: float = 0.004) -> list[Mesh | None]:
    """The visual mesh of each link (base, links 1-7) in its link frame, decimated to `cell`.

    Mesh paths are read from the URDF's `<visual><geometry><mesh filename scale>` (relative to
    the URDF, or `package://pybullet_data/...`), placed by the visual's `<origin>`; only the
    first visual of a link is used. A link without a mesh visual gives None.
    """
    path = Path(urdf) if urdf is not None else default_urdf()
    text = re.sub(r"<!--.*?-->", "", path.read_text(), flags=re.S)  # lenient about comments
    root = ET.fromstring(text)
    out: list[Mesh | None] = []
    for link in root.findall("link"):
        mesh = link.find("visual/geometry/mesh")
        if mesh is None:
            out.append(None)
            continue
        vertices, faces = read_mesh(_mesh_file(path, mesh.get("filename", "")))
        vertices = vertices * np.array([float(v) for v in mesh.get("scale", "1 1 1").split()])
        origin = link.find("visual/origin")
        if origin is not None:
            rot = rpy_to_matrix(np.array([float(v) for v in origin.get("rpy", "0 0 0").split()]))
            vertices = vertices @ rot.T + np.array([float(v) for v in
                                                    origin.get("xyz", "0 0 0").split()])
        out.append(decimate((vertices, faces), cell))
    return out[:8]


def box_mesh(centre: np.ndarray, half: np.ndarray) -> Mesh:
    """A box as 8 vertices (3,) around `centre` with half extents `half` [m], 12 triangles."""
    signs = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
    faces = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                      [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])
    return np.asarray(centre) + signs * np.asarray(half), faces
