"""`railvti wild SPEC.toml`: what a wheel impact load detector (WILD) reads for every wheel of
a train, through any FMU with a track (VehicleTrack, WagonTrack or a consist FMU of
`fmu-build package --consist`). docs/guide/wild.md describes the spec, the reading and how a
reading is given to a wheel.

    fmu = "target/fmu/WagonTrack.fmu"
    speed = [40.0, 80.0]          # km/h: one pass per speed
    step = 1e-4                   # s, communication step (optional: the FMU's default)
    margin = 1.0                  # m the last wheel runs past the last crib (optional)

    [detector]
    position = 40.0               # m, the first crib's start (optional: 3 m ahead of the train)
    cribs = 8                     # 1..16 (optional, 8)
    gauge_offset = 0.25           # bays (optional, 0.25)

    [[flat]]                      # any number of flats
    wheel = 3                     # 1-based, front of the train first
    depth = [0.5e-3, 1e-3]        # m: a number, or a list of flat sizes (one pass each)
    length = [0.037, 0.0528]      # m: as many as the depths
    position = 0.0                # m, the rolled distance s_0 of its leading edge, or
    # crib = 2                    # its leading edge reaches the rail 5 cm past crib 2's
                                  # first gauge (one of the two; default position = 0)

    [alarms]                      # name = level (N); optional, replaces the defaults
    "US, in service (90 kips)" = 400e3

    [start]                       # any other start values of the FMU
    "track.modeCount" = 100

Each pass is one Dask task (`sweep.run_on_dask`, the machinery of `railvti sweep`); every
pass is summarized per wheel: the peak reading, the mean, the dynamic ratio (peak / static
load) and the alarm levels crossed.
"""

from __future__ import annotations

import itertools
import math
import tempfile
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.csv as pa_csv
import pyarrow.parquet as pq

from .fmu import CaseError, LoadedFmu, digest
from .model import SLEEPER_SPACING
from .spec import SpecError, _flatten

MAX_CRIBS = 16  # the FMUs' detector[1..16].load
KMH = 1 / 3.6

# name -> level (N), in the order shown. Sources in docs/guide/wild.md "Alarm levels".
DEFAULT_ALARMS = {
    "US, in service (90 kips)": 400e3,
    "US, in a shop (80 kips)": 356e3,
    "Sweden, stop the train": 350e3,
    "UK, action (NR/SP/TRK/0133)": 200e3,
}


# Where a flat placed by `crib` first touches the rail: this far past the crib's first gauge,
# so that its impact (the contact force peaks some 4 cm after the leading edge touches, at
# 27 to 80 km/h) falls between the gauges (0.3 m apart by default).
STRIKE_PAST_GAUGE = 0.05  # m


@dataclass
class Flat:
    wheel: int
    depth: float
    length: float
    position: float
    crib: int | None = None


