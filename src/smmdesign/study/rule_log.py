"""A rule's log: stderr and the `smmdesign` logger go to the file Snakemake names in `log:`."""

from __future__ import annotations

import logging
import sys
import time
import traceback
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

log = logging.getLogger("smmdesign")
PROGRESS_SECONDS = 30.0  # at most one progress line per this many seconds [s]


def progress(what: str, total: int, every: float = PROGRESS_SECONDS
             ) -> Callable[[int], None]:
    """A reporter `report(done)` logging "what: done/total (pct), elapsed, ETA" at most once
    per `every` seconds [s] (and never for the last item: the rule's own line follows)."""
    start = time.perf_counter()
    last = start

    def report(done: int) -> None:
        nonlocal last
        now = time.perf_counter()
        if done >= total or now - last < every:
            return
        last = now
        elapsed = now - start
        eta = elapsed * (total - done) / max(done, 1)
        log.info("%s: %d/%d (%.0f %%), %.0f s elapsed, about %.0f s to go", what, done, total,
                 100.0 * done / max(total, 1), elapsed, eta)

    return report


def _label(path: str | Path) -> str:
    """The rule a log belongs to: its path below the results' logs/ folder, without suffix."""
    parts = Path(path).with_suffix("").parts
    if "logs" in parts:
        below = parts[len(parts) - parts[::-1].index("logs"):]
        if below:
            return "/".join(below)
    return Path(path).stem


@contextmanager
def logged(path: str | Path) -> Iterator[None]:
    """Send stderr and the `smmdesign` logger to `path` (a rule's log:) for the block; the
    logger's lines also go to the original stderr (Snakemake's console), named by the log."""
    with open(path, "w", buffering=1) as fh:
        old = sys.stderr
        sys.stderr = fh
        handler = logging.StreamHandler(fh)
        handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(message)s"))
        console = logging.StreamHandler(old)
        console.setFormatter(logging.Formatter(f"%(asctime)s [{_label(path)}] %(message)s",
                                               "%H:%M:%S"))
        log.addHandler(handler)
        log.addHandler(console)
        log.setLevel(logging.INFO)
        try:
            yield
        except BaseException:
            fh.write(traceback.format_exc())
            raise
        finally:
            log.removeHandler(handler)
            log.removeHandler(console)
            sys.stderr = old
