"""The `smmdesign` command: evaluate, inspect, errors."""

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from smmdesign.cli import main
from smmdesign.environment import Ridge
from smmdesign.task import generate_taskset, write_taskset


@pytest.fixture(scope="module")
def taskset(tmp_path_factory):
    path = tmp_path_factory.mktemp("cli") / "tasks.h5"
    write_taskset(path, generate_taskset(Ridge(), 3, seed=4))
    return path


@pytest.fixture(scope="module")
def coarse_config(tmp_path_factory):
    path = tmp_path_factory.mktemp("cfg") / "config.yaml"
    path.write_text("smm:\n  step_deg: 2.0\n  max_gap_rad: 0.1\n")
    return path


def test_evaluate_prints_metrics_as_json(taskset, coarse_config, capsys):
    code = main(["evaluate", "--design", "0.3,0.2,0.5,90,25", "--taskset", str(taskset),
                 "--config", str(coarse_config), "--json"])
    out = json.loads(capsys.readouterr().out)
    assert code == 0
    assert set(out) >= {"success_rate", "md", "m"}
    assert 0.0 <= out["success_rate"] <= 1.0 and 0.0 <= out["md"] <= out["m"]


def test_evaluate_scores_a_target_file_as_its_task_set(taskset, coarse_config, tmp_path,
                                                      capsys):
    """The task set's tuples as a CSV of positions and quaternions score the same."""
    from scipy.spatial.transform import Rotation

    from smmdesign.task import read_taskset

    ts = read_taskset(taskset)
    rows = ["tuple,role,x,y,z,qx,qy,qz,qw"]
    for i in range(len(ts)):
        for role in ts.roles:
            frame = ts[role][i]
            values = [*frame[:3, 3], *Rotation.from_matrix(frame[:3, :3]).as_quat()]
            rows.append(",".join([str(i), role, *map(repr, map(float, values))]))
    (tmp_path / "mine.csv").write_text("\n".join(rows) + "\n")
    scores = []
    for path in (taskset, tmp_path / "mine.csv"):
        assert main(["evaluate", "--design", "0.3,0.2,0.5,90,25", "--taskset", str(path),
                     "--config", str(coarse_config), "--json"]) == 0
        scores.append(json.loads(capsys.readouterr().out))
    assert scores[0]["n_targets"] == scores[1]["n_targets"] == 3
    for key in ("success_rate", "md", "m"):  # frames equal to 1e-15: the same SMM samples
        assert scores[1][key] == pytest.approx(scores[0][key], rel=1e-9, abs=1e-12)


def test_evaluate_outside_the_space_warns_and_still_evaluates(taskset, coarse_config, capsys):
    with pytest.warns(UserWarning, match="outside the configured search space"):
        code = main(["evaluate", "--design", "0.9,0.3,0.5,0,0", "--taskset", str(taskset),
                     "--config", str(coarse_config), "--json"])
    assert code == 0 and "success_rate" in json.loads(capsys.readouterr().out)


@pytest.mark.parametrize("design, message", [
    ("0.3,0.2,0.5", "--design must be 5 comma-separated numbers"),
    ("a,b,c,d,e", "--design must be 5 comma-separated numbers"),
    ("0.3,0.2,nan,0,0", "--design must be 5 comma-separated numbers"),
])
def test_bad_design_is_refused(design, message, taskset, capsys):
    assert main(["evaluate", "--design", design, "--taskset", str(taskset)]) == 2
    assert message in capsys.readouterr().err


def test_missing_taskset_and_bad_config(tmp_path, taskset, capsys):
    assert main(["evaluate", "--design", "0.3,0.2,0.5,90,25", "--taskset",
                 str(tmp_path / "none.h5")]) == 2
    assert "does not exist" in capsys.readouterr().err
    bad = tmp_path / "bad.yaml"
    bad.write_text("smm:\n  step_deg: -1\n")
    assert main(["evaluate", "--design", "0.3,0.2,0.5,90,25", "--taskset", str(taskset),
                 "--config", str(bad)]) == 2
    assert "smm.step_deg" in capsys.readouterr().err


def test_inspect_summarizes_artifacts(taskset, tmp_path, capsys):
    assert main(["inspect", str(taskset)]) == 0
    out = capsys.readouterr().out
    assert "kind taskset" in out and "/P: (3, 4, 4)" in out
    missing = tmp_path / "x.h5"
    assert main(["inspect", str(missing)]) == 2


