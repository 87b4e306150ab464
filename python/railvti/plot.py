"""Plots with matplotlib: time histories of a run and sweep plots, in display units (kN, mm,
km/h), written as PNG and SVG.

Every function returns the matplotlib Figure; each drawn line carries the name of the series
it shows as its `gid` (also in the SVG), so what is drawn can be read back and checked.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from matplotlib import rcParams
from matplotlib.figure import Figure

from .model import NO_UNIT, SECOND, Unit, column_unit

# Reproducible SVG files: fixed ids, no date.
rcParams["svg.hashsalt"] = "railvti"
rcParams["svg.fonttype"] = "none"

# Units by variable name, for CSV files read without their FMU (the FMUs declare the same).
_FALLBACK_UNITS = [
    ("Force", Unit("N", "kN", 1e-3)),
    ("staticLoad", Unit("N", "kN", 1e-3)),
    ("Displacement", Unit("m", "mm", 1e3)),
    ("displacement", Unit("m", "mm", 1e3)),
    ("Depth", Unit("m", "mm", 1e3)),
    ("depth", Unit("m", "mm", 1e3)),
    ("length", Unit("m", "mm", 1e3)),
    ("pitch", Unit("rad", "rad")),
    ("position", Unit("m", "m")),
    ("speed", Unit("m/s", "km/h", 3.6)),
    ("Mass", Unit("kg", "kg")),
    ("wheelLoad", Unit("N", "kN", 1e-3)),
    ("maxStep", Unit("s", "µs", 1e6)),
]


def unit_of(name: str, units: dict | None = None) -> Unit:
    """The display unit of a variable or result column: the FMU's when known, else by name."""
    if units:
        found = column_unit(name, units)
        if found is not NO_UNIT:
            return found
    if name == "time" or name.startswith("time_of_"):
        return SECOND
    variable = name.split(":", 1)[1] if ":" in name else name
    for key, unit in _FALLBACK_UNITS:
        if key in variable:
            return unit
    return NO_UNIT


def axis_label(what: str, unit: Unit) -> str:
    return f"{what} ({unit.display})" if unit.display else what


def save(figure: Figure, out: str | Path) -> list:
    """Writes `out` as .png and .svg (whatever suffix `out` has); returns both paths."""
    out = Path(out)
    stem = out.with_suffix("") if out.suffix.lower() in (".png", ".svg") else out
    stem.parent.mkdir(parents=True, exist_ok=True)
    png, svg = stem.with_suffix(".png"), stem.with_suffix(".svg")
    figure.savefig(png, dpi=120, metadata={"Software": None})
    figure.savefig(svg, metadata={"Date": None, "Creator": None})
    return [png, svg]


def read_csv(path: str | Path) -> dict:
    """A time-history CSV (a header row of names, then numbers): name -> array.
    Reads the main job's out/S1.csv and fmpy's `write_csv` files."""
    import pyarrow.csv as pa_csv

    table = pa_csv.read_csv(path)
    return {name: np.asarray(table.column(name).to_numpy(zero_copy_only=False), dtype=float)
            for name in table.column_names}


def _group_by_unit(names, units):
    groups: dict = {}
    for name in names:
        unit = unit_of(name, units)
        groups.setdefault((unit.unit, unit.display), []).append(name)
    return list(groups.values())


def _quantity(names):
    """A y-axis title for names of one unit: 'contact force', 'displacement' …"""
    words = {n.split(".")[-1] for n in names}
    for ending in ("Force", "Displacement", "displacement"):
        if all(w.endswith(ending) for w in words) and len(words) > 1:
            return ending.lower()
    if len(words) == 1:
        word = words.pop()
        return "".join(" " + c.lower() if c.isupper() else c for c in word).strip()
    return "value"


def history(data: dict, names: list, units: dict | None = None, title: str | None = None,
            time_range: tuple | None = None) -> Figure:
    """Time histories of `names` from `data` (name -> array, with "time"), one panel per unit."""
    if "time" not in data:
        raise ValueError("the data have no 'time' column")
    missing = [n for n in names if n not in data]
    if missing:
        raise ValueError(f"no column {missing[0]!r} (columns: {', '.join(sorted(data))})")
    groups = _group_by_unit(names, units)
    figure = Figure(figsize=(8, 2.6 * len(groups) + 0.8), layout="constrained")
    axes = figure.subplots(len(groups), 1, sharex=True, squeeze=False)[:, 0]
    time = data["time"]
    keep = np.ones(time.shape, dtype=bool)
    if time_range is not None:
        keep = (time >= time_range[0]) & (time <= time_range[1])
    for ax, group in zip(axes, groups):
        unit = unit_of(group[0], units)
        for name in group:
            (line,) = ax.plot(time[keep], unit.to_display(data[name][keep]), label=name,
                              linewidth=1.0)
            line.set_gid(name)
        ax.set_ylabel(axis_label(_quantity(group), unit))
        ax.grid(True, linewidth=0.4, alpha=0.6)
        ax.legend(fontsize="small", loc="best")
    axes[-1].set_xlabel(axis_label("time", SECOND))
    if title:
        figure.suptitle(title)
    return figure


def _matches(value, wanted) -> bool:
    if isinstance(value, (int, float)) and isinstance(wanted, (int, float)):
        return math.isclose(float(value), float(wanted), rel_tol=1e-9, abs_tol=1e-15)
    return str(value) == str(wanted)


