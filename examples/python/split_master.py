"""A co-simulation master for Vehicle.fmu + Track.fmu, written on fmpy's FMU2Slave.

Copy this file to couple the two halves of the vehicle-track model (or to replace one of them
by a model of your own with the same interface). It needs only fmpy and numpy::

    python examples/python/split_master.py [FMU_DIR]  # S4 with every scheme, vs VehicleTrack.fmu

FMU_DIR is the folder holding Vehicle.fmu, Track.fmu and VehicleTrack.fmu; without it, the
target/fmu folder of the repository this file sits in (where `cargo run --release -p fmu-build
-- package` writes them). It runs from any working directory.

The coupling (one wheel j = 1, 2 each; Vehicle leads the exchange):

    Vehicle.fmu  --wheel[j].treadDisplacement, wheel[j].position-->  Track.fmu
    Vehicle.fmu  <---------------wheel[j].contactForce--------------  Track.fmu
    speed        --> both (and their first derivative when the speed changes)

The contact force is a stiff function of the tread displacement (the Hertz spring, about
1.5 GN/m at the static load, is stiffer than anything else in the model), so how the exchanged
signals are extrapolated inside a communication step decides the accuracy. Three schemes:

``recommended``  Gauss-Seidel, vehicle first, with interpolated inputs:
    1. read Track's contact force F_n and its rate dF/dt (fmi2GetRealOutputDerivatives) and give
       both to Vehicle (value + first derivative, fmi2SetRealInputDerivatives): the vehicle sees
       the force extrapolated linearly over the step instead of held;
    2. step Vehicle to t_n+1 (new tread u_n+1);
    3. give Track the OLD tread u_n with first derivative (u_n+1 - u_n)/h, i.e. the vehicle's
       tread interpolated linearly across the step, and the OLD position x_n (Track moves the
       wheel itself with the speed inside the step); step Track;
    4. set Track's tread and position inputs to the vehicle's values at t_n+1 so that its
       contact-force output (direct feedthrough) is the force at t_n+1.
``gauss-seidel`` Plain Gauss-Seidel: Vehicle with the force F_n held, then Track with the new
    tread u_n+1 held (position x_n, moved by Track with the speed).
``jacobi``       Both step from the values exchanged at t_n, held (u_n and F_n).
``iterative``    Strong coupling: the step is repeated from FMU states saved at t_n
    (fmi2GetFMUstate / fmi2SetFMUstate) until the end forces P_n+1 and treads u_n+1 agree:
    1. Vehicle steps with its force input along the quadratic through F_n-1, F_n and the
       current guess P_n+1 (value, first and second derivative at t_n; on the first step the
       line through F_n and P_n+1); its end tread u_n+1 and end tread rate are read;
    2. Track steps with its tread input along the quadratic through u_n and u_n+1 with the
       vehicle's end tread rate as slope at t_n+1 (the tread holds the flat's shape, which
       three communication points do not resolve at coarse steps); with the end tread and
       position set, its force output is the response G(P_n+1);
    3. quasi-Newton per wheel, P <- P + (G - P) / (1 - a), a ~ dG/dP: the secant of the last
       two iterates, or before that Track's contact stiffness dP/du
       (fmi2GetDirectionalDerivative) times the vehicle's compliance du/dP estimated from
       earlier iterates;
    until |G - P| < 1e-6 x static load and the tread moved by less than what changes the
    static contact force by as much; more than 20 iterations raise an error.

At the paper's step of 78 us the peak front contact force of scenario S4 comes out about 8 %
too high with Jacobi, a few per cent too low with plain Gauss-Seidel, within a few tenths of
a per cent with the recommended scheme, and within a few thousandths of a per cent with the
iterative one, at about two Vehicle and two Track steps per communication step (run this
file for the numbers on your machine).

Initialization (both FMUs from the same dictionary of start values; each takes the names it
has): Vehicle is initialized first, its calculated parameter wheel[j].staticLoad is given to
Track before Track leaves initialization mode, and Track's position and tread inputs are the
vehicle's initial outputs. The tread input at Track's fmi2ExitInitializationMode is Track's
equilibrium datum: any constant offset between the two datums cancels. Finally Vehicle's
contact-force inputs are Track's initial contact forces.
"""

from __future__ import annotations

