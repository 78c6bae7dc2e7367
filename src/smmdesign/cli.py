"""Command line: `smmdesign evaluate | inspect | render | view | add-arm`.

Score a mounting design of the dual-arm pepper harvester on a task set, summarize any artifact
of the study, picture a design or open its self-motion manifolds in an offline 3-D viewer, or
turn any 7-DOF URDF into a description the study can use.
Every failure ends in a one-line message on stderr and exit status 2.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import re
import sys
import tempfile
import warnings
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np

from smmdesign.errors import SmmDesignError
from smmdesign.progress import log_to_stderr, working

TASKSET_HELP = "task-set HDF5 file, or a target file (.csv, .json; world frame)"
DESIGN_HELP = ("the design's fields in the config's order, comma-separated, e.g. "
               "x,y,z,pitch_deg,camber_deg [m, deg]; negative values are accepted "
               "(--design -0.05,0.3,0.5,90,25 or --design=-0.05,...)")
CONFIG_HELP = ("config YAML file(s); later files override earlier ones, deep-merged as by "
               "snakemake --configfile (default: the paper's study)")
# --output suffix -> format; JPEG through Pillow (a dependency of matplotlib) when installed
IMAGE_FORMATS = {".png": "PNG", **({".jpg": "JPEG", ".jpeg": "JPEG"}
                                   if importlib.util.find_spec("PIL") is not None else {})}
HTML_SUFFIXES = {".html": "HTML", ".htm": "HTML"}

EXAMPLES = {
    "evaluate": """examples:
  smmdesign evaluate --design 0.3,0.2,0.5,90,25 --taskset results/tasks/heldout_00.h5
  smmdesign evaluate --design=-0.05,0.3,0.5,90,25 --taskset results/tasks/train.h5 --json
  smmdesign evaluate --design 0.3,0.2,0.5,90,25 --taskset results/panda/tasks/train.h5 \\
      --config config/config.yaml config/panda.yaml""",
    "inspect": """examples:
  smmdesign inspect results/tasks/train.h5         # a task set: attributes and datasets
  smmdesign inspect results/smm/MD/train.h5        # an SMM cache: samples, components, MD
  smmdesign inspect results/designs/MD.json        # a design file""",
    "render": """examples:
  smmdesign render --design 0.3,0.2,0.5,90,25 --taskset results/tasks/train.h5 --output md.png
  smmdesign render --design 0.3,0.2,0.5,90,25 --taskset results/tasks/train.h5 --output md.jpg

The image format follows the suffix of --output: .png, or .jpg/.jpeg (JPEG).""",
    "view": """examples:
  smmdesign view --design 0.3,0.2,0.5,90,25 --taskset results/tasks/train.h5 --output md.html

The HTML file is self-contained (plotly.js embedded): open it in any browser, offline.""",
    "add-arm": """examples:
  DATA=$(python -c "import pybullet_data; print(pybullet_data.getDataPath())")
  smmdesign add-arm $DATA/franka_panda/panda.urdf --base panda_link0 --tip panda_hand \\
      --tool-offset 0 0 0.1034 --out arms/panda
  smmdesign add-arm $DATA/kuka_iiwa/model.urdf --base lbr_iiwa_link_0 \\
      --tip lbr_iiwa_link_7 --tool-offset 0 0 0.219 --out arms/iiwa

Then use the printed lines in a config file (robot.urdf, robot.tool_offset).""",
}


class CliError(SmmDesignError):
    """Bad command-line input (an option's value), reported before any work."""


def _join_negative_designs(argv: Sequence[str]) -> list[str]:
    """`--design -0.05,...` as `--design=-0.05,...`: argparse would read the value as an option."""
    args, out, i = list(argv), [], 0
    while i < len(args):
        if args[i] == "--design" and i + 1 < len(args) and re.match(r"-[0-9.]", args[i + 1]):
            out.append(f"--design={args[i + 1]}")
            i += 2
        else:
            out.append(args[i])
            i += 1
    return out


