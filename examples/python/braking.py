"""Couple a third-party brake model to the railvti FMUs: a master on fmpy's FMU2Slave.

    python examples/brake/build.py              # once: target/fmu/BrakeModel.fmu, WagonBrake.fmu
    python examples/python/braking.py           # scenario S5 through VehicleTrack.fmu
    python examples/python/braking.py split     # the same through Vehicle.fmu + Track.fmu
    python examples/python/braking.py wagon     # S5 on a whole wagon: WagonTrack.fmu, 4 axles

Scenario S5 (braking over a flat): S1's vehicle and rear-wheel flat at 70 km/h, the brake
applied at t = 0.5 s, run to standstill and 2 s beyond. It prints the stopping distance and
time and the peak contact force of every passage of the flat with the speed at that peak.

The exchange, each communication step [t, t + h] (brake model first, Gauss-Seidel):

    BrakeModel.fmu  <--wheel[j].contactForce (at t)-------------  VehicleTrack.fmu
    BrakeModel.fmu  --speed, acceleration, wheel[j].slipVelocity-->  VehicleTrack.fmu

1. read the contact forces P_j(t) of the vehicle-track model and give them to the brake model;
2. step the brake model to t + h: it returns v, a and the slip velocities at t + h;
3. give the vehicle-track model the brake model's values at t with, as first derivative, the
   slope to the values at t + h (fmi2SetRealInputDerivatives), so that inside the step the
   speed follows the straight line from v(t) to v(t + h) (it never dips below zero at
   standstill) and the wheels cover the brake model's distance to second order; step it.

The wagon (``wagon``): WagonBrake.fmu, the same brake model on a wagon's four axles (one
cylinder shared by the four wheels, adhesion and wheel-slide protection per wheel), drives
WagonTrack.fmu. Braking moves load forward: the body's inertia at its centre of mass pitches it
onto the leading bogie, and each bogie's own moment onto its leading wheel; the run prints each
wheel's mean contact force in steady braking against the statics of ``braked_loads``.

With Vehicle.fmu + Track.fmu the vehicle-track step is the recommended scheme of
split_master.py; the speed goes to both FMUs, acceleration and slip velocities to Vehicle.fmu
only (the track does not need them). Inputs an FMU does not declare are skipped, so this master
also runs FMUs that only have a `speed` input (no load transfer, pure rolling).
"""

from __future__ import annotations

import sys
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from split_master import WHEELS, Slave, wheel  # noqa: E402

GRAVITY = 9.81

ROOT = Path(__file__).resolve().parents[2]

# S5: S1's vehicle (the FMUs' defaults) with the load-transfer heights of the model contract's
# check case (pivot 0.28 m, bogie centre 0.03 m above the axles) on the default track, which
# travels with the vehicle over the whole stop of some 200 m, and the brake model's defaults
# (demand 1 m/s^2 from t = 0.5 s, cylinder lag 0.5 s, mu = 0.25: the wheels roll throughout).
# The same scenario as `cargo run --release -p fmu-build -- run S5`.
S5_VEHICLE = {"vehicle.pivotHeight": 0.28, "vehicle.bogieCentreHeight": 0.03}
S5_BRAKE = {
    "mass": 19400.0 + 500.0 + 2 * 500.0,  # M_c + M_t + 2 M_w of Table 1
    "initialSpeed": 70 / 3.6,
    "brakeStart": 0.5,
    "demandDeceleration": 1.0,
    "cylinderTimeConstant": 0.5,
    "adhesionCoefficient": 0.25,
}
S5_AFTER_STANDSTILL = 2.0

# S5 on a wagon: the same brake on WagonTrack.fmu's four axles, the load-transfer heights of
# S5 and a body centre of mass 1.8 m above the axles (a loaded hopper), the brake model's mass
# the wagon's share on one rail (M_c + 2 M_t + 4 M_w of the defaults), WagonTrack.fmu's flat
# (S4's, 1 mm x 52.8 mm on wheel 1, the leading wheel).
WAGON_VEHICLE = {
    "vehicle.pivotHeight": 0.28,
    "vehicle.bogieCentreHeight": 0.03,
    "vehicle.centreOfMassHeight": 1.8,
}
WAGON_BRAKE = dict(S5_BRAKE, mass=38800.0 + 2 * 500.0 + 4 * 500.0)