def test_output_into_a_closed_pipe_is_quiet():
    """`smmdesign inspect x.h5 | head -1`: once the reader has gone (BrokenPipeError on
    stdout), no error message and status 0."""
    script = ("import sys, smmdesign.inspection as i, smmdesign.cli as c\n"
              "def gone(path):\n    raise BrokenPipeError(32, 'Broken pipe')\n"
              "i.summarize = gone\nsys.exit(c.main(['inspect', 'x.h5']))\n")
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert proc.returncode == 0 and "error" not in proc.stderr, proc.stderr


def test_console_script_exit_code(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "smmdesign.cli", "inspect",
                           str(tmp_path / "nothing.h5")], capture_output=True, text=True)
    assert proc.returncode == 2 and "does not exist" in proc.stderr


def test_render_writes_a_picture(taskset, coarse_config, tmp_path, capsys):
    import matplotlib.image as mpimg

    small = tmp_path / "small.yaml"
    small.write_text(coarse_config.read_text() + "render:\n  width: 160\n  height: 120\n")
    out = tmp_path / "design.png"
    assert main(["render", "--design", "0.3,0.2,0.5,90,25", "--taskset", str(taskset),
                 "--output", str(out), "--config", str(small)]) == 0
    assert mpimg.imread(out).shape[:2] == (120, 160)


def test_inspect_refuses_broken_json(tmp_path, capsys):
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    assert main(["inspect", str(bad)]) == 2
    assert "not valid JSON" in capsys.readouterr().err


def test_view_writes_one_self_contained_html(taskset, coarse_config, tmp_path, capsys):
    out = tmp_path / "view.html"
    assert main(["view", "--design", "0.3,0.2,0.5,90,25", "--taskset", str(taskset),
                 "--output", str(out), "--config", str(coarse_config)]) == 0
    text = out.read_text()
    assert "wrote" in capsys.readouterr().out
    assert "smmdesign view: design 0.3, 0.2, 0.5, 90, 25" in text  # the title names the design
    assert "<script src=" not in text  # plotly.js embedded
    assert "slider('smm-pair'" in text  # the pair slider, built by the embedded script


# ---- a well-kept command line: help, version, negative designs, several configs ----------------
def test_version_and_help_of_every_command(capsys):
    import smmdesign

    with pytest.raises(SystemExit) as info:
        main(["--version"])
    assert info.value.code == 0 and f"smmdesign {smmdesign.__version__}" in capsys.readouterr().out
    for command in ("evaluate", "inspect", "render", "view", "add-arm"):
        with pytest.raises(SystemExit) as info:
            main([command, "--help"])
        out = capsys.readouterr().out
        assert info.value.code == 0, command
        assert "examples:" in out and f"smmdesign {command} " in out.split("examples:")[1]
        description = out.split("\n\n")[1]  # the paragraph after the usage
        assert len(description.split()) >= 10, (command, description)


@pytest.mark.parametrize("argv, design", [
    (["--design", "-0.05,0.3,0.5,90,25"], "-0.05,0.3,0.5,90,25"),
    (["--design=-0.05,0.3,0.5,90,25"], "-0.05,0.3,0.5,90,25"),
    (["--design", "-.5,-1e-3,0.5,-90,-25"], "-.5,-1e-3,0.5,-90,-25"),
    (["--design", "0.3,-0.2,0.5,90,25"], "0.3,-0.2,0.5,90,25"),
])
def test_negative_numbers_in_design_parse(argv, design):
    from smmdesign.cli import _join_negative_designs, build_parser

    args = build_parser().parse_args(
        _join_negative_designs(["evaluate", *argv, "--taskset", "t.h5", "--json"]))
    assert args.design == design and args.taskset == "t.h5" and args.json


def test_design_option_without_value_is_still_refused(capsys):
    with pytest.raises(SystemExit) as info:
        main(["evaluate", "--design", "--taskset", "t.h5"])
    assert info.value.code == 2 and "expected one argument" in capsys.readouterr().err


