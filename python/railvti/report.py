"""`railvti report`: the source paper's figures re-run with our FMUs, as docs/validation.md.

Every number of PAPER.md is set beside ours with the difference and what explains it. The model
is MODEL.md's and is never tuned to the paper: where the two differ, the report says why (a
parameter the paper does not give, a different definition, a figure that cannot follow from
Table 1, the paper's K = N mode truncation), with MODEL.md's independently computed check values
as the third opinion. The convergence in the step size and in the mode count closes it.

All runs go through VehicleTrack.fmu with fmpy, at the paper's 78 µs unless said otherwise.
`compute()` gives every number (also written to docs/validation/numbers.json); `render()` turns
them into the Markdown, so a fresh computation can be checked against the committed report.
"""

from __future__ import annotations

import json
import math
import shutil
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from .fmu import LoadedFmu, capture_fmu_log
from .model import (
    INITIAL_POSITION,
    PAPER_STEP,
    SCENARIOS,
    SLEEPER_SPACING,
    WHEELBASE,
    static_wheel_load,
)
from .plot import rcParams  # noqa: F401 - reproducible SVG settings

SLEEPER_22 = 22 * SLEEPER_SPACING  # m
OUTPUTS = [
    "wheel[1].contactForce", "wheel[2].contactForce", "wheel[1].bearingForce",
    "wheel[2].bearingForce", "wheel[1].displacement", "wheel[2].displacement",
    "wheel[1].railDisplacement", "wheel[2].railDisplacement", "wheel[1].flatDepth",
    "wheel[2].flatDepth", "wheel[1].position", "wheel[2].position", "bogie.displacement",
    "bogie.pitch", "monitor.padForce", "monitor.ballastForce", "monitor.railDisplacement",
    "monitor.sleeperDisplacement", "monitor.ballastDisplacement",
]
PEAKS = ["wheel[1].contactForce", "wheel[2].contactForce", "wheel[1].displacement",
         "wheel[1].railDisplacement", "wheel[1].flatDepth", "wheel[2].flatDepth"]
LOADS = {"S1": 102.5145e3, "S2": 82e3, "S3": 63e3}  # N, the paper's "102, 82, 63 kN"

# MODEL.md's check values (computed independently of this code).
MODEL_MD = {
    "K=N": {"S4 peak P1": 221.6e3, "S4 min P1": 18.3e3, "S4 peak P2": 127.1e3,
            "rail under front wheel": 1.10642e-3, "front wheel centre": 1.21798e-3},
    "K=800": {"S4 peak P1": 219.97e3, "S4 min P1": 18.57e3, "S4 peak P2": 127.28e3,
              "S1 rear peak, 1st passage": 182.96e3, "S1 rear peak, 2nd passage": 181.19e3,
              "rail under front wheel": 1.12353e-3, "front wheel centre": 1.23509e-3},
}

# The step and mode-count studies. Rail mode k is stable with RK4 for ω_k·h ≤ 2.5 (the FMU
# refuses more): 189 modes at 78 µs, about 1.9 per sleeper bay.
STEPS = [156e-6, 78e-6, 39e-6, 19.5e-6, 9.75e-6]
MODES = [(100, 78e-6), (125, 78e-6), (150, 78e-6), (189, 78e-6), (200, 39e-6),
         (400, 15.6e-6), (800, 3.9e-6)]


# ---------------------------------------------------------------------------------------------
# Runs.

_LOADED: dict = {}


def _start_worker():
    capture_fmu_log(True)


def _loaded(fmu: str) -> LoadedFmu:
    if fmu not in _LOADED:
        _LOADED[fmu] = LoadedFmu.from_path(fmu)
    return _LOADED[fmu]


def _run(job):
    fmu, start, stop, step, outputs = job
    run = _loaded(fmu).run(start, stop, step, outputs)
    return {"time": run.times, **{n: run.column(n) for n in outputs}}


def _jobs(fmu: str, quick: bool = False) -> dict:
    """name -> (fmu, start, stop, step, outputs): every run of the report."""
    jobs = {}
    s4 = SCENARIOS["S4"]
    jobs["S4"] = (fmu, s4.start, s4.stop_time, PAPER_STEP, OUTPUTS)
    for name in ("S1", "S2", "S3"):
        sc = SCENARIOS[name]
        jobs[name] = (fmu, sc.start, sc.stop_time, PAPER_STEP, OUTPUTS)
        jobs[f"{name} no flat"] = (fmu, {**sc.start, "wheel[2].flat[1].depth": 0.0},
                                   sc.stop_time, PAPER_STEP, OUTPUTS)
    if quick:
        return jobs
    s1 = SCENARIOS["S1"]
    for h in STEPS:
        for name, sc in (("S4", s4), ("S1", s1)):
            jobs[f"{name} h={h:.3e}"] = (fmu, {**sc.start, "solver.maxStep": h}, sc.stop_time,
                                         h, PEAKS)
    for k, h in MODES:
        for name, sc in (("S4", s4), ("S1", s1)):
            jobs[f"{name} K={k}"] = (fmu, {**sc.start, "solver.maxStep": h,
                                           "track.modeCount": k}, sc.stop_time, h, PEAKS)
    return jobs


def run_all(fmu: str | Path, quick: bool = False, processes: int = 2) -> dict:
    jobs = _jobs(str(fmu), quick)
    names = list(jobs)
    # The longest runs first, so that the pool's last job is a short one.
    names.sort(key=lambda n: -jobs[n][2] / jobs[n][3])
    if processes > 1:
        with ProcessPoolExecutor(processes, initializer=_start_worker) as pool:
            results = dict(zip(names, pool.map(_run, [jobs[n] for n in names])))
    else:
        results = {n: _run(jobs[n]) for n in names}
    return results


