"""Every number of the report, computed from the runs of `runs.run_all`, as typed records.

`Numbers.to_json()` is docs/validation/numbers.json (the keys are the report's own names for
its quantities, e.g. "peak P1"); `Numbers.from_json` reads it back.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace

import numpy as np

from ..fmu import Run
from ..model import SCENARIOS, SLEEPER_SPACING, static_wheel_load
from .runs import (
    LOADS,
    MODES,
    STEPS,
    W1_QUARTER_RUN,
    W1_WAGON_RUN,
    mode_study,
    no_flat,
    step_study,
)

SLEEPER_22 = 22 * SLEEPER_SPACING  # m


def key(name: str):
    """A field stored under `name` in numbers.json."""
    return field(metadata={"key": name})


def _record_to_json(record) -> dict:
    return {f.metadata["key"]: getattr(record, f.name) for f in fields(record)}


def _record_from_json(cls, data: dict):
    return cls(**{f.name: data[f.metadata["key"]] for f in fields(cls)})


class Record:
    """A flat record of numbers, each field stored under its `key`."""

    def to_json(self) -> dict:
        return _record_to_json(self)

    @classmethod
    def from_json(cls, data: dict):
        return _record_from_json(cls, data)

    @classmethod
    def key_of(cls, name: str) -> str:
        return next(f.metadata["key"] for f in fields(cls) if f.name == name)


@dataclass(frozen=True)
class Peaks(Record):
    """The peaks the convergence studies follow (S4 and S1 at one step and mode count)."""

    s4_peak_p1: float = key("S4 peak P1")
    s4_min_p1: float = key("S4 min P1")
    s4_peak_p2: float = key("S4 peak P2")
    s1_rear_peak_first: float = key("S1 rear peak, 1st passage")
    s1_rear_peak_second: float = key("S1 rear peak, 2nd passage")
    rail_under_front_wheel: float = key("rail under front wheel")
    front_wheel_centre: float = key("front wheel centre")


@dataclass(frozen=True)
class ModePeaks(Peaks):
    """The peaks with K rail modes, at the step that keeps K modes stable."""

    step: float = key("step")


# MODEL.md's converged check values (K = 800, RK4 at 4 µs), computed independently of this code.
MODEL_MD_CONVERGED = Peaks(
    s4_peak_p1=219.97e3, s4_min_p1=18.57e3, s4_peak_p2=127.28e3,
    s1_rear_peak_first=182.96e3, s1_rear_peak_second=181.19e3,
    rail_under_front_wheel=1.12353e-3, front_wheel_centre=1.23509e-3)


@dataclass(frozen=True)
class S4Numbers(Record):
    """Figs. 2 and 3: S4, the front flat at 27 km/h."""

    peak_p1: float = key("peak P1")
    time_of_peak_p1: float = key("time of peak P1")
    min_p1: float = key("min P1")
    peak_p2: float = key("peak P2")
    time_of_peak_p2: float = key("time of peak P2")
    ratio_p1: float = key("ratio P1")
    ratio_p2: float = key("ratio P2")
    flat_at_contact_from: float = key("flat at contact from")
    flat_at_contact_until: float = key("flat at contact until")
    flat_contact_duration: float = key("flat contact duration")
    # The first peak's width: how long P1 stays above the static load around its peak.
    p1_above_static: float = key("P1 above static")
    p1_period_first: float = key("P1 period, first 0.02 s")
    p1_period_after: float = key("P1 period, after 0.05 s")
    p2_frequency_first: float = key("P2 frequency, first 0.04 s")
    p2_frequency_after: float = key("P2 frequency, after 0.04 s")
    p2_settling: float = key("P2 settling (2 % of W)")
    # Fig. 3b's "smaller peak before the sharp drop": the rear force's largest value between
    # the front impact and its own first minimum.
    p2_peak_before_drop: float = key("P2 peak before the drop")
    time_of_p2_peak_before_drop: float = key("time of P2 peak before the drop")
    p2_after_drop: float = key("P2 after the drop")
    time_of_p2_after_drop: float = key("time of P2 after the drop")
    peak_front_bearing_force: float = key("peak front bearing force")
    peak_front_wheel_displacement: float = key("peak front wheel displacement")


@dataclass(frozen=True)
class WagonComparison(Record):
    """The paper's Fig. 2 question in numbers (MODEL.md W1): the quarter car against the whole
    wagon, one flat on the leading wheel at 27 km/h, on the same fixed rail."""

    quarter_peak_p1: float = key("quarter car peak P1")
    quarter_min_p1: float = key("quarter car min P1")
    quarter_peak_p2: float = key("quarter car peak P2")
    wagon_peak_p1: float = key("wagon peak P1")
    wagon_time_of_peak_p1: float = key("wagon time of peak P1")
    wagon_min_p1: float = key("wagon min P1")
    wagon_peak_p2: float = key("wagon peak P2")
    # The trailing bogie's wheels: their largest departure from the static load.
    wagon_trailing_deviation: float = key("wagon wheels 3-4, largest departure from W")
    wagon_peak_body_pitch: float = key("wagon peak |body pitch|")
    wagon_leading_bogie_range: float = key("wagon leading bogie displacement range")
    wagon_trailing_bogie_range: float = key("wagon trailing bogie displacement range")


# MODEL.md's W1 check values (an independent implementation, K = N = 150, RK4 at 78 µs).
MODEL_MD_W1 = WagonComparison(
    quarter_peak_p1=221.57e3, quarter_min_p1=18.27e3, quarter_peak_p2=127.14e3,
    wagon_peak_p1=221.61e3, wagon_time_of_peak_p1=0.0726, wagon_min_p1=18.27e3,
    wagon_peak_p2=127.16e3, wagon_trailing_deviation=math.nan, wagon_peak_body_pitch=math.nan,
    wagon_leading_bogie_range=math.nan, wagon_trailing_bogie_range=math.nan)


@dataclass(frozen=True)
class LoadCase(Record):
    """Figs. 4–6: one of S1–S3, the rear flat over sleeper 22 under one wheel load."""

    nominal_load: float = key("nominal load")
    static_wheel_load: float = key("static wheel load")
    peak_p2: float = key("peak P2")
    ratio_p2: float = key("ratio P2")
    static_bearing: float = key("static bearing")
    peak_bearing: float = key("peak bearing")
    ratio_bearing: float = key("ratio bearing")
    # "static" pad and ballast forces at sleeper 22: their largest value while the same
    # vehicle with perfect wheels passes (both wheels roll over the sleeper).
    static_pad: float = key("static pad")
    peak_pad: float = key("peak pad")
    ratio_pad: float = key("ratio pad")
    static_ballast: float = key("static ballast")
    peak_ballast: float = key("peak ballast")
    ratio_ballast: float = key("ratio ballast")
    flat_passages: list = key("flat passages")
    bearing_frequency: float = key("bearing frequency")
    pad_frequency: float = key("pad frequency")
    ballast_frequency: float = key("ballast frequency")


@dataclass(frozen=True)
class S1Displacements(Record):
    """Figs. 7–10: S1's displacements at sleeper 22 and under the wheels."""

    front_wheel_over_sleeper_22: float = key("front wheel over sleeper 22")
    rear_wheel_over_sleeper_22: float = key("rear wheel over sleeper 22")
    peak_rail_front: float = key("peak rail, front wheel")
    peak_rail_rear: float = key("peak rail, rear wheel")
    largest_upward_rail: float = key("largest upward rail")
    peak_sleeper_front: float = key("peak sleeper, front wheel")
    peak_sleeper_rear: float = key("peak sleeper, rear wheel")
    largest_upward_sleeper: float = key("largest upward sleeper")
    peak_ballast_front: float = key("peak ballast, front wheel")
    peak_ballast_rear: float = key("peak ballast, rear wheel")
    largest_upward_ballast: float = key("largest upward ballast")
    rail_rear_static: float = key("rail under rear wheel, static")
    rail_rear_least_during_flat: float = key("rail under rear wheel, least during the flat")
    rail_rear_peak_after_flat: float = key("rail under rear wheel, peak after the flat")
    wheel_rail_frequency: float = key("wheel-rail frequency after impact")
    static_bogie: float = key("static bogie")
    peak_bogie: float = key("peak bogie")
    peak_pitch: float = key("peak |pitch|")
    bogie_frequency: float = key("bogie frequency after impact")