@dataclass
class WildSpec:
    fmu: Path
    speeds: list  # km/h
    step: float | None
    margin: float
    position: float | None
    cribs: int
    gauge_offset: float
    flats: list  # per flat: list of Flat, one per size (all of the same length)
    alarms: dict
    start: dict = field(default_factory=dict)
    source: str = ""

    @classmethod
    def from_toml(cls, text: str, fmu_override=None) -> WildSpec:
        try:
            data = tomllib.loads(text)
        except tomllib.TOMLDecodeError as error:
            raise SpecError(f"not valid TOML: {error}") from None
        known = {"fmu", "speed", "step", "margin", "detector", "flat", "alarms", "start"}
        unknown = sorted(set(data) - known)
        if unknown:
            raise SpecError(f"unknown keys {unknown} (known: {sorted(known)})")
        fmu = fmu_override or data.get("fmu")
        if not fmu:
            raise SpecError("give the FMU: fmu = \"target/fmu/WagonTrack.fmu\"")
        if "speed" not in data:
            raise SpecError("give the speed in km/h: speed = 80.0 (or a list)")
        speeds = [_positive("speed", v) for v in _as_list(data["speed"], "speed")]
        step = data.get("step")
        if step is not None:
            step = _positive("step", step)
        margin = _positive("margin", data.get("margin", 1.0))
        detector = data.get("detector", {})
        if not isinstance(detector, dict):
            raise SpecError("[detector] must be a table")
        bad = sorted(set(detector) - {"position", "cribs", "gauge_offset"})
        if bad:
            raise SpecError(f"[detector]: unknown keys {bad} (known: cribs, gauge_offset, "
                            "position)")
        position = detector.get("position")
        if position is not None:
            position = _finite("[detector] position", position)
        cribs = detector.get("cribs", 8)
        if isinstance(cribs, bool) or not isinstance(cribs, int) or not 1 <= cribs <= MAX_CRIBS:
            raise SpecError(f"[detector] cribs: a whole number 1 to {MAX_CRIBS}, got {cribs!r}")
        gauge_offset = _finite("[detector] gauge_offset", detector.get("gauge_offset", 0.25))
        if not 0.0 < gauge_offset < 0.5:
            raise SpecError(f"[detector] gauge_offset: strictly between 0 and 0.5 bays, got "
                            f"{gauge_offset!r}")
        flats = [_flat_sizes(i + 1, entry) for i, entry in enumerate(data.get("flat", []))]
        alarms = data.get("alarms", DEFAULT_ALARMS)
        if not isinstance(alarms, dict):
            raise SpecError("[alarms] must be a table of name = level (N)")
        alarms = {str(k): _positive(f"[alarms] {k}", v) for k, v in alarms.items()}
        start = _flatten(data.get("start", {}))
        reserved = sorted(n for n in start if n.startswith("detector") or n == "speed"
                          or ".flat[" in n)
        if reserved:
            raise SpecError(f"[start] {reserved}: set by the spec's speed, [detector] and "
                            "[[flat]]")
        return cls(Path(fmu), speeds, step, margin, position, cribs, gauge_offset, flats,
                   alarms, start, text)

    @classmethod
    def from_file(cls, path, fmu_override=None) -> WildSpec:
        path = Path(path)
        try:
            text = path.read_text()
        except OSError as error:
            raise SpecError(f"{path}: {error.strerror}") from None
        try:
            return cls.from_toml(text, fmu_override)
        except SpecError as error:
            raise SpecError(f"{path}: {error}") from None

    def passes(self) -> list:
        """(speed in km/h, size index): every speed with every flat size."""
        sizes = max((len(f) for f in self.flats), default=1)
        return list(itertools.product(self.speeds, range(sizes)))


def _as_list(value, name):
    values = value if isinstance(value, list) else [value]
    if not values:
        raise SpecError(f"{name}: an empty list")
    return values


def _finite(name, value):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise SpecError(f"{name}: expected a finite number, got {value!r}")
    return float(value)


def _positive(name, value):
    value = _finite(name, value)
    if not value > 0:
        raise SpecError(f"{name}: must be > 0, got {value!r}")
    return value


def _flat_sizes(number, entry) -> list:
    where = f"[[flat]] {number}"
    if not isinstance(entry, dict):
        raise SpecError(f"{where}: must be a table")
    bad = sorted(set(entry) - {"wheel", "depth", "length", "position", "crib"})
    if bad:
        raise SpecError(f"{where}: unknown keys {bad} (known: crib, depth, length, position, "
                        "wheel)")
    for key in ("wheel", "depth", "length"):
        if key not in entry:
            raise SpecError(f"{where}: give its {key}")
    wheel = entry["wheel"]
    if isinstance(wheel, bool) or not isinstance(wheel, int) or wheel < 1:
        raise SpecError(f"{where} wheel: a wheel number from 1, got {wheel!r}")
    depths = [_finite(f"{where} depth", d) for d in _as_list(entry["depth"], f"{where} depth")]
    lengths = [_positive(f"{where} length", v)
               for v in _as_list(entry["length"], f"{where} length")]
    if len(depths) != len(lengths):
        raise SpecError(f"{where}: {len(depths)} depths but {len(lengths)} lengths (one length "
                        "for each flat size)")
    if any(d < 0 for d in depths):
        raise SpecError(f"{where} depth: must be >= 0 m")
    position = _finite(f"{where} position", entry.get("position", 0.0))
    crib = entry.get("crib")
    if crib is not None:
        if "position" in entry:
            raise SpecError(f"{where}: give its position or its crib, not both")
        if isinstance(crib, bool) or not isinstance(crib, int) or not 1 <= crib <= MAX_CRIBS:
            raise SpecError(f"{where} crib: a crib number 1 to {MAX_CRIBS}, got {crib!r}")
    return [Flat(wheel, d, v, position, crib) for d, v in zip(depths, lengths)]