# ---------------------------------------------------------------------------------------------
# Measures on time histories.


def window(d, t0, t1):
    keep = (d["time"] >= t0) & (d["time"] <= t1)
    return {k: v[keep] for k, v in d.items()}


def dominant_frequency(time, values, t0, t1, fmin=20.0, fmax=1000.0):
    """Frequency (Hz) of the largest spectral peak of `values` on [t0, t1] (mean removed,
    Hann window, zero-padded 16×, searched between fmin and fmax)."""
    keep = (time >= t0) & (time <= t1)
    y = values[keep] - values[keep].mean()
    h = float(np.median(np.diff(time[keep])))
    n = 16 * len(y)
    spectrum = np.abs(np.fft.rfft(y * np.hanning(len(y)), n))
    freq = np.fft.rfftfreq(n, h)
    band = (freq >= fmin) & (freq <= fmax)
    return float(freq[band][np.argmax(spectrum[band])])


def first_time(d, condition):
    index = np.flatnonzero(condition)
    return float(d["time"][index[0]]) if index.size else math.nan


def passages(time, depth):
    """(start, end) times of each stretch where a flat is at the contact (depth > 0)."""
    on = depth > 0
    edges = np.flatnonzero(np.diff(on.astype(int)))
    starts = [time[i + 1] for i in edges if not on[i]]
    ends = [time[i + 1] for i in edges if on[i]]
    if on[0]:
        starts.insert(0, time[0])
    return [(float(a), float(b)) for a, b in zip(starts, ends)]


def crossing_time(d, position_name, x):
    return first_time(d, d[position_name] >= x)


def settling_time(time, values, reference, tolerance, after):
    """Time after `after` until |values − reference| stays within tolerance."""
    outside = np.flatnonzero((time >= after) & (np.abs(values - reference) > tolerance))
    return float(time[outside[-1]] - after) if outside.size else 0.0


# ---------------------------------------------------------------------------------------------
# The numbers.


def compute(runs: dict) -> dict:
    """Every number of the report from the runs of `run_all`."""
    n: dict = {}
    W = static_wheel_load()
    n["static wheel load"] = W

    # Figs. 2 and 3: S4.
    s4 = runs["S4"]
    (impact, impact_end), = passages(s4["time"], s4["wheel[1].flatDepth"])
    p1, p2 = s4["wheel[1].contactForce"], s4["wheel[2].contactForce"]
    i1 = int(np.argmax(p1))
    n["S4"] = {
        "peak P1": float(p1[i1]), "time of peak P1": float(s4["time"][i1]),
        "min P1": float(p1.min()), "peak P2": float(p2.max()),
        "time of peak P2": float(s4["time"][int(np.argmax(p2))]),
        "ratio P1": float(p1[i1] / W), "ratio P2": float(p2.max() / W),
        "flat at contact from": impact, "flat at contact until": impact_end,
        "flat contact duration": impact_end - impact,
        # The first peak's width: how long P1 stays above the static load around its peak.
        "P1 above static": _width_above(s4["time"], p1, W, i1),
        "P1 period, first 0.02 s": 1.0 / dominant_frequency(s4["time"], p1, impact,
                                                            impact + 0.02),
        "P1 period, after 0.05 s": 1.0 / dominant_frequency(s4["time"], p1, impact + 0.05,
                                                            s4["time"][-1], fmin=10.0),
        "P2 frequency, first 0.04 s": dominant_frequency(s4["time"], p2, impact,
                                                         impact + 0.04),
        "P2 frequency, after 0.04 s": dominant_frequency(s4["time"], p2, impact + 0.04,
                                                         s4["time"][-1], fmin=10.0),
        "P2 settling (2 % of W)": settling_time(s4["time"], p2, W, 0.02 * W, impact),
        # Fig. 3b's "smaller peak before the sharp drop": the rear force's largest value
        # between the front impact and its own first minimum.
        **_peak_before_drop(s4["time"], p2, impact),
        "peak front bearing force": float(s4["wheel[1].bearingForce"].max()),
        "peak front wheel displacement": float(s4["wheel[1].displacement"].max()),
    }

    # Figs. 4–6: S1–S3, the rear flat over sleeper 22.
    for name, load in LOADS.items():
        d, base = runs[name], runs[f"{name} no flat"]
        Wn = static_wheel_load(SCENARIOS[name].start.get("vehicle.carBodyMass", 19400.0))
        hits = passages(d["time"], d["wheel[2].flatDepth"])
        last_hit = hits[-1][0]
        after = last_hit + 0.06
        increment = {k: d[k] - base[k] for k in ("wheel[2].bearingForce", "monitor.padForce",
                                                  "monitor.ballastForce")}
        n[name] = {
            "nominal load": load, "static wheel load": Wn,
            "peak P2": float(d["wheel[2].contactForce"].max()),
            "ratio P2": float(d["wheel[2].contactForce"].max() / Wn),
            "static bearing": float(d["wheel[2].bearingForce"][0]),
            "peak bearing": float(d["wheel[2].bearingForce"].max()),
            "ratio bearing": float(d["wheel[2].bearingForce"].max()
                                   / d["wheel[2].bearingForce"][0]),
            # "static" pad and ballast forces at sleeper 22: their largest value while the
            # same vehicle with perfect wheels passes (both wheels roll over the sleeper).
            "static pad": float(base["monitor.padForce"].max()),
            "peak pad": float(d["monitor.padForce"].max()),
            "ratio pad": float(d["monitor.padForce"].max() / base["monitor.padForce"].max()),
            "static ballast": float(base["monitor.ballastForce"].max()),
            "peak ballast": float(d["monitor.ballastForce"].max()),
            "ratio ballast": float(d["monitor.ballastForce"].max()
                                   / base["monitor.ballastForce"].max()),
            "flat passages": [h[0] for h in hits],
            "bearing frequency": dominant_frequency(d["time"],
                                                    increment["wheel[2].bearingForce"],
                                                    last_hit, after),
            "pad frequency": dominant_frequency(d["time"], increment["monitor.padForce"],
                                                last_hit, after),
            "ballast frequency": dominant_frequency(d["time"], increment["monitor.ballastForce"],
                                                    last_hit, after),
        }

    # Figs. 7–10: S1 displacements.
    d, base = runs["S1"], runs["S1 no flat"]
    t_front = crossing_time(d, "wheel[1].position", SLEEPER_22)
    t_rear = crossing_time(d, "wheel[2].position", SLEEPER_22)
    t_mid = 0.5 * (t_front + t_rear)
    hits = passages(d["time"], d["wheel[2].flatDepth"])
    first_hit, first_end = hits[0]
    t = d["time"]
    front, rear = t < t_mid, t >= t_mid
    s1 = {"front wheel over sleeper 22": t_front, "rear wheel over sleeper 22": t_rear}
    for layer in ("rail", "sleeper", "ballast"):
        values = d[f"monitor.{layer}Displacement"]
        s1[f"peak {layer}, front wheel"] = float(values[front].max())
        s1[f"peak {layer}, rear wheel"] = float(values[rear].max())
        s1[f"largest upward {layer}"] = float(-values.min())
    rail_rear = d["wheel[2].railDisplacement"]
    during = (t >= first_hit) & (t <= first_end)
    s1["rail under rear wheel, static"] = float(rail_rear[0])
    s1["rail under rear wheel, least during the flat"] = float(rail_rear[during].min())
    s1["rail under rear wheel, peak after the flat"] = float(
        rail_rear[(t > first_end) & (t < first_end + 0.02)].max())
    s1["wheel-rail frequency after impact"] = dominant_frequency(
        t, d["wheel[2].displacement"] - base["wheel[2].displacement"], first_end + 0.005,
        first_end + 0.105, fmin=10.0)
    s1["static bogie"] = float(d["bogie.displacement"][0])
    s1["peak bogie"] = float(d["bogie.displacement"].max())
    s1["peak |pitch|"] = float(np.abs(d["bogie.pitch"]).max())
    s1["bogie frequency after impact"] = dominant_frequency(
        t, d["bogie.displacement"] - base["bogie.displacement"], first_end + 0.005,
        first_end + 0.105, fmin=10.0)
    n["S1 displacements"] = s1

    # Convergence.
    if "S4 h=7.800e-05" in runs:
        n["steps"] = {f"{h:.3e}": _peaks(runs[f"S4 h={h:.3e}"], runs[f"S1 h={h:.3e}"])
                      for h in STEPS}
        n["modes"] = {str(k): {"step": h, **_peaks(runs[f"S4 K={k}"], runs[f"S1 K={k}"])}
                      for k, h in MODES}
    return n