def test_negative_design_and_several_configs_evaluate(taskset, coarse_config, tmp_path, capsys):
    """--design -0.05,... (inside the default space) with two config files: the later one
    overrides the earlier one's invalid step, as snakemake merges several --configfile."""
    bad = tmp_path / "bad.yaml"
    bad.write_text("smm:\n  step_deg: -1\n  max_gap_rad: 0.1\n")
    code = main(["evaluate", "--design", "-0.05,0.3,0.5,90,25", "--taskset", str(taskset),
                 "--config", str(bad), str(coarse_config), "--json"])
    captured = capsys.readouterr()
    assert code == 0, captured.err
    assert 0.0 <= json.loads(captured.out)["success_rate"] <= 1.0
    assert "smmdesign: scoring the design on 3 tuples" in captured.err  # progress
    code = main(["evaluate", "--design", "-0.05,0.3,0.5,90,25", "--taskset", str(taskset),
                 "--config", str(coarse_config), "--config", str(bad)])
    err = capsys.readouterr().err
    assert code == 2 and "'smm.step_deg': got -1" in err and str(bad) in err


# ---- output paths checked before the work -------------------------------------------------------
@pytest.fixture
def no_work(monkeypatch):
    """Fail the test if a command starts scoring the design."""
    import smmdesign.cli as cli

    class Worked(BaseException):  # not an Exception: main does not turn it into a message
        pass

    def refuse(args):
        raise Worked("the design was evaluated before the output was checked")

    monkeypatch.setattr(cli, "_evaluated", refuse)


@pytest.mark.parametrize("command", ["render", "view"])
@pytest.mark.parametrize("case, message", [
    ("missing_folder", "does not exist (create it first)"),
    ("directory", "is a directory; expected a file name"),
    ("read_only", "cannot write into folder '/proc'"),
    ("suffix", "unknown file type '.gif'"),
    ("no_suffix", "unknown file type '(no suffix)'"),
])
def test_bad_output_is_refused_before_any_work(command, case, message, taskset, tmp_path,
                                               no_work, capsys):
    suffix = ".png" if command == "render" else ".html"
    output = {"missing_folder": tmp_path / "nowhere" / f"x{suffix}",
              "directory": tmp_path,
              "read_only": Path("/proc") / f"x{suffix}",  # no one may create files in /proc
              "suffix": tmp_path / "x.gif",
              "no_suffix": tmp_path / "x"}[case]
    code = main([command, "--design", "0.3,0.2,0.5,90,25", "--taskset", str(taskset),
                 "--output", str(output)])
    err = capsys.readouterr().err
    assert code == 2 and message in err and len(err.strip().splitlines()) == 1, err
    assert err.startswith(f"smmdesign {command}: error: --output")
    allowed = ".png, .jpg, .jpeg" if command == "render" else ".html, .htm"
    if case in ("suffix", "no_suffix"):
        assert f"expected one of {allowed}" in err


def test_render_writes_jpeg_for_a_jpg_suffix(taskset, coarse_config, tmp_path, capsys):
    from PIL import Image

    small = tmp_path / "small.yaml"
    small.write_text("render:\n  width: 96\n  height: 64\n")
    out = tmp_path / "design.jpg"
    assert main(["render", "--design", "0.3,0.2,0.5,90,25", "--taskset", str(taskset),
                 "--output", str(out), "--config", str(coarse_config), str(small)]) == 0
    assert out.read_bytes()[:3] == b"\xff\xd8\xff"  # JPEG, not PNG bytes
    with Image.open(out) as image:
        assert image.format == "JPEG" and image.size == (96, 64)
    assert not [p for p in tmp_path.iterdir() if p.suffix == ".tmp"]  # no temporary left


@pytest.mark.parametrize("command", ["evaluate", "render", "view"])
def test_missing_or_directory_taskset(command, tmp_path, no_work, capsys):
    output = [] if command == "evaluate" else [
        "--output", str(tmp_path / ("v.html" if command == "view" else "r.png"))]
    for taskset, message in ((tmp_path, "is a directory"), (tmp_path / "x.h5", "does not exist")):
        assert main([command, "--design", "0.3,0.2,0.5,90,25", "--taskset", str(taskset),
                     *output]) == 2
        assert f"--taskset {str(taskset)!r} {message}" in capsys.readouterr().err


# ---- inspect: damaged files and directories ------------------------------------------------------
def _smm_like(path):
    import h5py
    import numpy as np

    with h5py.File(path, "w") as f:
        f.attrs["kind"], f.attrs["complete"] = "smm_cache_test", True
        q = f.create_group("arm0").create_dataset(
            "q", data=np.random.default_rng(0).random((4000, 7)), chunks=(500, 7),
            compression="gzip")
        return q.id.get_chunk_info(3).byte_offset