def step_key(step: float) -> str:
    """The key of a step in numbers.json's "steps"."""
    return f"{step:.3e}"


@dataclass(frozen=True)
class Numbers:
    """Every number of the report. `steps` and `modes` (the convergence studies) are None
    when the runs left them out."""

    static_wheel_load: float
    s4: S4Numbers
    loads: dict[str, LoadCase]  # "S1", "S2", "S3"
    s1_displacements: S1Displacements
    wagon: WagonComparison | None = None  # W1, when the runs hold it
    steps: dict[str, Peaks] | None = None  # by step_key(h)
    modes: dict[str, ModePeaks] | None = None  # by the mode count, as text

    def to_json(self) -> dict:
        out = {"static wheel load": self.static_wheel_load, "S4": self.s4.to_json(),
               **{name: case.to_json() for name, case in self.loads.items()},
               "S1 displacements": self.s1_displacements.to_json()}
        if self.wagon is not None:
            out["W1"] = self.wagon.to_json()
        if self.steps is not None:
            out["steps"] = {h: peaks.to_json() for h, peaks in self.steps.items()}
        if self.modes is not None:
            out["modes"] = {k: peaks.to_json() for k, peaks in self.modes.items()}
        return out

    @classmethod
    def from_json(cls, data: dict) -> Numbers:
        steps, modes, wagon = data.get("steps"), data.get("modes"), data.get("W1")
        return cls(
            static_wheel_load=data["static wheel load"],
            s4=S4Numbers.from_json(data["S4"]),
            loads={name: LoadCase.from_json(data[name]) for name in LOADS},
            s1_displacements=S1Displacements.from_json(data["S1 displacements"]),
            wagon=None if wagon is None else WagonComparison.from_json(wagon),
            steps=None if steps is None else {h: Peaks.from_json(p) for h, p in steps.items()},
            modes=None if modes is None else {k: ModePeaks.from_json(p)
                                              for k, p in modes.items()},
        )