import shutil
import sys
import tempfile
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

# One pass per communication step; the iterative scheme repeats steps from saved FMU states.
EXPLICIT_SCHEMES = ("recommended", "gauss-seidel", "jacobi")
SCHEMES = EXPLICIT_SCHEMES + ("iterative",)

# The iterative scheme: iteration cap and force tolerance (fraction of the static wheel load).
MAX_ITERATIONS = 20
FORCE_TOLERANCE = 1e-6

# A speed profile: time -> (speed in m/s, its time derivative in m/s^2). None = the start
# value "speed" (default: the FMUs' own), held for the whole run.
SpeedProfile = Callable[[float], tuple[float, float]]

WHEELS = (1, 2)


def wheel(j: int, field: str) -> str:
    return f"wheel[{j}].{field}"


@dataclass
class Run:
    """Communication-point histories; per-wheel arrays have shape (len(time), 2), column 0 =
    front wheel (wheel[1]), column 1 = rear wheel (wheel[2])."""

    time: np.ndarray
    contact_force: np.ndarray  # N
    bearing_force: np.ndarray  # N
    position: np.ndarray  # m
    flat_depth: np.ndarray  # m
    # Iterative scheme only: fixed-point iterations of each communication step.
    iterations: np.ndarray | None = None


class Slave:
    """An FMU2Slave plus name-based access (value references looked up once)."""

    def __init__(self, fmu_path, instance_name: str):
        self.fmu_path = str(fmu_path)
        self.md = read_model_description(self.fmu_path)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.unzip_dir = extract(self.fmu_path, tempfile.mkdtemp(prefix=f"{instance_name}_"))
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.unzip_dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        self.fmu.instantiate()

    def vr(self, names):
        return [self.vars[n].valueReference for n in names]

    def has(self, name: str) -> bool:
        return name in self.vars

    def set_start_values(self, values: Mapping[str, float]):
        """Set the start values this FMU declares (others belong to the other FMU)."""
        for name, value in values.items():
            var = self.vars.get(name)
            if var is None:
                continue
            if var.type in ("Integer", "Enumeration"):  # enumerations are set as Integers
                self.fmu.setInteger([var.valueReference], [int(value)])
            elif var.type == "Real":
                self.fmu.setReal([var.valueReference], [float(value)])
            else:
                raise TypeError(f"{name}: {var.type} start values are not handled here")

    def close(self):
        try:
            self.fmu.terminate()
        finally:
            self.fmu.freeInstance()
            shutil.rmtree(self.unzip_dir, ignore_errors=True)


def _initial_speed(start_values: Mapping[str, float], speed: SpeedProfile | None):
    values = dict(start_values)
    if speed is not None:
        values["speed"] = speed(0.0)[0]
    return values


def _step_times(stop_time: float, step: float) -> np.ndarray:
    """Communication points 0, h, 2h, ... computed as n*h (never accumulated, so that every
    FMU sees the same times), plus stop_time itself when it is not a whole number of steps: the
    last step is then shortened, as fmpy.simulate_fmu does."""
    if not (step > 0 and stop_time > 0):
        raise ValueError(f"need step > 0 and stop_time > 0, got {step}, {stop_time}")
    n = int(np.floor(stop_time / step + 1e-9))
    times = np.arange(n + 1) * step
    if stop_time - times[-1] > 1e-9 * step:
        times = np.append(times, stop_time)
    return times


def _quadratic(past, now, end, h):
    """First and second derivative at t of the quadratic through (t - h_prev, past),
    (t, now), (t + h, end); past = (value, h_prev) or None for the line through now and end."""
    ahead = (end - now) / h
    if past is None:
        return ahead, 0.0
    value, h_prev = past
    behind = (now - value) / h_prev
    second = 2 * (ahead - behind) / (h + h_prev)
    return ahead - 0.5 * second * h, second


def _end_slope_quadratic(now, end, end_rate, h):
    """First and second derivative at t of the quadratic with value now at t, end at t + h and
    slope end_rate at t + h."""
    mean_slope = (end - now) / h
    second = 2 * (end_rate - mean_slope) / h
    return mean_slope - 0.5 * second * h, second