# The wagon's defaults (WagonTrack.fmu's start values) the statics of braked_loads need.
WAGON_DEFAULTS = {
    "vehicle.carBodyMass": 38800.0,
    "vehicle.bogieMass": 500.0,
    "vehicle.wheelMass": 500.0,
    "vehicle.bogieCentreDistance": 12.2,
    "vehicle.frontWheelDistance": 0.625,
    "vehicle.rearWheelDistance": 0.625,
    "vehicle.pivotHeight": 0.0,
    "vehicle.bogieCentreHeight": 0.0,
    "vehicle.centreOfMassHeight": 0.0,
}


def braked_loads(acceleration: float, vehicle: Mapping[str, float]) -> list[float]:
    """The steady wheel loads (N) of a wagon under a constant forward acceleration (m/s^2,
    negative when braking), wheels front to rear, from statics alone (MODEL.md "Wagons and
    trains"): the body's inertia leaves it the moment M_b = -a M_c (h_c - h_p), balanced by
    the secondary forces l_c (F_2,1 - F_2,2) = M_b with F_2,1 + F_2,2 = M_c g; each bogie the
    moment M_a = -a (M_c h_p / 2 + M_t h_t), balanced by its wheels (P_front - P_rear) l = M_a
    over its wheelbase l. `vehicle` holds WagonTrack.fmu's parameters (defaults where absent)."""
    p = {**WAGON_DEFAULTS, **vehicle}
    mass_body, mass_bogie, mass_wheel = (p["vehicle.carBodyMass"], p["vehicle.bogieMass"],
                                         p["vehicle.wheelMass"])
    l_c = 0.5 * p["vehicle.bogieCentreDistance"]
    h_c, h_p, h_t = (p["vehicle.centreOfMassHeight"], p["vehicle.pivotHeight"],
                     p["vehicle.bogieCentreHeight"])
    body_moment = -acceleration * mass_body * (h_c - h_p)
    secondary = [0.5 * mass_body * GRAVITY + body_moment / (2 * l_c),
                 0.5 * mass_body * GRAVITY - body_moment / (2 * l_c)]
    bogie_moment = -acceleration * (0.5 * mass_body * h_p + mass_bogie * h_t)
    transfer = bogie_moment / (p["vehicle.frontWheelDistance"] + p["vehicle.rearWheelDistance"])
    loads = []
    for force in secondary:
        share = 0.5 * (force + mass_bogie * GRAVITY) + mass_wheel * GRAVITY
        loads += [share + transfer, share - transfer]
    return loads


def wheels_of(slave: Slave) -> tuple[int, ...]:
    """The wheels j = 1, 2, ... whose wheel[j].contactForce the FMU declares."""
    count = 0
    while slave.has(wheel(count + 1, "contactForce")):
        count += 1
    return tuple(range(1, count + 1))


@dataclass
class BrakingRun:
    """Communication-point histories; per-wheel arrays have shape (n, wheels), column 0 =
    wheel[1]."""

    time: np.ndarray
    speed: np.ndarray  # brake model's speed (m/s)
    acceleration: np.ndarray  # brake model's acceleration (m/s^2)
    slip: np.ndarray  # brake model's slip velocities (m/s)
    brake_distance: np.ndarray  # brake model's distance (m)
    brake_force: np.ndarray  # brake model's longitudinal rail force over the step ending here
    contact_force: np.ndarray  # vehicle-track model's contact forces (N)
    position: np.ndarray  # wheel positions (m)
    flat_depth: np.ndarray  # defect depth at each contact (m)
    # Contact forces the brake model was given for the step ending at each point (N).
    forces_given: np.ndarray
    stop_time: float | None = None  # first instant with speed 0 (s)
    params: dict[str, float] = field(default_factory=dict)

    def stopping_distance(self) -> float:
        """Front wheel travel from the brake application to standstill (m)."""
        if self.stop_time is None:
            raise ValueError("the run did not reach standstill")
        start = float(np.interp(self.params["brakeStart"], self.time, self.position[:, 0]))
        stop = float(np.interp(self.stop_time, self.time, self.position[:, 0]))
        return stop - start