# ---------------------------------------------------------------------------------------------
# Measures on time histories.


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


def first_time(run: Run, condition):
    index = np.flatnonzero(condition)
    return float(run.times[index[0]]) if index.size else math.nan


def passages(time, depth):
    """(start, end) times of each stretch where a flat is at the contact (depth > 0)."""
    on = depth > 0
    edges = np.flatnonzero(np.diff(on.astype(int)))
    starts = [time[i + 1] for i in edges if not on[i]]
    ends = [time[i + 1] for i in edges if on[i]]
    if on[0]:
        starts.insert(0, time[0])
    return [(float(a), float(b)) for a, b in zip(starts, ends)]


def crossing_time(run: Run, position_name, x):
    return first_time(run, run.column(position_name) >= x)


def settling_time(time, values, reference, tolerance, after):
    """Time after `after` until |values − reference| stays within tolerance."""
    outside = np.flatnonzero((time >= after) & (np.abs(values - reference) > tolerance))
    return float(time[outside[-1]] - after) if outside.size else 0.0


def _peak_before_drop(time, values, start):
    """(value, time) of the largest value between `start` and the first minimum within
    0.02 s after it, and (value, time) of that minimum."""
    after = time >= start
    first = np.flatnonzero(after & (time <= start + 0.02))
    low = first[int(np.argmin(values[first]))]
    rise = np.flatnonzero(after & (time < time[low]))
    high = rise[int(np.argmax(values[rise]))] if rise.size else low
    return (float(values[high]), float(time[high])), (float(values[low]), float(time[low]))


def _width_above(time, values, level, peak_index):
    below = np.flatnonzero(values < level)
    before = below[below < peak_index]
    after = below[below > peak_index]
    if not before.size or not after.size:
        return math.nan
    return float(time[after[0]] - time[before[-1]])


# ---------------------------------------------------------------------------------------------
# The numbers.