class IterativeCoupling:
    """The iterative scheme (module docstring): what it keeps between steps, and one step."""

    # dG/dP is physically <= 0 (more force lifts the wheel, which lowers the force): a positive
    # secant is noise or a contact transition and falls back to a plain fixed-point update;
    # the lower bound keeps a noisy secant from freezing the update.
    SLOPE_RANGE = (-10.0, 0.0)

    def __init__(self, v, t, refs, static_loads, tread_offset):
        self.v, self.t = v, t
        self.r = refs
        self.force_tol = [FORCE_TOLERANCE * w for w in static_loads]
        self.tread_offset = tread_offset
        self.previous = None  # (forces at the point before t, length of that step)
        self.compliance = [None, None]  # vehicle's du_end/dP_end per wheel (m/N)
        self.tread_tol = None  # m, from Track's contact stiffness at the static state
        self.iterations = []

    def _stiffness(self):
        # P_j depends on u_j only (ModelStructure): one seed of ones gives both diagonal entries.
        return self.t.getDirectionalDerivative(self.r["t_force"], self.r["t_tread"], [1.0, 1.0])

    def step(self, tn, h, speed):
        """Advance both FMUs over [tn, tn + h]; speed = (v, dv/dt) or None (held)."""
        v, t, r, off = self.v, self.t, self.r, self.tread_offset
        first = [1, 1]
        force_now = t.getReal(r["t_force"])  # Track's inputs hold u_n, x_n: its output is F_n
        tread_now = v.getReal(r["v_tread"])
        pos_now = v.getReal(r["v_pos"])
        if self.tread_tol is None:
            k = self._stiffness()
            if not all(x > 0 for x in k):
                raise RuntimeError(f"iterative coupling: no contact stiffness at the start ({k})")
            self.tread_tol = [tol / kj for tol, kj in zip(self.force_tol, k)]
        # Predictor: the force extrapolated with Track's force rate, never below zero.
        rate = t.getRealOutputDerivatives(r["t_force"], first)
        force = [max(0.0, f + h * d) for f, d in zip(force_now, rate)]
        v_state, t_state = v.getFMUstate(), t.getFMUstate()
        try:
            last = None  # (force given, tread obtained, force returned)
            for iteration in range(MAX_ITERATIONS):
                if iteration > 0:
                    v.setFMUstate(v_state)
                    t.setFMUstate(t_state)
                # Every input with its derivatives each iteration: nothing is left to what the
                # restored state happens to hold.
                if speed is not None:
                    for fmu, ref in ((v, r["v_speed"]), (t, r["t_speed"])):
                        fmu.setReal(ref, [speed[0]])
                        fmu.setRealInputDerivatives(ref, [1], [speed[1]])
                        fmu.setRealInputDerivatives(ref, [2], [0.0])
                d = [
                    _quadratic(
                        None if self.previous is None else (self.previous[0][j], self.previous[1]),
                        force_now[j], force[j], h,
                    )
                    for j in range(2)
                ]
                v.setReal(r["v_force"], force_now)
                v.setRealInputDerivatives(r["v_force"], first, [x[0] for x in d])
                v.setRealInputDerivatives(r["v_force"], [2, 2], [x[1] for x in d])
                v.doStep(tn, h, noSetFMUStatePriorToCurrentPoint=False)
                tread = v.getReal(r["v_tread"])
                tread_rate = v.getRealOutputDerivatives(r["v_tread"], first)
                pos_end = v.getReal(r["v_pos"])

                d = [
                    _end_slope_quadratic(tread_now[j], tread[j], tread_rate[j], h)
                    for j in range(2)
                ]
                t.setReal(r["t_tread"], [u + off for u in tread_now])
                t.setRealInputDerivatives(r["t_tread"], first, [x[0] for x in d])
                t.setRealInputDerivatives(r["t_tread"], [2, 2], [x[1] for x in d])
                t.setReal(r["t_pos"], pos_now)  # Track moves the wheels with the speed
                t.doStep(tn, h, noSetFMUStatePriorToCurrentPoint=False)
                t.setReal(r["t_tread"], [u + off for u in tread])
                t.setReal(r["t_pos"], pos_end)
                response = t.getReal(r["t_force"])

                residual = [g - p for g, p in zip(response, force)]
                if last is not None:
                    tread_change = [a - b for a, b in zip(tread, last[1])]
                else:  # the change the correction would bring, once a compliance is known
                    tread_change = [
                        float("inf") if c is None else c * res
                        for c, res in zip(self.compliance, residual)
                    ]
                if all(
                    abs(residual[j]) <= self.force_tol[j]
                    and abs(tread_change[j]) <= self.tread_tol[j]
                    for j in range(2)
                ):
                    # The exchange at the new point is the track's force.
                    v.setReal(r["v_force"], response)
                    self.previous = (force_now, h)
                    self.iterations.append(iteration + 1)
                    return

                stiffness = self._stiffness()
                new_force = list(force)
                for j in range(2):
                    slope = None
                    if last is not None:
                        change = force[j] - last[0][j]
                        if abs(change) > 1e-9 * self.force_tol[j]:  # below: round-off
                            self.compliance[j] = (tread[j] - last[1][j]) / change
                            slope = (response[j] - last[2][j]) / change
                    if slope is None:
                        c = self.compliance[j]
                        slope = stiffness[j] * (0.0 if c is None else c)
                    if not np.isfinite(slope):
                        slope = 0.0
                    slope = min(max(slope, self.SLOPE_RANGE[0]), self.SLOPE_RANGE[1])
                    # With slope <= 0 this lies between the force given and the one returned.
                    new_force[j] = force[j] + residual[j] / (1.0 - slope)
                last = (force, tread, response)
                force = new_force
            raise RuntimeError(
                f"iterative coupling: no convergence in {MAX_ITERATIONS} iterations on "
                f"[{tn}, {tn + h}] s: end-force residuals {residual} N, tolerance "
                f"{self.force_tol} N"
            )
        finally:
            v.freeFMUstate(v_state)
            t.freeFMUstate(t_state)