def _peak_before_drop(time, values, start):
    after = time >= start
    first = np.flatnonzero(after & (time <= start + 0.02))
    low = first[int(np.argmin(values[first]))]
    rise = np.flatnonzero(after & (time < time[low]))
    high = rise[int(np.argmax(values[rise]))] if rise.size else low
    return {"P2 peak before the drop": float(values[high]),
            "time of P2 peak before the drop": float(time[high]),
            "P2 after the drop": float(values[low]), "time of P2 after the drop": float(time[low])}


def _width_above(time, values, level, peak_index):
    below = np.flatnonzero(values < level)
    before = below[below < peak_index]
    after = below[below > peak_index]
    if not before.size or not after.size:
        return math.nan
    return float(time[after[0]] - time[before[-1]])


def _peaks(s4, s1):
    hits = passages(s1["time"], s1["wheel[2].flatDepth"])
    split = 0.5 * (hits[0][1] + hits[1][0])
    first = s1["time"] < split
    rear = s1["wheel[2].contactForce"]
    return {
        "S4 peak P1": float(s4["wheel[1].contactForce"].max()),
        "S4 min P1": float(s4["wheel[1].contactForce"].min()),
        "S4 peak P2": float(s4["wheel[2].contactForce"].max()),
        "S1 rear peak, 1st passage": float(rear[first].max()),
        "S1 rear peak, 2nd passage": float(rear[~first].max()),
        "rail under front wheel": float(s4["wheel[1].railDisplacement"][0]),
        "front wheel centre": float(s4["wheel[1].displacement"][0]),
    }


# ---------------------------------------------------------------------------------------------
# Figures in the paper's layout.

KN, MM = 1e-3, 1e3
LOAD_TITLES = {"S1": "W = 102 kN (S1)", "S2": "W = 82 kN (S2)", "S3": "W = 63 kN (S3)"}


def _panel(ax, d, name, scale, label=None, **style):
    (line,) = ax.plot(d["time"], d[name] * scale, linewidth=0.9, label=label or name, **style)
    line.set_gid(name)
    ax.grid(True, linewidth=0.4, alpha=0.6)
    return line


def _figure(rows, cols, width=10.0, height=3.0):
    figure = Figure(figsize=(width, height * rows + 0.6), layout="constrained")
    return figure, figure.subplots(rows, cols, squeeze=False)