def s4_numbers(s4: Run, W: float) -> S4Numbers:
    time = s4.times
    (impact, impact_end), = passages(time, s4.column("wheel[1].flatDepth"))
    p1, p2 = s4.column("wheel[1].contactForce"), s4.column("wheel[2].contactForce")
    i1 = int(np.argmax(p1))
    (before, time_before), (after, time_after) = _peak_before_drop(time, p2, impact)
    return S4Numbers(
        peak_p1=float(p1[i1]), time_of_peak_p1=float(time[i1]),
        min_p1=float(p1.min()), peak_p2=float(p2.max()),
        time_of_peak_p2=float(time[int(np.argmax(p2))]),
        ratio_p1=float(p1[i1] / W), ratio_p2=float(p2.max() / W),
        flat_at_contact_from=impact, flat_at_contact_until=impact_end,
        flat_contact_duration=impact_end - impact,
        p1_above_static=_width_above(time, p1, W, i1),
        p1_period_first=1.0 / dominant_frequency(time, p1, impact, impact + 0.02),
        p1_period_after=1.0 / dominant_frequency(time, p1, impact + 0.05, time[-1], fmin=10.0),
        p2_frequency_first=dominant_frequency(time, p2, impact, impact + 0.04),
        p2_frequency_after=dominant_frequency(time, p2, impact + 0.04, time[-1], fmin=10.0),
        p2_settling=settling_time(time, p2, W, 0.02 * W, impact),
        p2_peak_before_drop=before, time_of_p2_peak_before_drop=time_before,
        p2_after_drop=after, time_of_p2_after_drop=time_after,
        peak_front_bearing_force=float(s4.column("wheel[1].bearingForce").max()),
        peak_front_wheel_displacement=float(s4.column("wheel[1].displacement").max()),
    )


def load_case(name: str, d: Run, base: Run) -> LoadCase:
    Wn = SCENARIOS[name].wheel_load
    hits = passages(d.times, d.column("wheel[2].flatDepth"))
    last_hit = hits[-1][0]
    after = last_hit + 0.06
    contact, bearing = d.column("wheel[2].contactForce"), d.column("wheel[2].bearingForce")
    pad, ballast = d.column("monitor.padForce"), d.column("monitor.ballastForce")
    base_pad, base_ballast = base.column("monitor.padForce"), base.column("monitor.ballastForce")

    def increment_frequency(name):
        increment = d.column(name) - base.column(name)
        return dominant_frequency(d.times, increment, last_hit, after)

    return LoadCase(
        nominal_load=LOADS[name], static_wheel_load=Wn,
        peak_p2=float(contact.max()), ratio_p2=float(contact.max() / Wn),
        static_bearing=float(bearing[0]), peak_bearing=float(bearing.max()),
        ratio_bearing=float(bearing.max() / bearing[0]),
        static_pad=float(base_pad.max()), peak_pad=float(pad.max()),
        ratio_pad=float(pad.max() / base_pad.max()),
        static_ballast=float(base_ballast.max()), peak_ballast=float(ballast.max()),
        ratio_ballast=float(ballast.max() / base_ballast.max()),
        flat_passages=[h[0] for h in hits],
        bearing_frequency=increment_frequency("wheel[2].bearingForce"),
        pad_frequency=increment_frequency("monitor.padForce"),
        ballast_frequency=increment_frequency("monitor.ballastForce"),
    )