def flat_passages(run: BrakingRun, wheel_index: int) -> list[dict]:
    """Peak contact force of each passage of a flat on one wheel: a passage runs from the
    instant the flat reaches the contact to the next such instant (or the end)."""
    on = run.flat_depth[:, wheel_index] > 0.0
    starts = np.flatnonzero(on[1:] & ~on[:-1]) + 1
    if on[0]:
        starts = np.insert(starts, 0, 0)
    passages = []
    for k, begin in enumerate(starts):
        end = starts[k + 1] if k + 1 < len(starts) else len(run.time)
        i = begin + int(np.argmax(run.contact_force[begin:end, wheel_index]))
        passages.append(
            dict(time=float(run.time[i]), speed=float(run.speed[i]),
                 peak=float(run.contact_force[i, wheel_index]),
                 position=float(run.position[i, wheel_index]))
        )
    return passages


class MonolithicSide:
    """VehicleTrack.fmu (or WagonTrack.fmu, or any FMU with a track and wheels) as the
    vehicle-track model."""

    def __init__(self, fmu_path, start_values: Mapping[str, float], stop_time: float):
        self.s = Slave(fmu_path, "vehicleTrack")
        f = self.s.fmu
        self.wheels = wheels_of(self.s)
        self.force = self.s.vr([wheel(j, "contactForce") for j in self.wheels])
        self.pos = self.s.vr([wheel(j, "position") for j in self.wheels])
        self.depth = self.s.vr([wheel(j, "flatDepth") for j in self.wheels])
        self.motion = MotionInputs(self.s)
        f.setupExperiment(startTime=0.0, stopTime=stop_time)
        self.s.set_start_values(start_values)
        f.enterInitializationMode()
        f.exitInitializationMode()

    def contact_forces(self):
        return self.s.fmu.getReal(self.force)

    def step(self, tn, h, now, end):
        self.motion.set(now, end, h)
        self.s.fmu.doStep(tn, h)

    def record(self):
        f = self.s.fmu
        return f.getReal(self.force), f.getReal(self.pos), f.getReal(self.depth)

    def close(self):
        self.s.close()


class SplitSide:
    """Vehicle.fmu + Track.fmu (the recommended scheme of split_master.py) as the model."""

    def __init__(self, vehicle_fmu, track_fmu, start_values, stop_time: float):
        self.v = Slave(vehicle_fmu, "vehicle")
        try:
            self.t = Slave(track_fmu, "track")
        except Exception:
            self.v.close()
            raise
        v, t = self.v.fmu, self.t.fmu
        self.wheels = WHEELS
        self.v_force = self.v.vr([wheel(j, "contactForce") for j in WHEELS])
        self.v_tread = self.v.vr([wheel(j, "treadDisplacement") for j in WHEELS])
        self.v_pos = self.v.vr([wheel(j, "position") for j in WHEELS])
        self.v_depth = self.v.vr([wheel(j, "flatDepth") for j in WHEELS])
        self.t_force = self.t.vr([wheel(j, "contactForce") for j in WHEELS])
        self.t_tread = self.t.vr([wheel(j, "treadDisplacement") for j in WHEELS])
        self.t_pos = self.t.vr([wheel(j, "position") for j in WHEELS])
        self.motion = MotionInputs(self.v)
        self.track_speed = MotionInputs(self.t)  # Track has `speed` only
        for s in (self.v, self.t):
            s.fmu.setupExperiment(startTime=0.0, stopTime=stop_time)
            s.set_start_values(start_values)
        v.enterInitializationMode()
        v.exitInitializationMode()
        t.setReal(self.t.vr([wheel(j, "staticLoad") for j in WHEELS]),
                  v.getReal(self.v.vr([wheel(j, "staticLoad") for j in WHEELS])))
        t.enterInitializationMode()
        t.setReal(self.t_pos, v.getReal(self.v_pos))
        t.setReal(self.t_tread, v.getReal(self.v_tread))
        t.exitInitializationMode()
        v.setReal(self.v_force, t.getReal(self.t_force))

    def contact_forces(self):
        return self.t.fmu.getReal(self.t_force)

    def step(self, tn, h, now, end):
        v, t = self.v.fmu, self.t.fmu
        first = [1, 1]
        self.motion.set(now, end, h)
        self.track_speed.set(now, end, h)
        old_tread = v.getReal(self.v_tread)
        old_pos = v.getReal(self.v_pos)
        force = t.getReal(self.t_force)
        force_rate = t.getRealOutputDerivatives(self.t_force, first)
        v.setReal(self.v_force, force)
        v.setRealInputDerivatives(self.v_force, first, force_rate)
        v.doStep(tn, h)
        new_tread = v.getReal(self.v_tread)
        t.setReal(self.t_tread, old_tread)
        t.setRealInputDerivatives(self.t_tread, first,
                                  [(b - a) / h for a, b in zip(old_tread, new_tread)])
        t.setReal(self.t_pos, old_pos)
        t.doStep(tn, h)
        t.setReal(self.t_tread, new_tread)
        t.setReal(self.t_pos, v.getReal(self.v_pos))

    def record(self):
        v = self.v.fmu
        return self.contact_forces(), v.getReal(self.v_pos), v.getReal(self.v_depth)

    def close(self):
        try:
            self.t.close()
        finally:
            self.v.close()


