"""`results/evaluation/table.md`: the paper's Table 1 from the metrics table and the designs."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import pandas as pd

from smmdesign.artifacts import atomic_path
from smmdesign.design import Parameterization


def summarize(metrics: pd.DataFrame) -> pd.DataFrame:
    """Per method: MD and SR on train, and mean/std over the held-out sets.

    Returns:
        Index method (in the metrics' order); columns md_train, sr_train, m_train, md_heldout,
        sr_heldout, m_heldout, md_heldout_std, sr_heldout_std, n_heldout (SR as fractions).
    """
    rows = {}
    for method, group in metrics.groupby("method", sort=False):
        train = group[group["split"] == "train"]
        held = group[group["split"] == "heldout"]
        row = {
            "md_train": float(train["md"].mean()) if len(train) else float("nan"),
            "sr_train": float(train["success_rate"].mean()) if len(train) else float("nan"),
            "m_train": float(train["m"].mean()) if len(train) else float("nan"),
            "md_heldout": float(held["md"].mean()) if len(held) else float("nan"),
            "sr_heldout": float(held["success_rate"].mean()) if len(held) else float("nan"),
            "m_heldout": float(held["m"].mean()) if len(held) else float("nan"),
            "md_heldout_std": float(held["md"].std(ddof=1)) if len(held) > 1 else float("nan"),
            "sr_heldout_std": (float(held["success_rate"].std(ddof=1)) if len(held) > 1
                               else float("nan")),
            "n_heldout": int(len(held)),
            "sr_arm_train": _mean(train, "success_rate_per_arm"),
            "sr_arm_heldout": _mean(held, "success_rate_per_arm"),
        }
        rows[method] = row
    return pd.DataFrame.from_dict(rows, orient="index")


def _mean(rows: pd.DataFrame, column: str) -> float:
    if column not in rows.columns or not len(rows):
        return float("nan")
    return float(rows[column].mean())


def _num(value: float, fmt: str) -> str:
    return "–" if pd.isna(value) else format(value, fmt)


def _rho_text(rho: Mapping[str, float], fields: Sequence[str]) -> str:
    return "(" + ", ".join(f"{float(rho[k]):g}" for k in fields) + ")"


def _units_text(fields: Sequence[str], units: Sequence[str]) -> str:
    lengths = [f for f, u in zip(fields, units, strict=True) if u != "deg"]
    angles = [f.removesuffix("_deg") for f, u in zip(fields, units, strict=True) if u == "deg"]
    parts = [f"{', '.join(lengths)} [m]" if lengths else "",
             f"{' and '.join(angles)} [deg]" if angles else ""]
    return ", ".join(p for p in parts if p)


def paper_table(metrics: pd.DataFrame, designs: Mapping[str, Mapping[str, float]],
                parameterization: Parameterization) -> str:
    """Markdown in the layout of the paper's Table 1.

    Args:
        metrics: The metrics table (METRIC_COLUMNS).
        designs: method -> rho mapping {field: value}.
        parameterization: The designs' parameterization: its field names (in order) head
            the ρ* column and its units are stated below the table.

    Returns:
        A Markdown table: method, rho*, (MD, SR) on the training set, (MD*, SR*) averaged over
        the held-out sets (SR in percent), plus the held-out standard deviations.
    """
    fields, units = parameterization.fields, parameterization.units
    summary = summarize(metrics)
    n_held = int(summary["n_heldout"].max()) if len(summary) else 0
    names = ", ".join(f.removesuffix("_deg") for f in fields)
    lines = [
        f"| Method | Optimal solution ρ* ({names}) | (MD, SR) | (MD*, SR*) "
        "| std (MD*, SR*) | generalization gap (MD, SR) | SR, SR* per arm |",
        "|---|---|---|---|---|---|---|",
    ]
    for method, row in summary.iterrows():
        rho = _rho_text(designs[method], fields) if method in designs else "–"
        lines.append(
            f"| {method} | {rho} | ({_num(row.md_train, '.4f')}, "
            f"{_num(100 * row.sr_train, '.1f')}) | ({_num(row.md_heldout, '.4f')}, "
            f"{_num(100 * row.sr_heldout, '.1f')}) | ({_num(row.md_heldout_std, '.4f')}, "
            f"{_num(100 * row.sr_heldout_std, '.1f')}) | "
            f"({_num(row.md_train - row.md_heldout, '+.4f')}, "
            f"{_num(100 * (row.sr_train - row.sr_heldout), '+.1f')}) | "
            f"({_num(100 * row.sr_arm_train, '.1f')}, {_num(100 * row.sr_arm_heldout, '.1f')}) |")
    lines += [
        "",
        "MD: mean over target pairs of min(MD_P, MD_C), the manipulability density of the two "
        "arms' feasible self-motion sets (with the arm–arm check: over the compatible pairs "
        "of configurations); SR: success rate [%] (both targets of a pair "
        f"reachable). Starred: mean over the {n_held} held-out task sets. Generalization gap: "
        "train − held-out mean. SR per arm: the success rate without the arm–arm check (each "
        f"arm alone reaches its target, with its tool). ρ*: {_units_text(fields, units)}.",
    ]
    return "\n".join(lines) + "\n"


def write_table(path: str | Path, text: str) -> None:
    """Write the Markdown table atomically."""
    with atomic_path(path) as tmp:
        tmp.write_text(text)
