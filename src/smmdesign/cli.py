"""Command line: `smmdesign evaluate | inspect | render | view`."""

from __future__ import annotations

import argparse
import json
import re
import sys
import warnings
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np

from smmdesign.errors import SmmDesignError

DESIGN_HELP = "the design's fields in the config's order, e.g. x,y,z,pitch_deg,camber_deg"


def _parse_design(text: str, fields: tuple[str, ...]) -> np.ndarray:
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        values = []
    if len(values) != len(fields) or not np.all(np.isfinite(values)):
        raise SmmDesignError(f"--design must be {len(fields)} comma-separated numbers "
                             f"{','.join(fields)} (metres, degrees), got {text!r}")
    return np.array(values)


def _evaluate(args: argparse.Namespace) -> int:
    from smmdesign.config import load_config
    from smmdesign.study.common import read_tasks
    from smmdesign.study.settings import StudySettings

    config = load_config(args.config)
    st = StudySettings.from_config(config)
    param = st.design.parameterization
    rho = _parse_design(args.design, param.fields)
    space = st.space
    if not bool(space.contains(rho)):
        warnings.warn(f"design {rho.tolist()} lies outside the configured search space "
                      f"[{space.lower.tolist()}, {space.upper.tolist()}]; evaluating it anyway",
                      stacklevel=1)
    ev = st.model.evaluate(rho, read_tasks(args.taskset))
    out = {"success_rate": ev.success_rate, "md": ev.md, "m": ev.m, "n_targets": ev.n_targets,
           "shoulders_feasible": ev.shoulders_feasible}
    if args.json:
        print(json.dumps(out, sort_keys=True))
    else:
        print(f"success_rate {ev.success_rate:.4f}\nmd {ev.md:.6f}\nm {ev.m:.6f}\n"
              f"n_targets {ev.n_targets}\nshoulders_feasible {ev.shoulders_feasible}")
    return 0


def _inspect(args: argparse.Namespace) -> int:
    from smmdesign.inspection import summarize

    print(summarize(Path(args.file)))
    return 0


@contextmanager
def _evaluated(args: argparse.Namespace) -> Iterator[tuple[Any, Path, Path, Path]]:
    """The design of --design scored on --taskset in a temporary folder, as the smm rule does:
    (settings, design JSON, SMM cache, summary JSON)."""
    import tempfile

    from smmdesign.config import load_config
    from smmdesign.design import write_design_json
    from smmdesign.study import evaluate
    from smmdesign.study.settings import StudySettings

    st = StudySettings.from_config(load_config(args.config))
    rho = _parse_design(args.design, st.design.parameterization.fields)
    stem = Path(args.taskset).stem
    name = stem if re.fullmatch(r"train|heldout_\d+", stem) else "train"
    with tempfile.TemporaryDirectory() as tmp:
        design, smm, summary = (Path(tmp) / n for n in ("design.json", "smm.h5", "summary.json"))
        write_design_json(design, "cli", rho, 0.0, 0, 0.0, st.design.parameterization,
                          note=f"smmdesign {args.command}")
        evaluate(st.model, "cli", name, design, args.taskset, smm, summary)
        yield st, design, smm, summary


def _render(args: argparse.Namespace) -> int:
    from smmdesign.study import render

    with _evaluated(args) as (st, design, _, summary):
        render(st.robot, st.environment, st.render, design, args.taskset, summary, args.output)
    print(f"wrote {args.output}")
    return 0


def _view(args: argparse.Namespace) -> int:
    from smmdesign.study import viewer

    with _evaluated(args) as (st, design, smm, _):
        viewer(st.robot, st.environment, st.render, "design", design, smm, args.taskset,
               args.output)
    print(f"wrote {args.output}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the `smmdesign` command."""
    p = argparse.ArgumentParser(prog="smmdesign", description=__doc__)
    sub = p.add_subparsers(dest="command", required=True)
    e = sub.add_parser("evaluate", help="score a design on a task set (success rate, MD, M)")
    e.add_argument("--design", required=True, help=DESIGN_HELP)
    e.add_argument("--taskset", required=True, help="task-set HDF5 file")
    e.add_argument("--config", default=None, help="config YAML (default: the paper's)")
    e.add_argument("--json", action="store_true", help="print JSON")
    e.set_defaults(func=_evaluate)
    i = sub.add_parser("inspect", help="summarize an artifact (HDF5, JSON or CSV)")
    i.add_argument("file")
    i.set_defaults(func=_inspect)
    r = sub.add_parser("render", help="PNG of a design reaching its best pepper pair")
    r.add_argument("--design", required=True, help=DESIGN_HELP)
    r.add_argument("--taskset", required=True, help="task-set HDF5 file")
    r.add_argument("--output", required=True, help="PNG path")
    r.add_argument("--config", default=None, help="config YAML (default: the paper's)")
    r.set_defaults(func=_render)
    v = sub.add_parser("view", help="offline 3-D viewer (one HTML file) of a design's SMMs")
    v.add_argument("--design", required=True, help=DESIGN_HELP)
    v.add_argument("--taskset", required=True, help="task-set HDF5 file")
    v.add_argument("--output", required=True, help="HTML path")
    v.add_argument("--config", default=None, help="config YAML (default: the paper's)")
    v.set_defaults(func=_view)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point; returns the exit code (2 with a message for bad input)."""
    args = build_parser().parse_args(argv)
    try:
        return int(args.func(args))
    except SmmDesignError as exc:
        print(f"smmdesign {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
