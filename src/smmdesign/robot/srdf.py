"""Self-collision pairs of a robot description, read from a MoveIt SRDF.

A packaged description (`robot/<name>.srdf`) lists the link pairs that are never checked
(`<disable_collisions link1=... link2=... reason=.../>`: adjacent, colliding in the default pose,
always or never colliding); every other pair of the arm's links is checked by the Filter.
"""

from __future__ import annotations

import itertools
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from pathlib import Path

from smmdesign.errors import RobotModelError

N_ARM_LINKS = 8  # base and links 1..7
REASONS = ("Adjacent", "Default", "Never", "Always", "User")


def read_disabled_pairs(path: str | Path) -> frozenset[frozenset[str]]:
    """Link-name pairs whose collisions are disabled in a MoveIt SRDF.

    Args:
        path: The SRDF file.

    Returns:
        One two-element frozenset of link names per `<disable_collisions>` element.

    Raises:
        RobotModelError: If the file is missing, is not XML, has no `<robot>` root, or a
            `<disable_collisions>` element lacks `link1`/`link2`, names one link twice or gives
            a reason outside `REASONS`.
    """
    path = Path(path)
    try:
        root = ET.parse(path).getroot()
    except FileNotFoundError:
        raise RobotModelError(f"SRDF {str(path)!r} does not exist") from None
    except ET.ParseError as exc:
        raise RobotModelError(f"SRDF {str(path)!r} is not valid XML: {exc}") from exc
    if root.tag != "robot":
        raise RobotModelError(f"SRDF {str(path)!r}: root element is <{root.tag}>, "
                              "expected <robot>")
    pairs = set()
    for k, elem in enumerate(root.iter("disable_collisions")):
        a, b, reason = elem.get("link1"), elem.get("link2"), elem.get("reason")
        if not a or not b:
            raise RobotModelError(f"SRDF {str(path)!r}: <disable_collisions> #{k + 1} needs "
                                  f"link1 and link2, got link1={a!r}, link2={b!r}")
        if a == b:
            raise RobotModelError(f"SRDF {str(path)!r}: <disable_collisions> #{k + 1} names "
                                  f"link {a!r} twice")
        if reason is not None and reason not in REASONS:
            raise RobotModelError(f"SRDF {str(path)!r}: <disable_collisions> #{k + 1} "
                                  f"reason={reason!r}; allowed: {', '.join(REASONS)}")
        pairs.add(frozenset((a, b)))
    return frozenset(pairs)


def enabled_link_pairs(link_names: Sequence[str], srdf_path: str | Path,
                       other_links: Sequence[str] = ()) -> tuple[tuple[int, int], ...]:
    """Link pairs to check for self-collision: every pair of the arm not disabled in the SRDF.

    Args:
        link_names: Names of the base and links 1..7 (8 names, e.g. `Robot.link_names`).
        srdf_path: The robot's SRDF.
        other_links: Links of the description outside the arm (a flange, a hand) that the SRDF
            may name; their pairs are ignored.

    Returns:
        Sorted pairs (i, j), i < j, of indices into `link_names` (0 = base, i = link i).

    Raises:
        RobotModelError: If `link_names` is not 8 distinct names, the SRDF is malformed
            (read_disabled_pairs) or names a link in neither `link_names` nor `other_links`.
    """
    names = list(link_names)
    if len(names) != N_ARM_LINKS or len(set(names)) != N_ARM_LINKS:
        raise RobotModelError(f"enabled_link_pairs: link_names must be {N_ARM_LINKS} distinct "
                              f"names (base, links 1..7), got {names!r}")
    disabled = read_disabled_pairs(srdf_path)
    mentioned: set[str] = set().union(*disabled) if disabled else set()
    unknown = sorted(mentioned - set(names) - set(other_links))
    if unknown:
        raise RobotModelError(f"SRDF {str(srdf_path)!r} names links {unknown!r} that the robot "
                              f"does not have; its links: {names + list(other_links)!r}")
    return tuple((i, j) for i, j in itertools.combinations(range(N_ARM_LINKS), 2)
                 if frozenset((names[i], names[j])) not in disabled)