def sweep_lines(rows: list, x: str, y: str, by: str | None = None, where: dict | None = None):
    """The series of a sweep plot: [(by value or None, xs, ys)], x sorted, only rows with
    status ok that match `where` (name -> value). Raises ValueError when the remaining rows
    still differ in another input (the plot would mix cases)."""
    where = where or {}
    if not rows:
        raise ValueError("the table is empty")
    for name in [x, y] + ([by] if by else []) + list(where):
        if name not in rows[0]:
            raise ValueError(f"no column {name!r} (columns: {', '.join(rows[0])})")
    selected = [r for r in rows if r.get("status", "ok") == "ok"
                and all(_matches(r[k], v) for k, v in where.items())]
    if not selected:
        raise ValueError("no finished case matches")
    skip = {"case", "case_id", "status", "error", "elapsed_s", "vehicle.carBodyMass",
            x, y, by, *where}
    inputs = [c for c in rows[0] if c not in skip and not c.startswith(("peak:", "min:",
                                                                          "time_of_"))]
    varying = [c for c in inputs if len({repr(r[c]) for r in selected}) > 1]
    if varying:
        raise ValueError(f"{', '.join(varying)} also vary: fix them with --where NAME=VALUE")
    groups: dict = {}
    for row in selected:
        groups.setdefault(row[by] if by else None, []).append((row[x], row[y]))
    series = []
    for key in sorted(groups, key=lambda k: (k is None, k)):
        pairs = sorted(groups[key])
        series.append((key, np.array([p[0] for p in pairs], dtype=float),
                       np.array([p[1] for p in pairs], dtype=float)))
    return series


def _format_value(value, unit: Unit) -> str:
    if isinstance(value, (int, float)):
        shown = unit.to_display(float(value))
        return f"{shown:.4g} {unit.display}".strip()
    return str(value)


def sweep(rows: list, x: str, y: str, by: str | None = None, where: dict | None = None,
          units: dict | None = None, title: str | None = None) -> Figure:
    """A result column against one grid variable, one line per value of another."""
    series = sweep_lines(rows, x, y, by, where)
    x_unit, y_unit = unit_of(x, units), unit_of(y, units)
    by_unit = unit_of(by, units) if by else NO_UNIT
    figure = Figure(figsize=(7, 4.5), layout="constrained")
    ax = figure.subplots()
    for key, xs, ys in series:
        label = f"{by} = {_format_value(key, by_unit)}" if by else y
        (line,) = ax.plot(x_unit.to_display(xs), y_unit.to_display(ys), marker="o",
                          markersize=3.5, linewidth=1.2, label=label)
        line.set_gid(f"{y} | {by} = {key!r}" if by else y)
    ax.set_xlabel(axis_label(x, x_unit))
    ax.set_ylabel(axis_label(y, y_unit))
    ax.grid(True, linewidth=0.4, alpha=0.6)
    if by or len(series) > 1:
        ax.legend(fontsize="small")
    if where:
        subtitle = ", ".join(f"{k} = {_format_value(v, unit_of(k, units))}"
                             for k, v in where.items())
        title = f"{title} ({subtitle})" if title else subtitle
    if title:
        ax.set_title(title, fontsize="medium")
    return figure


def wild(rows: list, alarms: dict, train, title: str | None = None) -> Figure:
    """A detector's readings along the train (`railvti wild`): every wheel's peak reading
    (and its mean, dashed) against its distance behind the front wheel, one line per pass,
    with the alarm levels as horizontal lines."""
    kn = Unit("N", "kN", 1e-3)
    front = max(train.positions)
    behind = np.array([front - x for x in train.positions])
    figure = Figure(figsize=(9, 4.5), layout="constrained")
    ax = figure.subplots()
    passes: dict = {}
    for row in rows:
        passes.setdefault(row["pass"], []).append(row)
    for number, wheels in sorted(passes.items()):
        wheels = sorted(wheels, key=lambda r: r["wheel"])
        xs = behind[[r["wheel"] - 1 for r in wheels]]
        label = f"pass {number}: {wheels[0]['speed_kmh']:g} km/h"
        (line,) = ax.plot(xs, kn.to_display(np.array([r["peak"] for r in wheels])),
                          marker="o", markersize=4, linewidth=1.0, label=f"{label}, peak")
        line.set_gid(f"pass {number} peak")
        (mean,) = ax.plot(xs, kn.to_display(np.array([r["mean"] for r in wheels])),
                          linestyle="--", linewidth=0.8, color=line.get_color(),
                          label=f"{label}, mean")
        mean.set_gid(f"pass {number} mean")
    for name, level in alarms.items():
        ax.axhline(level * kn.factor, color="tab:red", linewidth=0.7, linestyle=":")
        ax.annotate(name, (ax.get_xlim()[1], level * kn.factor), fontsize="x-small",
                    ha="right", va="bottom", color="tab:red")
    ax.set_xlabel("distance behind the front wheel (m)")
    ax.set_ylabel(axis_label("detector reading", kn))
    ax.grid(True, linewidth=0.4, alpha=0.6)
    ax.legend(fontsize="small", loc="upper left")
    ax.set_title(title or "Wheel impact load detector: reading of every wheel",
                 fontsize="medium")
    return figure