def test_inspect_refuses_a_damaged_header(taskset, tmp_path, capsys):
    data = bytearray(taskset.read_bytes())
    data[:8] = b"garbage!"
    bad = tmp_path / "bad.h5"
    bad.write_bytes(bytes(data))
    assert main(["inspect", str(bad)]) == 2
    captured = capsys.readouterr()
    assert "is not a readable HDF5 file" in captured.err and captured.out == ""
    assert len(captured.err.strip().splitlines()) == 1


def test_inspect_refuses_an_unreadable_dataset(tmp_path, capsys):
    good = tmp_path / "good.h5"
    offset = _smm_like(good)
    assert main(["inspect", str(good)]) == 0 and "/arm0/q: (4000, 7)" in capsys.readouterr().out
    data = bytearray(good.read_bytes())
    data[offset:offset + 64] = bytes(range(64))  # a compressed chunk of /arm0/q
    bad = tmp_path / "bad.h5"
    bad.write_bytes(bytes(data))
    assert main(["inspect", str(bad)]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""  # no normal summary
    assert "dataset /arm0/q cannot be read" in captured.err


def test_inspect_on_randomly_damaged_files_fails_cleanly(taskset, tmp_path, capsys):
    """Random byte damage in the first 4 KiB (headers, attributes, B-trees) of 150 copies:
    either a summary (exit 0) or a message (exit 2), never an unexpected exception."""
    import numpy as np

    data = taskset.read_bytes()
    rng = np.random.default_rng(7)
    codes = set()
    for case in range(150):
        damaged = bytearray(data)
        offset, n = int(rng.integers(0, min(len(data), 4096))), int(rng.integers(1, 32))
        damaged[offset:offset + n] = rng.integers(0, 256, n, dtype=np.uint8).tobytes()
        path = tmp_path / f"d{case}.h5"
        path.write_bytes(bytes(damaged))
        code = main(["inspect", str(path)])
        err = capsys.readouterr().err
        assert code in (0, 2) and "unexpected" not in err, (case, err)
        codes.add(code)
    assert codes == {0, 2}


def test_inspect_a_directory(tmp_path, capsys):
    assert main(["inspect", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "is a directory" in err and "does not exist" not in err


def test_inspect_broken_csv_and_json_list(tmp_path, capsys):
    csv = tmp_path / "bad.csv"
    csv.write_bytes(b"\xff\xfe\x00garbage")
    json_list = tmp_path / "list.json"
    json_list.write_text("[1, 2]")
    assert main(["inspect", str(csv)]) == 2
    assert "is not a readable CSV table" in capsys.readouterr().err
    assert main(["inspect", str(json_list)]) == 2
    assert "expected an object" in capsys.readouterr().err


# ---- every failure: a one-line message and status 2; progress on stderr --------------------------
def test_unexpected_errors_are_one_line_unless_traceback(monkeypatch, tmp_path, capsys):
    import smmdesign.inspection

    def boom(path):
        raise RuntimeError("kaboom")

    monkeypatch.setattr(smmdesign.inspection, "summarize", boom)
    assert main(["inspect", str(tmp_path / "x.h5")]) == 2
    err = capsys.readouterr().err
    assert err.strip() == ("smmdesign inspect: error: unexpected RuntimeError: kaboom (rerun "
                           "with --traceback to see where)")
    with pytest.raises(RuntimeError, match="kaboom"):
        main(["--traceback", "inspect", str(tmp_path / "x.h5")])


def test_compile_notice_once_and_periodic_lines(monkeypatch, capsys):
    import smmdesign.progress as progress

    monkeypatch.setattr(progress, "kernels_cached", lambda: False)
    monkeypatch.setattr(progress, "_compile_notice_given", False)
    with progress.working("first", every=0.01):
        err = ""
        while "first... " not in err:  # until the first periodic line (no time limit asserted)
            err += capsys.readouterr().err
    with progress.working("second"):
        pass
    err += capsys.readouterr().err
    assert err.count("compiling kernels (first run only, ~1-2 min)...") == 1
    assert "smmdesign: first...\n" in err and "smmdesign: second...\n" in err
    assert re.search(r"smmdesign: first\.\.\. \d+ s", err)