def figures(runs: dict, n: dict) -> dict:
    """name -> Figure, each in the layout of the paper's figure."""
    W = n["static wheel load"]
    out = {}
    s4 = runs["S4"]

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
            _panel(ax[0, col], runs[f"{name} no flat"], output, KN, "perfect wheels",
                   color="grey", linestyle=":")
            ax[0, col].set(title=f"({'abc'[col]}) {LOAD_TITLES[name]}", xlabel="time (s)")
        ax[0, 0].set_ylabel(f"{what} at sleeper 22 (kN)")
        ax[0, 0].legend(fontsize="small")
        fig.suptitle(f"Fig. {number}: {what} at sleeper 22")
        out[f"fig{number}"] = fig

    s1 = runs["S1"]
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

    if "steps" in n:
        fig, ax = _figure(1, 2, 11, 3.6)
        steps = [float(h) for h in n["steps"]]
        for key, style in (("S4 peak P1", "o-"), ("S4 peak P2", "s-"),
                           ("S1 rear peak, 1st passage", "^-")):
            values = np.array([n["steps"][h][key] for h in n["steps"]])
            ax[0, 0].plot(np.array(steps) * 1e6, 100 * (values / values[-1] - 1), style,
                          label=key)
        ax[0, 0].set(xscale="log", xlabel="step h (µs), K = N = 100",
                     ylabel="difference from the finest step (%)",
                     title="step size (RK4, outputs at every step)")
        ax[0, 0].legend(fontsize="small")
        ks = [int(k) for k in n["modes"]]
        for key, style in (("S4 peak P1", "o-"), ("S4 peak P2", "s-"),
                           ("S1 rear peak, 1st passage", "^-"), ("rail under front wheel", "d-")):
            values = np.array([n["modes"][k][key] for k in n["modes"]])
            ax[0, 1].plot(np.array(ks) / 100, 100 * (values / MODEL_MD["K=800"][key] - 1), style,
                          label=key)
        ax[0, 1].axhline(0, color="k", linewidth=0.6)
        ax[0, 1].set_xscale("log")
        ax[0, 1].set_xticks([1, 1.5, 2, 4, 8], ["1", "1.5", "2", "4", "8"])
        ax[0, 1].set_xticks([], minor=True)
        ax[0, 1].set(xlabel="rail modes per sleeper K/N (N = 100)",
                     ylabel="difference from MODEL.md's converged value (%)",
                     title="mode count (K ≤ 189 at 78 µs, smaller steps beyond)")
        ax[0, 1].legend(fontsize="small")
        out["convergence"] = fig
    return out


# ---------------------------------------------------------------------------------------------
# The Markdown.


def kn(x):
    return f"{x * KN:.1f} kN"


def mm(x):
    return f"{x * MM:.3f} mm"


def pct(ours, paper, digits=1):
    ratio = ours / paper
    if ratio > 3 or ratio < -1:
        return f"× {ratio:.0f}"
    return f"{100.0 * (ratio - 1.0):+.{digits}f} %"


def _table(rows):
    lines = ["| quantity | paper | ours | difference | why |", "|---|---:|---:|---:|---|"]
    for quantity, paper, ours, difference, why in rows:
        lines.append(f"| {quantity} | {paper} | {ours} | {difference} | {why} |")
    return "\n".join(lines)


def _ratio_row(quantity, paper, ours, why):
    return (quantity, f"{paper:.2f}", f"{ours:.2f}", pct(ours, paper), why)


def _force_row(quantity, paper_kn, ours, why):
    return (quantity, f"{paper_kn:g} kN", kn(ours), pct(ours * KN, paper_kn), why)


def _mm_row(quantity, paper_mm, ours, why):
    return (quantity, f"{paper_mm:g} mm", mm(ours), pct(ours * MM, paper_mm), why)


def _upward_row(quantity, paper_mm, ours, why):
    if ours > 0:
        return _mm_row(quantity, paper_mm, ours, why)
    return (quantity, f"{paper_mm:g} mm", f"none (lowest {mm(-ours)} down)", "—", why)


def _hz_row(quantity, paper_hz, ours_hz, why):
    return (quantity, f"≈ {paper_hz:g} Hz", f"{ours_hz:.0f} Hz", pct(ours_hz, paper_hz), why)


def _s_row(quantity, paper_s, ours_s, why):
    return (quantity, f"≈ {paper_s:g} s", f"{ours_s:.4f} s", pct(ours_s, paper_s), why)


PAPER_FIG4_6 = {
    "ratio P2": (1.77, 1.96, 2.45), "ratio bearing": (1.59, 1.73, 1.93),
    "static pad": (82.23, 66.88, 51.57), "peak pad": (120.4, 104.9, 91.64),
    "ratio pad": (1.46, 1.57, 1.77), "peak ballast": (108.4, 92.49, 75.62),
    "ratio ballast": (1.32, 1.38, 1.46),
}


