"""The report's figures, each in the layout of the paper's figure, drawn from the runs."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from ..fmu import Run
from ..plot import rcParams  # noqa: F401 - reproducible SVG settings
from .numbers import MODEL_MD_CONVERGED, Numbers, Peaks
from .runs import LOADS, no_flat

KN, MM = 1e-3, 1e3
LOAD_TITLES = {"S1": "W = 102 kN (S1)", "S2": "W = 82 kN (S2)", "S3": "W = 63 kN (S3)"}


def _panel(ax, run: Run, name, scale, label=None, **style):
    (line,) = ax.plot(run.times, run.column(name) * scale, linewidth=0.9, label=label or name,
                      **style)
    line.set_gid(name)
    ax.grid(True, linewidth=0.4, alpha=0.6)
    return line


def _figure(rows, cols, width=10.0, height=3.0):
    figure = Figure(figsize=(width, height * rows + 0.6), layout="constrained")
    return figure, figure.subplots(rows, cols, squeeze=False)


def _s4_figures(s4: Run, W: float) -> dict:
    out = {}
    fig, ax = _figure(1, 1, 8, 3.4)
    _panel(ax[0, 0], s4, "wheel[1].contactForce", KN, "front wheel (flat), ours")
    ax[0, 0].axhline(245, color="k", linestyle="--", linewidth=0.8,
                     label="paper, peak (Zhai et al.'s parameters): ≈ 245 kN")
    ax[0, 0].set(xlabel="time (s)", ylabel="contact force (kN)",
                 title="Fig. 2: 27 km/h, flat 1 mm × 52.8 mm on the leading wheel (S4)")
    ax[0, 0].legend(fontsize="small")
    out["fig2"] = fig

    fig, ax = _figure(2, 1, 8, 2.8)
    for row, (name, what) in enumerate((("wheel[1].contactForce", "(a) front wheel, flat"),
                                        ("wheel[2].contactForce", "(b) rear wheel, no flat"))):
        _panel(ax[row, 0], s4, name, KN, "ours")
        ax[row, 0].axhline(W * KN, color="grey", linewidth=0.6, label="static load")
        ax[row, 0].set(ylabel="contact force (kN)", title=f"Fig. 3{what}")
        ax[row, 0].legend(fontsize="small", loc="upper right")
    ax[1, 0].axhline(166.4, color="k", linestyle="--", linewidth=0.8, label="paper peak 166.4 kN")
    ax[1, 0].legend(fontsize="small", loc="upper right")
    ax[1, 0].set_xlabel("time (s)")
    out["fig3"] = fig
    return out


def _load_figures(runs: dict[str, Run]) -> dict:
    out = {}
    fig, ax = _figure(2, 3, 12, 2.6)
    for col, name in enumerate(LOADS):
        _panel(ax[0, col], runs[name], "wheel[2].contactForce", KN)
        _panel(ax[1, col], runs[name], "wheel[2].bearingForce", KN)
        ax[0, col].set(title=f"({'abc'[col]}) {LOAD_TITLES[name]}")
        ax[1, col].set(xlabel="time (s)")
    ax[0, 0].set_ylabel("rear contact force (kN)")
    ax[1, 0].set_ylabel("rear bearing force (kN)")
    fig.suptitle("Fig. 4: rear-wheel flat 0.4 mm × 52 mm at 70 km/h: contact and bearing forces")
    out["fig4"] = fig

    for number, output, what in ((5, "monitor.padForce", "rail pad force"),
                                 (6, "monitor.ballastForce", "ballast force")):
        fig, ax = _figure(1, 3, 12, 2.8)
        for col, name in enumerate(LOADS):
            _panel(ax[0, col], runs[name], output, KN, "flat")
            _panel(ax[0, col], runs[no_flat(name)], output, KN, "perfect wheels",
                   color="grey", linestyle=":")
            ax[0, col].set(title=f"({'abc'[col]}) {LOAD_TITLES[name]}", xlabel="time (s)")
        ax[0, 0].set_ylabel(f"{what} at sleeper 22 (kN)")
        ax[0, 0].legend(fontsize="small")
        fig.suptitle(f"Fig. {number}: {what} at sleeper 22")
        out[f"fig{number}"] = fig
    return out


def _s1_figures(s1: Run) -> dict:
    out = {}
    for number, wheel, what in ((7, 1, "front"), (8, 2, "rear")):
        fig, ax = _figure(1, 1, 8, 3.4)
        _panel(ax[0, 0], s1, f"wheel[{wheel}].displacement", MM, f"{what} wheel centre")
        _panel(ax[0, 0], s1, f"wheel[{wheel}].railDisplacement", MM,
               f"rail under the {what} wheel")
        ax[0, 0].set(xlabel="time (s)", ylabel="displacement (mm, downward)",
                     title=f"Fig. {number}: {what} wheel and rail at the contact (S1)")
        ax[0, 0].legend(fontsize="small")
        out[f"fig{number}"] = fig

    fig, ax = _figure(1, 1, 8, 3.4)
    for layer in ("rail", "sleeper", "ballast"):
        _panel(ax[0, 0], s1, f"monitor.{layer}Displacement", MM, layer)
    ax[0, 0].set(xlabel="time (s)", ylabel="displacement (mm, downward)",
                 title="Fig. 9: rail, sleeper and ballast at sleeper 22 (S1)")
    ax[0, 0].legend(fontsize="small")
    out["fig9"] = fig

    fig, ax = _figure(2, 1, 8, 2.6)
    _panel(ax[0, 0], s1, "bogie.displacement", MM, "bogie bounce")
    ax[0, 0].set(ylabel="bogie displacement (mm)", title="Fig. 10: bogie (S1)")
    _panel(ax[1, 0], s1, "bogie.pitch", 1e6, "bogie pitch")
    ax[1, 0].set(xlabel="time (s)", ylabel="pitch (µrad)")
    out["fig10"] = fig
    return out


def _convergence_figure(steps: dict[str, Peaks], modes: dict[str, Peaks]) -> Figure:
    fig, ax = _figure(1, 2, 11, 3.6)
    step_values = [float(h) for h in steps]
    for name, style in (("s4_peak_p1", "o-"), ("s4_peak_p2", "s-"),
                        ("s1_rear_peak_first", "^-")):
        values = np.array([getattr(peaks, name) for peaks in steps.values()])
        ax[0, 0].plot(np.array(step_values) * 1e6, 100 * (values / values[-1] - 1), style,
                      label=Peaks.key_of(name))
    ax[0, 0].set(xscale="log", xlabel="step h (µs), K = N = 100",
                 ylabel="difference from the finest step (%)",
                 title="step size (RK4, outputs at every step)")
    ax[0, 0].legend(fontsize="small")
    ks = [int(k) for k in modes]
    for name, style in (("s4_peak_p1", "o-"), ("s4_peak_p2", "s-"),
                        ("s1_rear_peak_first", "^-"), ("rail_under_front_wheel", "d-")):
        values = np.array([getattr(peaks, name) for peaks in modes.values()])
        converged = getattr(MODEL_MD_CONVERGED, name)
        ax[0, 1].plot(np.array(ks) / 100, 100 * (values / converged - 1), style,
                      label=Peaks.key_of(name))
    ax[0, 1].axhline(0, color="k", linewidth=0.6)
    ax[0, 1].set_xscale("log")
    ax[0, 1].set_xticks([1, 1.5, 2, 4, 8], ["1", "1.5", "2", "4", "8"])
    ax[0, 1].set_xticks([], minor=True)
    ax[0, 1].set(xlabel="rail modes per sleeper K/N (N = 100)",
                 ylabel="difference from MODEL.md's converged value (%)",
                 title="mode count (K ≤ 189 at 78 µs, smaller steps beyond)")
    ax[0, 1].legend(fontsize="small")
    return fig


def figures(runs: dict[str, Run], numbers: Numbers) -> dict[str, Figure]:
    """name -> Figure, each in the layout of the paper's figure."""
    out = {**_s4_figures(runs["S4"], numbers.static_wheel_load), **_load_figures(runs),
           **_s1_figures(runs["S1"])}
    if numbers.steps is not None:
        out["convergence"] = _convergence_figure(numbers.steps, numbers.modes)
    return out