class MotionInputs:
    """speed, acceleration and wheel[j].slipVelocity of one FMU (those it declares): the value
    at t and, as first derivative, the slope to the value at t + h."""

    def __init__(self, slave: Slave):
        names = motion_names(wheels_of(slave) or WHEELS)
        self.index = [i for i, n in enumerate(names) if slave.has(n)]
        self.vr = slave.vr([names[i] for i in self.index])
        self.fmu = slave.fmu

    def set(self, now, end, h):
        values = [now[i] for i in self.index]
        slopes = [(end[i] - now[i]) / h for i in self.index]
        if self.index and self.index[0] == 0 and end[0] <= 0.0 < now[0]:
            # Standstill at t + h: the FMU evaluates the line at its own (t + h) - t, which may
            # differ from h in the last bit; aim a hair above zero so that no round-off makes
            # the speed negative (the next step starts from 0 exactly).
            slopes[0] = -now[0] * (1.0 - 1e-9) / h
        self.fmu.setReal(self.vr, values)
        self.fmu.setRealInputDerivatives(self.vr, [1] * len(self.vr), slopes)


def motion_names(wheels) -> list[str]:
    """The brake model's outputs in the order the masters exchange them."""
    return ["speed", "acceleration"] + [wheel(j, "slipVelocity") for j in wheels]


def run_braking(side, brake_fmu, brake_params: Mapping[str, float], step: float,
                stop_time: float, after_standstill: float | None = S5_AFTER_STANDSTILL
                ) -> BrakingRun:
    """Co-simulate the brake model with `side` (MonolithicSide or SplitSide, already
    initialized) at the communication step `step` until `stop_time`, or `after_standstill`
    seconds after the speed reached zero."""
    brake = Slave(brake_fmu, "brake")
    try:
        b = brake.fmu
        if wheels_of(brake) != side.wheels:
            raise ValueError(f"the brake model {brake_fmu} acts on {len(wheels_of(brake))} "
                             f"wheels, the vehicle has {len(side.wheels)}")
        b_force = brake.vr([wheel(j, "contactForce") for j in side.wheels])
        b_out = brake.vr(motion_names(side.wheels))
        b_extra = brake.vr(["distance", "brakeForce"])
        b.setupExperiment(startTime=0.0)
        brake.set_start_values(brake_params)
        b.enterInitializationMode()
        b.setReal(b_force, side.contact_forces())
        b.exitInitializationMode()
        now = b.getReal(b_out)

        rows = []

        def record(t, given, extra):
            forces, pos, depth = side.record()
            rows.append((t, now, extra, forces, pos, depth, given))

        record(0.0, side.contact_forces(), [0.0, 0.0])
        stop = None
        n = 0
        while True:
            tn = n * step
            if tn >= stop_time - 1e-9 * step:
                break
            if stop is not None and after_standstill is not None and \
                    tn >= stop + after_standstill - 1e-9 * step:
                break
            h = min(step, stop_time - tn)
            given = side.contact_forces()
            b.setReal(b_force, given)
            b.doStep(tn, h)
            end = b.getReal(b_out)
            extra = b.getReal(b_extra)
            side.step(tn, h, now, end)
            now = end
            n += 1
            record(tn + h, given, extra)
            if stop is None and now[0] == 0.0:
                stop = tn + h
    finally:
        brake.close()
    cols = list(zip(*rows))
    motion = np.array(cols[1], dtype=float)
    extra = np.array(cols[2], dtype=float)
    run = BrakingRun(
        time=np.array(cols[0], dtype=float), speed=motion[:, 0], acceleration=motion[:, 1],
        slip=motion[:, 2:], brake_distance=extra[:, 0], brake_force=extra[:, 1],
        contact_force=np.array(cols[3], dtype=float), position=np.array(cols[4], dtype=float),
        flat_depth=np.array(cols[5], dtype=float), forces_given=np.array(cols[6], dtype=float),
        params=dict(brake_params),
    )
    if stop is not None:
        # The brake model reaches standstill inside its last moving step: its own distance
        # tells where, the front wheel's travel is read at the communication point.
        run.stop_time = stop
    return run