def run_split(
    vehicle_fmu,
    track_fmu,
    start_values: Mapping[str, float],
    stop_time: float,
    step: float,
    scheme: str = "recommended",
    speed: SpeedProfile | None = None,
    tread_offset: float = 0.0,
    refresh_track_inputs: bool = True,
) -> Run:
    """Co-simulate Vehicle.fmu and Track.fmu with a fixed communication step.

    start_values: name -> value for either FMU (parameters, the "speed" input); each FMU takes
        the names it declares.
    scheme: one of SCHEMES (see the module docstring).
    speed: optional profile t -> (v, dv/dt); set (value and first derivative) on both FMUs at
        the start of every step. The wheels of both FMUs then move with x(t) = x_n + v tau +
        a tau^2 / 2 inside a step.
    tread_offset: a constant added to every tread displacement given to Track, from
        initialization on. Track takes its datum from the tread at initialization, so any
        offset must leave the result unchanged (a check that the datum is handled, and what a
        vehicle model measuring from another reference would do).
    refresh_track_inputs: after each step, set Track's tread and position to the vehicle's
        new values before reading its contact force (step 4 of the recommended scheme). With
        False the force is read as Track left it: evaluated with the inputs extrapolated to
        the step's end (FMI.md "Inputs across a step"), which for the recommended scheme are
        the same values.
    """
    if scheme not in SCHEMES:
        raise ValueError(f"scheme {scheme!r} is not one of {SCHEMES}")
    times = _step_times(stop_time, step)
    values = _initial_speed(start_values, speed)

    vehicle = Slave(vehicle_fmu, "vehicle")
    try:
        track = Slave(track_fmu, "track")
    except Exception:
        vehicle.close()
        raise
    try:
        v, t = vehicle.fmu, track.fmu
        # Value references of the exchanged signals, wheels 1 and 2 in order.
        v_force = vehicle.vr([wheel(j, "contactForce") for j in WHEELS])
        v_tread = vehicle.vr([wheel(j, "treadDisplacement") for j in WHEELS])
        v_pos = vehicle.vr([wheel(j, "position") for j in WHEELS])
        v_bearing = vehicle.vr([wheel(j, "bearingForce") for j in WHEELS])
        v_depth = vehicle.vr([wheel(j, "flatDepth") for j in WHEELS])
        v_load = vehicle.vr([wheel(j, "staticLoad") for j in WHEELS])
        v_speed = vehicle.vr(["speed"])
        t_force = track.vr([wheel(j, "contactForce") for j in WHEELS])
        t_tread = track.vr([wheel(j, "treadDisplacement") for j in WHEELS])
        t_pos = track.vr([wheel(j, "position") for j in WHEELS])
        t_load = track.vr([wheel(j, "staticLoad") for j in WHEELS])
        t_speed = track.vr(["speed"])
        first = [1, 1]

        # ---- initialization -------------------------------------------------------------
        for s in (vehicle, track):
            s.fmu.setupExperiment(startTime=0.0, stopTime=float(times[-1]))
            s.set_start_values(values)
        v.enterInitializationMode()
        v.exitInitializationMode()
        # Track's static equilibrium is computed under the vehicle's static wheel loads, at the
        # vehicle's wheel positions, with the vehicle's tread as datum.
        static_loads = v.getReal(v_load)
        t.setReal(t_load, static_loads)
        t.enterInitializationMode()
        t.setReal(t_pos, v.getReal(v_pos))
        t.setReal(t_tread, [u + tread_offset for u in v.getReal(v_tread)])
        t.exitInitializationMode()
        v.setReal(v_force, t.getReal(t_force))
        strong = None
        if scheme == "iterative":
            refs = dict(
                v_force=v_force, v_tread=v_tread, v_pos=v_pos, v_speed=v_speed,
                t_force=t_force, t_tread=t_tread, t_pos=t_pos, t_speed=t_speed,
            )
            strong = IterativeCoupling(v, t, refs, static_loads, tread_offset)

        def record():
            return (
                t.getReal(t_force),
                v.getReal(v_bearing),
                v.getReal(v_pos),
                v.getReal(v_depth),
            )

        rows = [record()]
        for n in range(len(times) - 1):
            tn = float(times[n])
            h = float(times[n + 1]) - tn
            if strong is not None:
                # Leaves Track's inputs at the end tread and positions, like the code below.
                strong.step(tn, h, None if speed is None else speed(tn))
                rows.append(record())
                continue
            if speed is not None:
                vel, acc = speed(tn)
                for fmu, ref in ((v, v_speed), (t, t_speed)):
                    fmu.setReal(ref, [vel])
                    fmu.setRealInputDerivatives(ref, [1], [acc])
            old_tread = [u + tread_offset for u in v.getReal(v_tread)]
            old_pos = v.getReal(v_pos)
            # Track's inputs hold (tread, position) at t_n here, so its output is F_n.
            force = t.getReal(t_force)

            if scheme == "recommended":
                # The force rate uses Track's state at t_n and the tread rate it was given for
                # the last step.
                force_rate = t.getRealOutputDerivatives(t_force, first)
                v.setReal(v_force, force)
                v.setRealInputDerivatives(v_force, first, force_rate)
                v.doStep(tn, h)
                new_tread = [u + tread_offset for u in v.getReal(v_tread)]
                t.setReal(t_tread, old_tread)
                t.setRealInputDerivatives(
                    t_tread, first, [(b - a) / h for a, b in zip(old_tread, new_tread)]
                )
                t.setReal(t_pos, old_pos)
                t.doStep(tn, h)
            elif scheme == "gauss-seidel":
                v.setReal(v_force, force)
                v.doStep(tn, h)
                new_tread = [u + tread_offset for u in v.getReal(v_tread)]
                t.setReal(t_tread, new_tread)
                t.setReal(t_pos, old_pos)
                t.doStep(tn, h)
            else:  # jacobi: both from the values at t_n
                v.setReal(v_force, force)
                t.setReal(t_tread, old_tread)
                t.setReal(t_pos, old_pos)
                v.doStep(tn, h)
                t.doStep(tn, h)
                new_tread = [u + tread_offset for u in v.getReal(v_tread)]

            # Track's contact force at t_n+1 is its state at t_n+1 with the vehicle's tread and
            # position at t_n+1: refresh the inputs (direct feedthrough) before reading it.
            if refresh_track_inputs:
                t.setReal(t_tread, new_tread)
                t.setReal(t_pos, v.getReal(v_pos))
            rows.append(record())
    finally:
        track.close()
        vehicle.close()
    run = _as_run(times, rows)
    if strong is not None:
        run.iterations = np.array(strong.iterations)
    return run