def wheel_circumference(loaded: LoadedFmu, start: dict) -> float:
    """2 pi R of the train's wheels (every car's `vehicle.wheelRadius`, which must agree)."""
    radii = set()
    for name, variable in loaded.variables.items():
        if name.endswith("vehicle.wheelRadius"):
            radii.add(float(start.get(name, variable.start)))
    if len(radii) != 1:
        raise SpecError(f"the cars' wheel radii differ ({sorted(radii)} m): place the flats by "
                        "their position, not by a crib")
    return 2.0 * math.pi * radii.pop()


def place_flats(spec: WildSpec, train: Train, gauges: list, circumference: float):
    """Gives every flat placed by `crib` its rolled distance s_0: in pure rolling wheel j has
    rolled s = x - x_j(0), so its leading edge touches at x_j(0) + s_0 + n 2 pi R; s_0 is
    chosen in [0, 2 pi R) so that one touch is `STRIKE_PAST_GAUGE` past the crib's first
    gauge (and, the flat going round, every 2 pi R before and after)."""
    for sizes in spec.flats:
        for flat in sizes:
            if flat.crib is None:
                continue
            if flat.crib > spec.cribs:
                raise SpecError(f"[[flat]] crib {flat.crib}: the detector has {spec.cribs} cribs")
            touch = gauges[flat.crib - 1][0] + STRIKE_PAST_GAUGE
            flat.position = (touch - train.positions[flat.wheel - 1]) % circumference


# ---------------------------------------------------------------------------------------------
# The train and the detector.


@dataclass
class Train:
    """What the FMU says of its train at t = 0: every wheel's position and static load."""

    positions: list  # m, front first
    static_loads: list  # N

    @property
    def wheels(self) -> int:
        return len(self.positions)


def wheel_count(loaded: LoadedFmu) -> int:
    count = 0
    while f"wheel[{count + 1}].position" in loaded.variables:
        count += 1
    return count


def read_train(loaded: LoadedFmu, start: dict, step: float) -> Train:
    """Initializes the FMU with `start` and reads every wheel's position and static load."""
    count = wheel_count(loaded)
    missing = [n for n in ("detector.cribCount", "detector[1].load", "wheel[1].staticLoad")
               if n not in loaded.variables]
    if count == 0 or missing:
        raise SpecError("the FMU has no detector or no wheel[j].position / staticLoad outputs: "
                        "use an FMU with a track (VehicleTrack, WagonTrack, a consist FMU)")
    names = [f"wheel[{j}].{f}" for f in ("position", "staticLoad") for j in range(1, count + 1)]
    run = loaded.run(start, step, step, names)
    first = run.values[0]
    return Train(list(first[:count]), list(first[count:]))


def first_crib_start(position: float) -> float:
    """The sleeper at which the first crib starts: the one nearest `position` (the FMU's)."""
    return round(position / SLEEPER_SPACING) * SLEEPER_SPACING


def crib_gauges(position: float, cribs: int, gauge_offset: float) -> list:
    """The gauges (a, b) of every crib on the line."""
    start = first_crib_start(position)
    offset = gauge_offset * SLEEPER_SPACING
    return [(start + c * SLEEPER_SPACING + offset, start + (c + 1) * SLEEPER_SPACING - offset)
            for c in range(cribs)]