def s1_displacements(d: Run, base: Run) -> S1Displacements:
    t_front = crossing_time(d, "wheel[1].position", SLEEPER_22)
    t_rear = crossing_time(d, "wheel[2].position", SLEEPER_22)
    t_mid = 0.5 * (t_front + t_rear)
    first_hit, first_end = passages(d.times, d.column("wheel[2].flatDepth"))[0]
    t = d.times
    front, rear = t < t_mid, t >= t_mid
    layers = {}
    for layer in ("rail", "sleeper", "ballast"):
        values = d.column(f"monitor.{layer}Displacement")
        layers[f"peak_{layer}_front"] = float(values[front].max())
        layers[f"peak_{layer}_rear"] = float(values[rear].max())
        layers[f"largest_upward_{layer}"] = float(-values.min())
    rail_rear = d.column("wheel[2].railDisplacement")
    during = (t >= first_hit) & (t <= first_end)
    bogie = d.column("bogie.displacement")

    def frequency_after_impact(name):
        return dominant_frequency(t, d.column(name) - base.column(name), first_end + 0.005,
                                  first_end + 0.105, fmin=10.0)

    return S1Displacements(
        front_wheel_over_sleeper_22=t_front, rear_wheel_over_sleeper_22=t_rear, **layers,
        rail_rear_static=float(rail_rear[0]),
        rail_rear_least_during_flat=float(rail_rear[during].min()),
        rail_rear_peak_after_flat=float(
            rail_rear[(t > first_end) & (t < first_end + 0.02)].max()),
        wheel_rail_frequency=frequency_after_impact("wheel[2].displacement"),
        static_bogie=float(bogie[0]), peak_bogie=float(bogie.max()),
        peak_pitch=float(np.abs(d.column("bogie.pitch")).max()),
        bogie_frequency=frequency_after_impact("bogie.displacement"),
    )


def peaks(s4: Run, s1: Run, cls=Peaks, **extra) -> Peaks:
    hits = passages(s1.times, s1.column("wheel[2].flatDepth"))
    split = 0.5 * (hits[0][1] + hits[1][0])
    first = s1.times < split
    rear = s1.column("wheel[2].contactForce")
    p1 = s4.column("wheel[1].contactForce")
    return cls(
        s4_peak_p1=float(p1.max()), s4_min_p1=float(p1.min()),
        s4_peak_p2=float(s4.column("wheel[2].contactForce").max()),
        s1_rear_peak_first=float(rear[first].max()),
        s1_rear_peak_second=float(rear[~first].max()),
        rail_under_front_wheel=float(s4.column("wheel[1].railDisplacement")[0]),
        front_wheel_centre=float(s4.column("wheel[1].displacement")[0]),
        **extra,
    )


def wagon_comparison(wagon: Run, quarter: Run, W: float) -> WagonComparison:
    p1 = wagon.column("wheel[1].contactForce")
    peak = int(np.argmax(p1))
    trailing = max(float(np.abs(wagon.column(f"wheel[{j}].contactForce") - W).max())
                   for j in (3, 4))
    return WagonComparison(
        quarter_peak_p1=float(quarter.column("wheel[1].contactForce").max()),
        quarter_min_p1=float(quarter.column("wheel[1].contactForce").min()),
        quarter_peak_p2=float(quarter.column("wheel[2].contactForce").max()),
        wagon_peak_p1=float(p1[peak]),
        wagon_time_of_peak_p1=float(wagon.times[peak]),
        wagon_min_p1=float(p1.min()),
        wagon_peak_p2=float(wagon.column("wheel[2].contactForce").max()),
        wagon_trailing_deviation=trailing,
        wagon_peak_body_pitch=float(np.abs(wagon.column("carBody.pitch")).max()),
        wagon_leading_bogie_range=float(np.ptp(wagon.column("bogie[1].displacement"))),
        wagon_trailing_bogie_range=float(np.ptp(wagon.column("bogie[2].displacement"))),
    )


def compute(runs: dict[str, Run]) -> Numbers:
    """Every number of the report from the runs of `run_all`."""
    numbers = Numbers(
        static_wheel_load=static_wheel_load(),
        s4=s4_numbers(runs["S4"], static_wheel_load()),
        loads={name: load_case(name, runs[name], runs[no_flat(name)]) for name in LOADS},
        s1_displacements=s1_displacements(runs["S1"], runs[no_flat("S1")]),
        wagon=wagon_comparison(runs[W1_WAGON_RUN], runs[W1_QUARTER_RUN], static_wheel_load())
        if W1_WAGON_RUN in runs else None,
    )
    if step_study("S4", 78e-6) not in runs:
        return numbers
    steps = {step_key(h): peaks(runs[step_study("S4", h)], runs[step_study("S1", h)])
             for h in STEPS}
    modes = {str(k): peaks(runs[mode_study("S4", k)], runs[mode_study("S1", k)], ModePeaks,
                           step=h)
             for k, h in MODES}
    return replace(numbers, steps=steps, modes=modes)