def run_monolithic(
    vehicle_track_fmu,
    start_values: Mapping[str, float],
    stop_time: float,
    step: float,
    speed: SpeedProfile | None = None,
) -> Run:
    """The same run through VehicleTrack.fmu (vehicle and track in one FMU, integrated together)
    with the same communication step and speed profile: the reference for run_split."""
    times = _step_times(stop_time, step)
    values = _initial_speed(start_values, speed)
    mono = Slave(vehicle_track_fmu, "vehicleTrack")
    try:
        m = mono.fmu
        force = mono.vr([wheel(j, "contactForce") for j in WHEELS])
        bearing = mono.vr([wheel(j, "bearingForce") for j in WHEELS])
        pos = mono.vr([wheel(j, "position") for j in WHEELS])
        depth = mono.vr([wheel(j, "flatDepth") for j in WHEELS])
        speed_ref = mono.vr(["speed"])
        m.setupExperiment(startTime=0.0, stopTime=float(times[-1]))
        mono.set_start_values(values)
        m.enterInitializationMode()
        m.exitInitializationMode()

        def record():
            return m.getReal(force), m.getReal(bearing), m.getReal(pos), m.getReal(depth)

        rows = [record()]
        for n in range(len(times) - 1):
            tn = float(times[n])
            if speed is not None:
                vel, acc = speed(tn)
                m.setReal(speed_ref, [vel])
                m.setRealInputDerivatives(speed_ref, [1], [acc])
            m.doStep(tn, float(times[n + 1]) - tn)
            rows.append(record())
    finally:
        mono.close()
    return _as_run(times, rows)