def attribute(positions: np.ndarray, readings: np.ndarray, gauges: list) -> list:
    """Each wheel's readings: at each sample and crib, the reading belongs to the wheel
    between that crib's gauges (the only wheel the crib weighs); a crib with no wheel between
    its gauges reads only the rail's inertia and is given to nobody. `positions` is
    (wheels, samples), `readings` (cribs, samples); returns a list of arrays, one per wheel."""
    per_wheel = [[] for _ in range(positions.shape[0])]
    for c, (a, b) in enumerate(gauges):
        between = (positions > a) & (positions < b)
        for j in range(positions.shape[0]):
            per_wheel[j].append(readings[c][between[j]])
    return [np.concatenate(r) if r else np.empty(0) for r in per_wheel]


def summarize_wheels(per_wheel: list, train: Train, alarms: dict) -> list:
    """Per wheel: samples read, peak and mean reading, dynamic ratio, alarms crossed."""
    rows = []
    for j, readings in enumerate(per_wheel):
        load = train.static_loads[j]
        if readings.size:
            peak, mean = float(readings.max()), float(readings.mean())
        else:
            peak = mean = math.nan
        crossed = [name for name, level in alarms.items() if peak > level]
        rows.append({"wheel": j + 1, "samples": int(readings.size), "static_load": load,
                     "peak": peak, "mean": mean, "dynamic_ratio": peak / load,
                     "alarms": "; ".join(crossed)})
    return rows


def pass_start(spec: WildSpec, speed_kmh: float, size: int, position: float,
               flat_depths: list) -> dict:
    """The start values of a pass: the spec's, the speed, the detector and its flats; every
    other flat slot of the FMU (`flat_depths`, the names of their depths) gets depth 0, so
    the wheels the spec gives no flat are perfect whatever the FMU's defaults are."""
    start = dict(spec.start)
    start.update({name: 0.0 for name in flat_depths})
    start.update({"speed": speed_kmh * KMH, "detector.position": position,
                  "detector.cribCount": spec.cribs, "detector.gaugeOffset": spec.gauge_offset})
    slots: dict = {}
    for sizes in spec.flats:
        flat = sizes[min(size, len(sizes) - 1)]
        slot = slots[flat.wheel] = slots.get(flat.wheel, 0) + 1
        prefix = f"wheel[{flat.wheel}].flat[{slot}]."
        start.update({prefix + "depth": flat.depth, prefix + "length": flat.length,
                      prefix + "position": flat.position})
    return start


def run_pass(fmu_bytes: bytes, sha256: str, start: dict, stop_time: float, step: float,
             wheels: int, cribs: int, gauges: list, train: Train, alarms: dict) -> dict:
    """The Dask task of one pass: runs it and summarizes it per wheel. Raises CaseError."""
    from .fmu import capture_fmu_log
    from .sweep import run_history

    capture_fmu_log(True)  # a Dask worker process runs railvti's tasks only
    names = ([f"wheel[{j}].position" for j in range(1, wheels + 1)]
             + [f"detector[{c}].load" for c in range(1, cribs + 1)])
    run = run_history(fmu_bytes, sha256, start, stop_time, step, names)
    positions = run.values[:, :wheels].T
    readings = run.values[:, wheels:].T
    per_wheel = attribute(positions, readings, gauges)
    return {"rows": summarize_wheels(per_wheel, train, alarms), "end_time": float(run.times[-1])}


# ---------------------------------------------------------------------------------------------
# The command.


@dataclass
class WildResult:
    rows: list  # one per pass and wheel
    passes: int
    csv: Path
    parquet: Path
    figures: list