def _check_taskset(path: str) -> None:
    """--taskset is an existing file (its content is checked when read)."""
    if not Path(path).is_file():
        state = "is a directory" if Path(path).is_dir() else "does not exist"
        raise CliError(f"--taskset {path!r} {state}; expected a task-set HDF5 file (e.g. "
                       "results/tasks/train.h5) or a target file (.csv, .json)")


def _is_target_file(path: str) -> bool:
    return Path(path).suffix.lower() in (".csv", ".json")


def _taskset_file(path: str, folder: Path) -> Path:
    """--taskset as a task-set HDF5 file: a target file (CSV, JSON, world frame) is written to
    `folder`/train.h5."""
    if not _is_target_file(path):
        return Path(path)
    from smmdesign.task import read_target_file, write_taskset

    out = folder / "train.h5"
    write_taskset(out, read_target_file(path))
    return out


def _check_output(path: str, formats: dict[str, str]) -> str:
    """--output checked before any work: a file name with a known suffix in a writable folder.

    Returns:
        The output format (e.g. "PNG").

    Raises:
        CliError: Naming the problem and what is allowed.
    """
    out = Path(path)
    first = next(iter(formats))
    if out.is_dir():
        raise CliError(f"--output {path!r} is a directory; expected a file name, e.g. "
                       f"{str(out / ('design' + first))!r}")
    suffix = out.suffix.lower()
    if suffix not in formats:
        raise CliError(f"--output {path!r}: unknown file type {suffix or '(no suffix)'!r}; "
                       f"expected one of {', '.join(formats)}")
    folder = out.parent
    if not folder.exists():
        raise CliError(f"--output {path!r}: folder {str(folder)!r} does not exist (create it "
                       "first)")
    if not folder.is_dir():
        raise CliError(f"--output {path!r}: {str(folder)!r} is not a folder")
    try:  # a real write: permission bits alone miss read-only file systems (and root)
        fd, probe = tempfile.mkstemp(dir=folder, prefix=".smmdesign-", suffix=".tmp")
        os.close(fd)
        os.unlink(probe)
    except OSError as exc:
        raise CliError(f"--output {path!r}: cannot write into folder {str(folder)!r} "
                       f"({exc.strerror or exc})") from None
    if out.exists() and not os.access(out, os.W_OK):
        raise CliError(f"--output {path!r} exists and is read-only")
    return formats[suffix]


def _replace_atomically(source: Path, output: Path, fmt: str) -> None:
    """Write the PNG `source` to `output` in format `fmt` (PNG or JPEG) through a temporary file
    in the output's folder, so that a failure leaves no partial file."""
    fd, tmp = tempfile.mkstemp(dir=output.parent, prefix=f".{output.name}.", suffix=".tmp")
    os.close(fd)
    try:
        if fmt == "PNG":
            Path(tmp).write_bytes(source.read_bytes())
        else:
            from PIL import Image

            with Image.open(source) as image:
                image.convert("RGB").save(tmp, format=fmt, quality=95)
        os.replace(tmp, output)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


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
    _check_taskset(args.taskset)
    if _is_target_file(args.taskset):
        from smmdesign.task import read_target_file

        tasks = read_target_file(args.taskset)
    else:
        tasks = read_tasks(args.taskset)
    with working(f"scoring the design on {len(tasks)} tuples of {args.taskset}"):
        ev = st.model.evaluate(rho, tasks)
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
def _evaluated(args: argparse.Namespace) -> Iterator[tuple[Any, Path, Path, Path, Path]]:
    """The design of --design scored on --taskset in a temporary folder, as the smm rule does:
    (settings, design JSON, SMM cache, summary JSON, task-set file)."""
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
        taskset = _taskset_file(args.taskset, Path(tmp))
        with working(f"tracing the design's self-motion manifolds on {args.taskset}"):
            evaluate(st.model, "cli", name, design, taskset, smm, summary)
        yield st, design, smm, summary, taskset