def _as_run(times, rows) -> Run:
    columns = [np.array([row[i] for row in rows], dtype=float) for i in range(4)]
    return Run(times, *columns)


def peak_error(split: Run, reference: Run, wheel_index: int = 0) -> float:
    """Relative error of the peak contact force of one wheel (0 = front)."""
    a = split.contact_force[:, wheel_index].max()
    b = reference.contact_force[:, wheel_index].max()
    return (a - b) / b


# Scenario S4 of the model contract: Table 1, 27 km/h, a 1 mm x 52.8 mm flat on the front
# wheel at s_0 = 0.5 m, no flat on the rear wheel (the FMUs' default is S1's rear flat).
S4 = {
    "wheel[1].flat[1].depth": 1e-3,
    "wheel[1].flat[1].length": 0.0528,
    "wheel[1].flat[1].position": 0.5,
    "wheel[2].flat[1].depth": 0.0,
    "speed": 7.5,
}
S4_STOP = 0.25


def default_fmu_dir():
    """target/fmu of the repository this file sits in (examples/python/ of it), else the
    working directory (a copy of this file elsewhere)."""
    here = Path(__file__).resolve()
    if len(here.parents) > 2 and (here.parents[2] / "Cargo.toml").is_file():
        return here.parents[2] / "target" / "fmu"
    return Path.cwd()


def main(argv=None):
    fmu_dir = Path(argv[1]) if argv and len(argv) > 1 else default_fmu_dir()
    paths = {name: fmu_dir / f"{name}.fmu" for name in ("Vehicle", "Track", "VehicleTrack")}
    missing = [str(p) for p in paths.values() if not p.is_file()]
    if missing:
        sys.exit(
            "missing " + ", ".join(missing)
            + ": build them with `cargo run --release -p fmu-build -- package`"
        )
    step = 78e-6
    reference = run_monolithic(paths["VehicleTrack"], S4, S4_STOP, step)
    ref_peak = reference.contact_force[:, 0].max()
    print(f"S4, communication step {step * 1e6:.0f} us, peak front contact force")
    print(f"  {'VehicleTrack.fmu':<16s} {ref_peak / 1e3:9.2f} kN")
    for scheme in SCHEMES:
        run = run_split(paths["Vehicle"], paths["Track"], S4, S4_STOP, step, scheme)
        peak = run.contact_force[:, 0].max()
        error = (peak - ref_peak) / ref_peak
        line = f"  {scheme:<16s} {peak / 1e3:9.2f} kN  error {100 * error:+6.3f} %"
        if run.iterations is not None:
            its = run.iterations
            line += f"  ({its.mean():.2f} iterations per step, at most {its.max()})"
        print(line)


if __name__ == "__main__":
    main(sys.argv)