def report(run: BrakingRun, label: str, wheel_index: int = 1):
    p = run.params
    print(f"{label}: brake demand {p['demandDeceleration']} m/s^2 from t = {p['brakeStart']} s, "
          f"cylinder lag {p['cylinderTimeConstant']} s, mu = {p['adhesionCoefficient']}")
    if run.stop_time is None:
        print(f"  no standstill by t = {run.time[-1]:.3f} s (speed {run.speed[-1] * 3.6:.2f} km/h)")
    else:
        print(f"  standstill at t = {run.stop_time:.4f} s: stopping time "
              f"{run.stop_time - p['brakeStart']:.4f} s, stopping distance "
              f"{run.stopping_distance():.3f} m (front wheel travel from the brake application)")
    passages = flat_passages(run, wheel_index)
    print(f"  peak contact force of wheel[{wheel_index + 1}] per flat passage:")
    for k, q in enumerate(passages, 1):
        print(f"    {k:3d}  t = {q['time']:8.4f} s  {q['speed'] * 3.6:6.2f} km/h  "
              f"{q['peak'] / 1e3:8.2f} kN  at x = {q['position']:8.3f} m")


def steady_braking(run: BrakingRun, start: float, end: float):
    """Mean acceleration and mean contact force of each wheel over [start, end] (s)."""
    span = (run.time >= start) & (run.time <= end)
    return float(run.acceleration[span].mean()), run.contact_force[span].mean(axis=0)


def report_wagon(run: BrakingRun, vehicle: Mapping[str, float]):
    """Each wheel's mean contact force over a second of steady braking (the cylinder filled,
    the flat's impacts averaged over two of its turns) against braked_loads."""
    p = run.params
    start = p["brakeStart"] + 6 * p["cylinderTimeConstant"]
    acceleration, measured = steady_braking(run, start, start + 1.0)
    analytic = braked_loads(acceleration, vehicle)
    print(f"  steady braking over t = {start:.1f} ... {start + 1.0:.1f} s at "
          f"{acceleration:.4f} m/s^2: mean contact force per wheel against the statics")
    for j, (m, a) in enumerate(zip(measured, analytic), 1):
        print(f"    wheel[{j}]  {m / 1e3:9.3f} kN  statics {a / 1e3:9.3f} kN  "
              f"({(m - a) / a * 100:+.3f} %)")


def main(argv):
    fmu_dir = ROOT / "target" / "fmu"
    mode = argv[1] if len(argv) > 1 else "monolithic"
    if mode not in ("monolithic", "split", "wagon"):
        sys.exit(f"unknown mode {mode!r}: monolithic (default), split or wagon")
    split = mode == "split"
    brake_fmu = fmu_dir / ("WagonBrake.fmu" if mode == "wagon" else "BrakeModel.fmu")
    if not brake_fmu.is_file():
        sys.exit(f"missing {brake_fmu}: build it with `python examples/brake/build.py`")
    stop_time = 30.0
    step = 78e-6
    if mode == "wagon":
        side = MonolithicSide(fmu_dir / "WagonTrack.fmu", WAGON_VEHICLE, stop_time)
        try:
            run = run_braking(side, brake_fmu, WAGON_BRAKE, step, stop_time)
        finally:
            side.close()
        report(run, "S5 on a wagon through WagonTrack.fmu", wheel_index=0)
        report_wagon(run, WAGON_VEHICLE)
        return
    if split:
        side = SplitSide(fmu_dir / "Vehicle.fmu", fmu_dir / "Track.fmu", S5_VEHICLE, stop_time)
    else:
        side = MonolithicSide(fmu_dir / "VehicleTrack.fmu", S5_VEHICLE, stop_time)
    try:
        run = run_braking(side, brake_fmu, S5_BRAKE, step, stop_time)
    finally:
        side.close()
    report(run, "S5 through " + ("Vehicle.fmu + Track.fmu" if split else "VehicleTrack.fmu"))


if __name__ == "__main__":
    main(sys.argv)