def _render(args: argparse.Namespace) -> int:
    from smmdesign.study import render

    fmt = _check_output(args.output, IMAGE_FORMATS)
    _check_taskset(args.taskset)
    with _evaluated(args) as (st, design, _, summary, taskset):
        png = design.with_name("render.png")
        with working("rendering"):
            render(st.robot, st.environment, st.render, design, taskset, summary, png)
        _replace_atomically(png, Path(args.output), fmt)
    print(f"wrote {args.output}")
    return 0


def _view(args: argparse.Namespace) -> int:
    from smmdesign.study import viewer

    _check_output(args.output, HTML_SUFFIXES)
    _check_taskset(args.taskset)
    with _evaluated(args) as (st, design, smm, _, taskset):
        with working("writing the viewer"):
            viewer(st.robot, st.environment, st.render, "design", design, smm, taskset,
                   args.output)
    print(f"wrote {args.output}")
    return 0


def _add_arm(args: argparse.Namespace) -> int:
    from smmdesign.robot.add_arm import AddArmSettings, add_arm, summary
    from smmdesign.smm.completeness import smm_completeness

    if not Path(args.urdf).is_file():
        raise CliError(f"URDF {args.urdf!r} does not exist")
    given = {"maxfev": args.maxfev, "pair_samples": args.pair_samples,
             "check_samples": args.check_samples}
    for key, value in given.items():
        if value is not None and value < 1:
            raise CliError(f"--{key.replace('_', '-')} must be >= 1, got {value}")
    if not 0.0 <= args.opening <= 1.0:
        raise CliError(f"--opening must be in [0, 1], got {args.opening}")
    settings = AddArmSettings(opening=args.opening,
                              **{k: v for k, v in given.items() if v is not None})
    with working(f"describing the arm {args.base} .. {args.tip} of {args.urdf}"):
        result = add_arm(args.urdf, args.base, args.tip, args.out, tuple(args.tool_offset),
                         args.name, settings, smm_completeness)
    print(f"wrote {result.urdf} and {result.srdf}\n{summary(result)}\n\nconfig lines:\n"
          f"{result.config_lines()}")
    return 0


