"""Couple a third-party brake model to the railvti FMUs: a master on fmpy's FMU2Slave.

    python examples/brake/build.py              # once: target/fmu/BrakeModel.fmu (pythonfmu)
    python examples/python/braking.py           # scenario S5 through VehicleTrack.fmu
    python examples/python/braking.py split     # the same through Vehicle.fmu + Track.fmu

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


@dataclass
class BrakingRun:
    """Communication-point histories; per-wheel arrays have shape (n, 2), column 0 = wheel[1]."""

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
    """VehicleTrack.fmu as the vehicle-track model."""

    def __init__(self, fmu_path, start_values: Mapping[str, float], stop_time: float):
        self.s = Slave(fmu_path, "vehicleTrack")
        f = self.s.fmu
        self.force = self.s.vr([wheel(j, "contactForce") for j in WHEELS])
        self.pos = self.s.vr([wheel(j, "position") for j in WHEELS])
        self.depth = self.s.vr([wheel(j, "flatDepth") for j in WHEELS])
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

    NAMES = ["speed", "acceleration"] + [wheel(j, "slipVelocity") for j in WHEELS]

    def __init__(self, slave: Slave):
        self.index = [i for i, n in enumerate(self.NAMES) if slave.has(n)]
        self.vr = slave.vr([self.NAMES[i] for i in self.index])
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


def run_braking(side, brake_fmu, brake_params: Mapping[str, float], step: float,
                stop_time: float, after_standstill: float | None = S5_AFTER_STANDSTILL
                ) -> BrakingRun:
    """Co-simulate the brake model with `side` (MonolithicSide or SplitSide, already
    initialized) at the communication step `step` until `stop_time`, or `after_standstill`
    seconds after the speed reached zero."""
    brake = Slave(brake_fmu, "brake")
    try:
        b = brake.fmu
        b_force = brake.vr([wheel(j, "contactForce") for j in WHEELS])
        b_out = brake.vr(["speed", "acceleration"] + [wheel(j, "slipVelocity") for j in WHEELS])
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
        slip=motion[:, 2:4], brake_distance=extra[:, 0], brake_force=extra[:, 1],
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


def main(argv):
    fmu_dir = ROOT / "target" / "fmu"
    split = len(argv) > 1 and argv[1] == "split"
    brake_fmu = fmu_dir / "BrakeModel.fmu"
    if not brake_fmu.is_file():
        sys.exit(f"missing {brake_fmu}: build it with `python examples/brake/build.py`")
    stop_time = 30.0
    step = 78e-6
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