def run_wild(spec: WildSpec, out, scheduler=None, workers=None, progress=True,
             log=print) -> WildResult:
    from .sweep import run_on_dask

    out = Path(out)
    if not spec.fmu.is_file():
        raise SpecError(f"{spec.fmu}: no such FMU")
    fmu_bytes = spec.fmu.read_bytes()
    sha256 = digest(fmu_bytes)
    with tempfile.TemporaryDirectory(prefix="railvti-wild-") as scratch:
        loaded = LoadedFmu.from_path(spec.fmu, scratch)
        step = spec.step or loaded.default_step
        if step is None:
            raise SpecError("give step: the FMU has no default experiment")
        wheels = wheel_count(loaded)
        flat_depths = [n for n in loaded.variables if ".flat[" in n and n.endswith("].depth")]
        for sizes in spec.flats:
            if sizes[0].wheel > wheels:
                raise SpecError(f"[[flat]] wheel {sizes[0].wheel}: the FMU's train has "
                                f"{wheels} wheels")
        try:
            loaded.check_names(spec.start, [])
            train = read_train(loaded, spec.start, step)
        except ValueError as error:
            raise SpecError(f"{spec.fmu}: {error}") from None
        except CaseError as error:
            raise SpecError(f"{spec.fmu}: {error}") from None
    front, last = max(train.positions), min(train.positions)
    position = spec.position if spec.position is not None else front + 3.0
    gauges = crib_gauges(position, spec.cribs, spec.gauge_offset)
    if gauges[0][0] <= front:
        raise SpecError(f"[detector] position {position} m: the first crib must lie ahead of "
                        f"the front wheel at {front:.3f} m")
    end = first_crib_start(position) + spec.cribs * SLEEPER_SPACING
    if any(f.crib is not None for sizes in spec.flats for f in sizes):
        place_flats(spec, train, gauges, wheel_circumference(loaded, spec.start))
    calls, passes = [], spec.passes()
    for speed_kmh, size in passes:
        # The whole train passes: the last wheel runs `margin` past the last crib.
        stop_time = (end + spec.margin - last) / (speed_kmh * KMH)
        start = pass_start(spec, speed_kmh, size, position, flat_depths)
        calls.append((start, stop_time, step, wheels, spec.cribs, gauges, train, spec.alarms))
    try:
        loaded.check_names(list(calls[0][0]), [])
    except ValueError as error:
        raise SpecError(f"{spec.fmu}: {error} (at most 3 flats a wheel)") from None
    log(f"{len(passes)} passes of {wheels} wheels over {spec.cribs} cribs from "
        f"{first_crib_start(position):g} m, step {step:g} s")
    rows = []
    for index, record in run_on_dask(run_pass, fmu_bytes, sha256, calls, scheduler, workers,
                                     progress, log):
        if record.get("status") == "error":
            raise SpecError(f"pass {index + 1}: {record['error']}")
        speed_kmh, size = passes[index]
        for row in record["rows"]:
            flats = [f for sizes in spec.flats
                     for f in [sizes[min(size, len(sizes) - 1)]] if f.wheel == row["wheel"]]
            rows.append({"pass": index + 1, "speed_kmh": speed_kmh,
                         "flat_depth": sum(f.depth for f in flats),
                         "flat_length": sum(f.length for f in flats), **row})
    rows.sort(key=lambda r: (r["pass"], r["wheel"]))
    out.mkdir(parents=True, exist_ok=True)
    (out / "wild.toml").write_text(spec.source)
    table = pa.table({k: [r[k] for r in rows] for k in rows[0]})
    csv, parquet = out / "wild.csv", out / "wild.parquet"
    pa_csv.write_csv(table, csv)
    pq.write_table(table, parquet)
    from . import plot

    figures = plot.save(plot.wild(rows, spec.alarms, train), out / "wild")
    return WildResult(rows, len(passes), csv, parquet, figures)


def table_text(rows: list) -> str:
    """The per-wheel table in kN, one block per pass."""
    lines = []
    header = (f"{'pass':>4} {'km/h':>6} {'wheel':>5} {'flat mm':>7} {'static kN':>9} "
              f"{'peak kN':>8} {'mean kN':>8} {'ratio':>6}  alarms")
    lines.append(header)
    for r in rows:
        flat = f"{r['flat_depth'] * 1e3:g}" if r["flat_depth"] else "-"
        lines.append(f"{r['pass']:>4} {r['speed_kmh']:>6g} {r['wheel']:>5} {flat:>7} "
                     f"{r['static_load'] / 1e3:>9.2f} {r['peak'] / 1e3:>8.2f} "
                     f"{r['mean'] / 1e3:>8.2f} {r['dynamic_ratio']:>6.3f}  "
                     f"{r['alarms'] or '-'}")
    return "\n".join(lines)