def _version() -> str:
    import smmdesign

    return f"smmdesign {smmdesign.__version__}"


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the `smmdesign` command."""
    fmt = argparse.RawDescriptionHelpFormatter
    p = argparse.ArgumentParser(
        prog="smmdesign", formatter_class=fmt, description=__doc__,
        epilog="Run `smmdesign COMMAND --help` for a command's options and examples.\n"
               "The study itself is a Snakemake workflow: snakemake --cores 2")
    p.add_argument("--version", action="version", version=_version())
    p.add_argument("--traceback", action="store_true",
                   help="on an error, show the Python traceback instead of a one-line message")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    def command(name: str, summary: str, description: str) -> argparse.ArgumentParser:
        return sub.add_parser(name, help=summary, description=description,
                              epilog=EXAMPLES[name], formatter_class=fmt)

    e = command("evaluate", "score a design on a task set (success rate, MD, M)",
                "Score one mounting design on a task set as the study does: the success rate "
                "(pepper pairs both arms reach), the manipulability density MD and M. Prints "
                "one value per line, or JSON.")
    e.add_argument("--design", required=True, help=DESIGN_HELP)
    e.add_argument("--taskset", required=True, help=TASKSET_HELP)
    e.add_argument("--config", nargs="+", action="extend", default=None, metavar="YAML",
                   help=CONFIG_HELP)
    e.add_argument("--json", action="store_true", help="print JSON")
    e.set_defaults(func=_evaluate)
    i = command("inspect", "summarize an artifact (HDF5, JSON or CSV)",
                "Summarize an artifact of the study: attributes and datasets of an HDF5 file "
                "(task set, SMM cache, design cache, landscape), a design JSON or a CSV table. "
                "Every dataset is read back, so a damaged file is reported, not summarized.")
    i.add_argument("file", help="the artifact (.h5, .json or .csv)")
    i.set_defaults(func=_inspect)
    r = command("render", "picture of a design reaching its best pepper pair",
                "Score the design on the task set, then draw its two arms in the "
                "configurations of its best pepper pair (three-quarter view, top-view inset).")
    r.add_argument("--design", required=True, help=DESIGN_HELP)
    r.add_argument("--taskset", required=True, help=TASKSET_HELP)
    r.add_argument("--output", required=True,
                   help=f"image file; its suffix sets the format ({', '.join(IMAGE_FORMATS)})")
    r.add_argument("--config", nargs="+", action="extend", default=None, metavar="YAML",
                   help=CONFIG_HELP)
    r.set_defaults(func=_render)
    v = command("view", "offline 3-D viewer (one HTML file) of a design's SMMs",
                "Score the design on the task set, then write a self-contained HTML page with "
                "a 3-D view of both arms along their self-motion manifolds, pair by pair.")
    v.add_argument("--design", required=True, help=DESIGN_HELP)
    v.add_argument("--taskset", required=True, help=TASKSET_HELP)
    v.add_argument("--output", required=True, help=f"HTML file ({', '.join(HTML_SUFFIXES)})")
    v.add_argument("--config", nargs="+", action="extend", default=None, metavar="YAML",
                   help=CONFIG_HELP)
    v.set_defaults(func=_view)
    a = command("add-arm", "a description of any 7-DOF URDF for the study",
                "Extract the arm between --base and --tip of a URDF (fixed links merged, a hand "
                "beyond link 7 kept as the tool with its fingers frozen, continuous joints as "
                "full turns), fit capsules to every link's collision surface, sample the "
                "self-collision pairs on the collision geometry, write URDF, SRDF and visual "
                "meshes into --out, check FK against the source (PyBullet) and SMM "
                "completeness, and print the config lines that use it.")
    a.add_argument("urdf", help="the source URDF (mesh or primitive collision geometry)")
    a.add_argument("--base", required=True, help="the link the arm is mounted by (link 0)")
    a.add_argument("--tip", required=True,
                   help="link 7 (a bare flange) or a link beyond it, e.g. a hand: everything "
                        "hanging from link 7 then becomes the tool")
    a.add_argument("--out", required=True, help="output folder (not inside the package)")
    a.add_argument("--tool-offset", nargs=3, type=float, default=[0.0, 0.0, 0.0],
                   metavar=("X", "Y", "Z"), help="tool point in the --tip link's frame [m] "
                   "(default: its origin)")
    a.add_argument("--name", default=None, help="description name (default: the URDF's robot "
                   "name); the files are NAME.urdf and NAME.srdf")
    a.add_argument("--opening", type=float, default=1.0,
                   help="fraction of their range the tool's finger joints are frozen at "
                        "(0 = lower limit, 1 = upper; default 1)")
    a.add_argument("--maxfev", type=int, default=None,
                   help="capsule fit effort: Powell evaluations per initial design (default 300)")
    a.add_argument("--pair-samples", type=int, default=None,
                   help="random configurations of the self-collision sampling (default 10000)")
    a.add_argument("--check-samples", type=int, default=None,
                   help="random configurations of the FK and SMM-completeness checks "
                        "(default 50)")
    a.set_defaults(func=_add_arm)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point; returns the exit code (2 with a one-line message for any failure)."""
    args = build_parser().parse_args(_join_negative_designs(sys.argv[1:] if argv is None
                                                            else argv))
    prefix = f"smmdesign {args.command}: error:"
    try:
        with log_to_stderr():
            return int(args.func(args))
    except KeyboardInterrupt:
        print(f"smmdesign {args.command}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # the reader stopped early (`smmdesign inspect x.h5 | head`)
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())  # no second error when Python flushes stdout
        return 0
    except Exception as exc:  # every failure: a message and status 2, not a traceback
        if args.traceback:
            raise
        if isinstance(exc, SmmDesignError):
            message = str(exc)
        elif isinstance(exc, OSError):
            message = f"{exc.strerror or exc}" + (f": {exc.filename!r}" if exc.filename else "")
        else:
            message = (f"unexpected {type(exc).__name__}: {exc} (rerun with --traceback to "
                       "see where)")
        print(f"{prefix} {message}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