def render(n: dict, meta: dict) -> str:
    W = n["static wheel load"]
    s4 = n["S4"]
    out = []
    add = out.append
    add("# Validation against the source paper\n")
    add("<!-- generated by `railvti report` from the FMUs; do not edit by hand -->\n")
    add("Every figure of Uzzal, Ahmed & Rakheja (\"Dynamic analysis of railway vehicle-track "
        "interactions due to wheel flat with a pitch-plane vehicle model\") re-run with "
        f"`{meta['fmu_name']}` (GUID `{meta['guid']}`) through fmpy, drawn in the paper's "
        "layout, with every number the paper states beside ours, the difference (ours "
        "relative to the paper) and what explains it. The model is MODEL.md's: Table 1, "
        "N = K = 100, RK4 at the paper's 78 µs, outputs at every step. It is never tuned to "
        "the paper; where a number differs, MODEL.md's check values (computed independently "
        "of this code, and converged in the mode count) are the third opinion. "
        f"Regenerate with `railvti report` ({meta['runs']} runs, about a minute on 2 cores).\n")
    add("The paper's numbers are read from its text and figures (\"about\", \"nearly\"); a "
        "difference within the precision it is given to is an agreement.\n")
    add(f"Static wheel load of Table 1: W = ((M_c + M_t)/2 + M_w) g = {kn(W)} "
        "(MODEL.md); the paper's \"102 kN\".\n")

    # Fig. 2 and 3 ----------------------------------------------------------------------------
    add("## Figs. 2 and 3: 27 km/h, a 1 mm × 52.8 mm flat on the leading wheel (S4)\n")
    add("![Fig. 2](validation/fig2.png)\n")
    add("![Fig. 3](validation/fig3.png)\n")
    why_zhai = ("[A](#a-figs-2-and-3-are-not-table-1)")
    why_read = "[F](#f-frequencies-and-durations-read-from-plots)"
    rows = [
        _force_row("Fig. 2: peak impact force", 245, s4["peak P1"], why_zhai),
        _s_row("Fig. 2: dominant period during the impact (first 0.02 s)", 0.01,
               s4["P1 period, first 0.02 s"], why_read),
        _s_row("Fig. 2: period after the flat has passed", 0.02, s4["P1 period, after 0.05 s"],
               why_read),
        _ratio_row("Fig. 3a: peak front contact force / static load", 2.37, s4["ratio P1"],
                   why_zhai),
        _force_row("Fig. 3b: peak rear (cross-wheel) contact force", 166.4, s4["peak P2"],
                   why_zhai),
        _ratio_row("Fig. 3b: peak rear contact force / static load", 1.62, s4["ratio P2"],
                   why_zhai),
        _s_row("Fig. 3b: rear-wheel oscillations die out after", 0.04,
               s4["P2 settling (2 % of W)"], why_read + " (ours: within 2 % of W)"),
        _hz_row("Fig. 3b: rear contact force oscillates, later on", 56,
                s4["P2 frequency, after 0.04 s"], why_read),
        _hz_row("Fig. 3: P2 oscillation (\"rail on the pads\")", 125,
                s4["P2 frequency, first 0.04 s"], "[G](#g-the-125-hz-of-fig-3)"),
        _s_row("Fig. 3: P1 lasts (the flat is at the contact)", 0.008,
               s4["flat contact duration"], why_read),
    ]
    add(_table(rows) + "\n")
    add(f"Ours against MODEL.md's S4 check values (K = N): peak P1 {kn(s4['peak P1'])} "
        f"(221.6 kN) at t = {s4['time of peak P1']:.4f} s (≈ 0.0727 s), minimum P1 "
        f"{kn(s4['min P1'])} (18.3 kN), peak P2 {kn(s4['peak P2'])} (127.1 kN), peak front "
        f"bearing force {kn(s4['peak front bearing force'])} (145.3 kN), peak front wheel "
        f"displacement {mm(s4['peak front wheel displacement'])} (2.056 mm). P1 stays above "
        f"the static load for {s4['P1 above static'] * 1e3:.1f} ms around its peak. As in "
        "the paper's Fig. 3b, the rear wheel's force shows a smaller peak before a sharp drop "
        f"(out-of-phase contacts): {kn(s4['P2 peak before the drop'])} at "
        f"t = {s4['time of P2 peak before the drop']:.4f} s, then "
        f"{kn(s4['P2 after the drop'])} at t = {s4['time of P2 after the drop']:.4f} s, before "
        f"its peak of {kn(s4['peak P2'])} at t = {s4['time of peak P2']:.4f} s.\n")

    # Figs. 4–6 -------------------------------------------------------------------------------
    add("## Figs. 4–6: a 0.4 mm × 52 mm flat on the rear wheel at 70 km/h, W = 102, 82, 63 kN "
        "(S1–S3)\n")
    add("![Fig. 4](validation/fig4.png)\n")
    add("![Fig. 5](validation/fig5.png)\n")
    add("![Fig. 6](validation/fig6.png)\n")
    add("The impact at sleeper 22 is the flat's second strike (t ≈ "
        f"{n['S1']['flat passages'][1]:.3f} s); the first, at t ≈ "
        f"{n['S1']['flat passages'][0]:.3f} s, is 2πR earlier. \"Static\" pad and ballast forces "
        "at sleeper 22 are their largest values while the same vehicle with perfect wheels "
        "passes over the sleeper (the paper does not define them); the static bearing force is "
        "the value at rest.\n")
    head = ["| quantity | | W = 102 kN | 82 kN | 63 kN | why |", "|---|---|---:|---:|---:|---|"]
    why = {
        "ratio P2": "agrees to the digits published",
        "ratio bearing": "[B](#b-bearing-force)",
        "static pad": "[C](#c-pad-force-at-one-sleeper)",
        "peak pad": "[C](#c-pad-force-at-one-sleeper)",
        "ratio pad": "[C](#c-pad-force-at-one-sleeper)",
        "peak ballast": "[D](#d-ballast-force)",
        "ratio ballast": "[D](#d-ballast-force)",
    }
    labels = {
        "ratio P2": "peak contact force / static load",
        "ratio bearing": "peak bearing force / static (Fig. 4)",
        "static pad": "pad force at sleeper 22, static (Fig. 5)",
        "peak pad": "pad force at sleeper 22, peak",
        "ratio pad": "pad force peak / static",
        "peak ballast": "ballast force at sleeper 22, peak (Fig. 6)",
        "ratio ballast": "ballast force peak / static",
    }
    lines = list(head)
    for key, paper in PAPER_FIG4_6.items():
        ours = [n[s][key] for s in LOADS]
        if key.startswith("ratio"):
            p = [f"{v:.2f}" for v in paper]
            o = [f"{v:.2f}" for v in ours]
        else:
            p = [f"{v:g} kN" for v in paper]
            o = [kn(v) for v in ours]
            ours = [v * KN for v in ours]
        d = [pct(a, b) for a, b in zip(ours, paper)]
        lines.append(f"| {labels[key]} | paper | {' | '.join(p)} | {why[key]} |")
        lines.append(f"| | ours | {' | '.join(o)} | |")
        lines.append(f"| | difference | {' | '.join(d)} | |")
    s1 = n["S1"]
    lines.append(f"| bearing force, W = 102 kN | paper | static ≈ 100 kN, peak ≈ 160 kN | | | "
                 "[B](#b-bearing-force) |")
    lines.append(f"| | ours | static {kn(s1['static bearing'])}, peak {kn(s1['peak bearing'])} "
                 f"| | | |")
    for key, what in (("bearing frequency", "bearing"), ("pad frequency", "pad"),
                      ("ballast frequency", "ballast")):
        values = " | ".join(f"{n[s][key]:.0f} Hz" for s in LOADS)
        lines.append(f"| dominant frequency of the {what} force after the impact | ours | "
                     f"{values} | paper: the wheel load does not change it; nor does it here |")
    add("\n".join(lines) + "\n")

    # Figs. 7–10 ------------------------------------------------------------------------------
    d = n["S1 displacements"]
    add("## Figs. 7–10: displacements, W = 102 kN, rear-wheel flat (S1)\n")
    add("![Fig. 7](validation/fig7.png)\n")
    add("![Fig. 8](validation/fig8.png)\n")
    add("![Fig. 9](validation/fig9.png)\n")
    add("![Fig. 10](validation/fig10.png)\n")
    why_track = "[E](#e-track-deflections)"
    rows = [
        _mm_row("Fig. 9: rail at sleeper 22, peak under the front wheel", 1.58,
                d["peak rail, front wheel"], why_track),
        _mm_row("Fig. 9: rail at sleeper 22, peak under the rear wheel", 1.715,
                d["peak rail, rear wheel"], why_track),
        _mm_row("Fig. 9: sleeper 22, peak under the front wheel", 0.88,
                d["peak sleeper, front wheel"], why_track),
        _mm_row("Fig. 9: sleeper 22, peak under the rear wheel", 0.99,
                d["peak sleeper, rear wheel"], why_track),
        _mm_row("Fig. 9: ballast 22, peak under the front wheel", 0.46,
                d["peak ballast, front wheel"], why_track),
        _mm_row("Fig. 9: ballast 22, peak under the rear wheel", 0.5,
                d["peak ballast, rear wheel"], why_track),
        _upward_row("Fig. 9: \"lift-off\" of the rail (largest upward displacement)", 0.052,
                d["largest upward rail"], "[H](#h-lift-off)"),
        _upward_row("Fig. 9: \"lift-off\" of the sleeper (largest upward displacement)", 0.0229,
                d["largest upward sleeper"], "[H](#h-lift-off)"),
        _upward_row("Fig. 9: \"lift-off\" of the ballast (largest upward displacement)", 0.0073,
                d["largest upward ballast"], "[H](#h-lift-off)"),
        _mm_row("Fig. 10: bogie displacement, static", 1.816, d["static bogie"],
                "[I](#i-bogie)"),
        _mm_row("Fig. 10: bogie displacement, peak", 1.904, d["peak bogie"], "[I](#i-bogie)"),
        _mm_row("Fig. 10: bogie displacement, peak − static", 1.904 - 1.816,
                d["peak bogie"] - d["static bogie"], "agrees"),
        ("Fig. 10: bogie pitch, peak", "≈ 0.8·10⁻⁶ rad", f"{d['peak |pitch|']:.2e} rad",
         pct(d["peak |pitch|"], 0.8e-6), "[I](#i-bogie)"),
        _hz_row("Figs. 7, 8: wheel–track oscillation after the impact", 56,
                d["wheel-rail frequency after impact"], why_read),
        _hz_row("Fig. 10: bogie oscillation after the impact", 56,
                d["bogie frequency after impact"], why_read),
    ]
    add(_table(rows) + "\n")
    add("Figs. 7–8, \"the rail relaxes just before the impact, then compresses further\": "
        f"ours, the rail under the rear wheel goes from {mm(d['rail under rear wheel, static'])} "
        f"(static) to {mm(d['rail under rear wheel, least during the flat'])} while the flat "
        f"is at the contact, then to {mm(d['rail under rear wheel, peak after the flat'])}. "
        "The same sequence.\n")

    # Explanations ------------------------------------------------------------------------
    k800 = MODEL_MD["K=800"]
    pad_fraction = [n[s]["static pad"] / n[s]["static wheel load"] for s in LOADS]
    paper_fraction = [p / (load * KN) for p, load in zip(PAPER_FIG4_6["static pad"],
                                                           (102.5145e3, 82e3, 63e3))]
    add("## What explains the differences\n")
    add("### A. Figs. 2 and 3 are not Table 1\n")
    add("Fig. 2 is a validation against Zhai et al.'s 10-DOF car, with Zhai's parameters except "
        "the primary suspension and the Hertz constant, which the paper does not list; Fig. 3 "
        "is \"the same case over a longer time\". Its peak, 2.37 × the static load ≈ "
        f"{2.37 * W * KN:.0f} kN, is Fig. 2's ≈ 245 kN: both come from a parameter set the "
        f"paper does not give. With Table 1 (MODEL.md's S4) our peak is {kn(s4['peak P1'])}, "
        "equal to MODEL.md's independently computed 221.6 kN (K = N) and within 0.8 % of the "
        f"converged {k800['S4 peak P1'] * KN:.2f} kN. The same holds for the cross-wheel force: "
        f"ours {kn(s4['peak P2'])} against MODEL.md's 127.1 kN (converged 127.28 kN); the "
        "paper's 166.4 kN with its ratio 1.62 implies a static load of "
        f"{166.4 / 1.62:.1f} kN, so its difference is in the dynamics of the other vehicle, not "
        "in the static load. These figures cannot follow from Table 1.\n")
    add("### B. Bearing force\n")
    add("The static bearing force, W − M_w g = "
        f"{kn(s1['static bearing'])}, is the paper's \"about 100 kN\", and the peak contact "
        "ratios agree to the digits published, but our bearing peaks are "
        f"{pct(s1['ratio bearing'], 1.59)} / {pct(n['S2']['ratio bearing'], 1.73)} / "
        f"{pct(n['S3']['ratio bearing'], 1.93)} above the paper's ratios. With Table 1's "
        "primary suspension (788 MN/m, 3.5 kN·s/m) the axle box follows the wheel, so the "
        "bearing force follows the contact force less the wheel's inertia: ours peaks at "
        f"{100 * s1['peak bearing'] / s1['peak P2']:.0f} % of the peak contact force, the "
        f"paper's (1.59 × the static bearing force against 1.77 × W) at "
        f"{100 * 1.59 * s1['static bearing'] / (1.77 * W):.0f} %. The difference is not numerical (the step and "
        "mode studies below move these peaks by well under 1 %); the paper does not say which "
        "force it plots as the bearing force (MODEL.md: F_1 = K_s1(w_t + l_f ψ − w_w1) + "
        "C_s1(…)), and its ratios would need a softer primary suspension than Table 1's: a "
        "definition or parameter the paper does not give.\n")
    add("### C. Pad force at one sleeper\n")
    add("A figure that cannot follow from Table 1. Under Table 1's rail (EI = 6.62 MN·m²) on "
        "120 MN/m pads 0.6 m apart a wheel load spreads over about five sleepers: MODEL.md's "
        "independent statics give at most 50.3 kN on one pad (sleepers 13–18 under the two "
        "102.5 kN wheels), and ours at sleeper 22 while the vehicle passes is "
        f"{kn(s1['static pad'])}, i.e. {', '.join(f'{f:.3f}' for f in pad_fraction)} of the "
        "wheel load for the three loads. The paper's static pad forces are "
        f"{', '.join(f'{f:.3f}' for f in paper_fraction)} of the load: one pad carrying 80 % "
        "of a wheel needs a much stiffer pad or a much softer rail than Table 1. The dynamic "
        f"increments are closer: paper {120.4 - 82.23:.1f} / {104.9 - 66.88:.1f} / "
        f"{91.64 - 51.57:.1f} kN, ours "
        + " / ".join(f"{(n[s]['peak pad'] - n[s]['static pad']) * KN:.1f}" for s in LOADS)
        + " kN; with a smaller static part our peak/static ratios are larger.\n")
    add("### D. Ballast force\n")
    add("The paper's ratios imply static ballast forces of "
        + " / ".join(f"{p / r:.1f}" for p, r in zip(PAPER_FIG4_6["peak ballast"],
                                                    PAPER_FIG4_6["ratio ballast"]))
        + " kN, the same as its static pad forces; with Table 1's ballast shear coupling the "
        "ballast force F_b + S under a loaded sleeper exceeds the pad force above it (MODEL.md "
        "statics at sleeper 15: pad 50.35 kN, ballast 63.63 kN; ours at sleeper 22: "
        f"{kn(s1['static pad'])} and {kn(s1['static ballast'])}). The peaks differ with the "
        "static level (C); the peak/static ratios agree within "
        + f"{max(abs(n[s]['ratio ballast'] / p - 1) for s, p in zip(LOADS, PAPER_FIG4_6['ratio ballast'])) * 100:.0f} %.\n")
    add("### E. Track deflections\n")
    add("The front wheel carries no flat, so its passage over sleeper 22 is nearly static: ours "
        f"{mm(d['peak rail, front wheel'])}, where MODEL.md's statics give 1.106 mm under a "
        "wheel (1.169 mm at the sleeper between the wheels) for K = N and 1.124 mm converged. "
        f"The paper's 1.58 mm is {100 * (1.58 / (d['peak rail, front wheel'] * MM) - 1):.0f} % "
        "more, as its static pad forces are "
        f"{100 * (82.23 / (s1['static pad'] * KN) - 1):.0f} % more than ours (C): both "
        "describe a track other than Table 1's, which MODEL.md's independent statics confirm "
        "for our values. Figures that cannot follow from Table 1; the sleeper and ballast "
        "peaks differ less "
        f"({pct(d['peak sleeper, front wheel'] * MM, 0.88)} and "
        f"{pct(d['peak sleeper, rear wheel'] * MM, 0.99)}; "
        f"{pct(d['peak ballast, front wheel'] * MM, 0.46)} and "
        f"{pct(d['peak ballast, rear wheel'] * MM, 0.5)}).\n")
    add("### F. Frequencies and durations read from plots\n")
    add("The paper gives periods, frequencies and durations as readings (\"about\", \"near\"). "
        "Ours are the largest peak of the spectrum of the window named (Hann window, mean "
        "removed; for Figs. 7–10 the difference between the run with the flat and the same "
        "run with perfect wheels, 5–105 ms after the flat has passed). The flat is at the "
        f"contact for L/v = 52.8 mm / 7.5 m/s = 7.04 ms (ours, sampled: "
        f"{s4['flat contact duration'] * 1e3:.2f} ms), the paper's \"about 0.008 s\". The "
        "coupled wheel–track mode of Figs. 7–10 depends on the track's support stiffness, "
        "the same quantity whose static effects already differ from Table 1 (C, E).\n")
    add("### G. The 125 Hz of Fig. 3\n")
    add("\"P2 oscillates at about 125 Hz (rail on the pads)\": in our S4 the rear contact "
        f"force's dominant frequency in the 0.04 s after the front impact is "
        f"{s4['P2 frequency, first 0.04 s']:.0f} Hz, the same family as the paper's 56 Hz "
        "later on; Fig. 3 is not computed with Table 1 (A), so its frequencies need not be "
        "ours.\n")
    add("### H. Lift-off\n")
    add("MODEL.md's pads, ballast and subgrade are linear springs and dampers that carry "
        "tension, so nothing lifts off; what can be compared is the largest upward "
        "displacement (\"none\": the layer never rises above its unloaded position). A "
        "different definition; the paper does not say how its lift-off is measured.\n")
    add("### I. Bogie\n")
    add("Table 1's statics give w_t = w_w + F_1/K_s1 = 1.342 mm (MODEL.md check value "
        f"1.34177 mm; ours {mm(d['static bogie'])}), not 1.816 mm: a different datum or "
        "parameter. The dynamic part agrees: +0.088 mm in the paper, "
        f"+{(d['peak bogie'] - d['static bogie']) * MM:.3f} mm here. A pitch of 0.8·10⁻⁶ rad "
        "would keep the two axle boxes within 1 µm of each other while one wheel strikes a "
        "flat and the other does not; ours is "
        f"{d['peak |pitch|']:.2e} rad, i.e. {d['peak |pitch|'] * WHEELBASE * MM:.2f} mm between "
        "the wheels. The paper's pitch cannot follow from its own wheel displacements; a "
        "factor 100 in the figure's axis scale is the likeliest reading.\n")

    # Convergence -----------------------------------------------------------------------
    if "steps" in n:
        add("## Convergence\n")
        add("![convergence](validation/convergence.png)\n")
        add("**Step size** (K = N = 100, RK4 with `solver.maxStep` = communication step = h, "
            "outputs at every step; 312 µs is refused: rail mode 100 would be unstable):\n")
        keys = ["S4 peak P1", "S4 min P1", "S4 peak P2", "S1 rear peak, 1st passage",
                "S1 rear peak, 2nd passage"]
        finest = n["steps"][f"{STEPS[-1]:.3e}"]
        lines = ["| h | " + " | ".join(keys) + " |", "|---:|" + "---:|" * len(keys)]
        for h in STEPS:
            row = n["steps"][f"{h:.3e}"]
            cells = [f"{row[k] * KN:.2f} kN ({pct(row[k], finest[k], 2)})" for k in keys]
            lines.append(f"| {h * 1e6:g} µs | " + " | ".join(cells) + " |")
        add("\n".join(lines) + "\n")
        add("In brackets: against the finest step. 78 µs is converged in the step to about "
            "0.1 % (MODEL.md: \"RK4 at 78 µs already gives these to 0.1 %\").\n")
        add("**Mode count** K at N = 100 sleepers, up to K = 189, the most RK4 at 78 µs "
            "allows (ω_K·h ≤ 2.5), then K = 200, 400, 800 at the steps that make them stable. "
            "In brackets: against MODEL.md's converged values (K = 800, RK4 at 4 µs):\n")
        keys = list(k800)
        lines = ["| K | h | " + " | ".join(keys) + " |", "|---:|---:|" + "---:|" * len(keys)]
        for k, h in MODES:
            row = n["modes"][str(k)]
            cells = []
            for key in keys:
                value = row[key]
                shown = (f"{value * MM:.4f} mm" if "rail" in key or "wheel centre" in key
                         else f"{value * KN:.2f} kN")
                cells.append(f"{shown} ({pct(value, k800[key], 2)})")
            lines.append(f"| {k} | {h * 1e6:g} µs | " + " | ".join(cells) + " |")
        lines.append("| MODEL.md | | " + " | ".join(
            f"{k800[k] * MM:.5f} mm" if "rail" in k or "wheel centre" in k
            else f"{k800[k] * KN:.2f} kN" for k in keys) + " |")
        add("\n".join(lines) + "\n")
        k100 = n["modes"]["100"]
        add("K = N, the paper's choice, is "
            f"{pct(k100['S4 peak P1'], k800['S4 peak P1'])} on S4's peak, "
            f"{pct(k100['S1 rear peak, 1st passage'], k800['S1 rear peak, 1st passage'])} on "
            f"S1's and {pct(k100['rail under front wheel'], k800['rail under front wheel'])} on "
            "the static rail deflection against the converged values, as MODEL.md states "
            "(0.3–0.8 % on the peaks, 1.5 % on the statics): the truncation is small beside "
            "every difference from the paper above, so none of them is explained by it.\n")
    return "\n".join(out)


