"""Visual meshes that stay in the installed pybullet_data (the Panda's and the iiwa7's).

The packaged `panda.urdf` and `iiwa7.urdf` name their visual meshes
`package://pybullet_data/<path inside pybullet_data>` (they are not copied into this package).
PyBullet cannot find such a file by itself: it drops `package://` and looks relative to the
URDF's folder and its ancestors only (`setAdditionalSearchPath` is not used for meshes), and a
missing mesh fails the whole `loadURDF`, even with `URDF_IGNORE_VISUAL_SHAPES`. So the loader
loads a copy of the URDF text with these names replaced by absolute paths (visual loads) or with
the `<visual>` elements removed (kinematic and collision loads, which never read them).
"""

from __future__ import annotations

import re
from pathlib import Path

PYBULLET_DATA_URI = "package://pybullet_data/"


def uses_pybullet_data(urdf_text: str) -> bool:
    """True if the URDF names meshes inside pybullet_data (`package://pybullet_data/...`)."""
    return PYBULLET_DATA_URI in urdf_text


def resolve_pybullet_data(urdf_text: str) -> str:
    """URDF text with `package://pybullet_data/` replaced by the installed folder's path.

    Args:
        urdf_text: The URDF's text.

    Returns:
        The same text with absolute mesh paths, loadable by PyBullet from any folder.
    """
    import pybullet_data

    root = Path(pybullet_data.getDataPath()).resolve().as_posix()
    return urdf_text.replace(PYBULLET_DATA_URI, root + "/")


def strip_visuals(urdf_text: str) -> str:
    """URDF text without its `<visual>` elements (PyBullet then draws the collision shapes)."""
    return re.sub(r"<visual\b.*?</visual>", "", urdf_text, flags=re.S)


def loadable_urdf_text(urdf_text: str, visual: bool) -> str:
    """The text PyBullet should load: meshes resolved for a visual load, else no visuals.

    Args:
        urdf_text: The URDF's text.
        visual: True for a load that shows the visual meshes.

    Returns:
        URDF text for a temporary copy (its collision shapes must be primitives or absolute).
    """
    return resolve_pybullet_data(urdf_text) if visual else strip_visuals(urdf_text)
