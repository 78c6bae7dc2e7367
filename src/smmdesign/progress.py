"""Progress on stderr for the command line: a line now and periodically while work runs, the
one-time notice that the numba kernels are about to compile, and the package's log lines."""

from __future__ import annotations

import os
import sys
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

HEARTBEAT_SECONDS = 15.0  # period of the "still working" lines on stderr [s]
_compile_notice_given = False  # the kernel notice: once per process


def kernels_cached() -> bool:
    """Whether numba's on-disk cache holds every kernel module of the package (no compile)."""
    tag = f"py{sys.version_info.major}{sys.version_info.minor}"
    cache_dir = os.environ.get("NUMBA_CACHE_DIR")
    package = Path(__file__).resolve().parent
    for source in package.rglob("*.py"):
        try:
            if "cache=True" not in source.read_text(encoding="utf-8"):
                continue
        except OSError:
            continue
        folders = ([Path(cache_dir)] if cache_dir else []) + [source.parent / "__pycache__"]
        if not any(next(f.rglob(f"{source.stem}.*.{tag}.nbi"), None) is not None
                   for f in folders if f.is_dir()):
            return False
    return True


@contextmanager
def working(what: str, every: float = HEARTBEAT_SECONDS) -> Iterator[None]:
    """A line on stderr now and every `every` seconds while the block runs (and a notice when
    the numba kernels are about to be compiled)."""
    global _compile_notice_given
    if not _compile_notice_given and not kernels_cached():
        print("smmdesign: compiling kernels (first run only, ~1-2 min)...", file=sys.stderr,
              flush=True)
    _compile_notice_given = True
    print(f"smmdesign: {what}...", file=sys.stderr, flush=True)
    start, done = time.perf_counter(), threading.Event()

    def beat() -> None:
        while not done.wait(every):
            print(f"smmdesign: {what}... {time.perf_counter() - start:.0f} s", file=sys.stderr,
                  flush=True)

    thread = threading.Thread(target=beat, daemon=True)
    thread.start()
    try:
        yield
    finally:
        done.set()
        thread.join()


@contextmanager
def log_to_stderr() -> Iterator[None]:
    """The package's progress lines (the `smmdesign` logger, INFO) on stderr for the block."""
    import logging

    logger = logging.getLogger("smmdesign")
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(logging.Formatter("smmdesign: %(message)s"))
    level = logger.level
    logger.addHandler(handler)
    logger.setLevel(logging.INFO)
    try:
        yield
    finally:
        logger.removeHandler(handler)
        logger.setLevel(level)