def report_meta(fmu, runs: int) -> dict:
    return {"fmu_name": Path(fmu).name, "guid": _loaded(str(fmu)).model_description.guid,
            "runs": runs}


def generate(out_dir: str | Path = "docs", fmu: str | Path | None = None,
             quick: bool = False, processes: int = 2, log=print) -> dict:
    """Runs everything and writes out_dir/validation.md, out_dir/validation/*.png and
    out_dir/validation/numbers.json from scratch. Returns the numbers."""
    from .model import default_fmu

    fmu = Path(fmu) if fmu else default_fmu()
    if not fmu.is_file():
        raise FileNotFoundError(f"{fmu}: no such FMU (cargo run --release -p fmu-build -- package)")
    began = time.perf_counter()
    jobs = _jobs(str(fmu), quick)
    log(f"railvti report: {len(jobs)} runs of {fmu} on {processes} processes")
    runs = run_all(fmu, quick, processes)
    numbers = compute(runs)
    meta = report_meta(fmu, len(jobs))
    out_dir = Path(out_dir)
    folder = out_dir / "validation"
    if folder.exists():
        shutil.rmtree(folder)
    folder.mkdir(parents=True)
    for name, figure in figures(runs, numbers).items():
        figure.savefig(folder / f"{name}.png", dpi=100, metadata={"Software": None})
    (folder / "numbers.json").write_text(json.dumps(numbers, indent=1, sort_keys=True) + "\n")
    (out_dir / "validation.md").write_text(render(numbers, meta))
    log(f"wrote {out_dir / 'validation.md'} and {folder}/ ({time.perf_counter() - began:.0f} s)")
    return numbers
