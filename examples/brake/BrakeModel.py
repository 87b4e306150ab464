"""A brake model as a supplier would ship it: a co-simulation FMU built with pythonfmu.

It stands for a third-party braking model coupled to railvti's VehicleTrack.fmu (or to
Vehicle.fmu + Track.fmu). Build it with (pythonfmu from PyPI, no compiler needed)::

    python examples/brake/build.py            # writes target/fmu/BrakeModel.fmu

What it models, for the share of the car that one rail carries: ``wheel_count`` wheels, j = 1
at the front (2 here, one bogie side of the quarter car; ``build.py`` also builds WagonBrake.fmu,
this model with ``wheel_count = 4`` for a wagon's four axles and the wagon's mass):

- longitudinal dynamics of the car's share of mass ``mass`` (kg) with each wheel's rotating
  inertia as an equivalent mass ``wheelRotatingMass`` = J_w / R^2 (kg):
  ``mass * dv/dt = -sum_j F_j``, ``wheelRotatingMass * d(omega_j R)/dt = F_j - B_j``, where F_j
  is the rail's longitudinal force on wheel j and B_j its brake (tread) force;
- a brake demand ``demandDeceleration`` (m/s^2) applied as a step at ``brakeStart`` (s); the
  demanded force ``(mass + n wheelRotatingMass) * demandDeceleration`` (n wheels) reaches the
  wheels through a first-order brake-cylinder lag ``cylinderTimeConstant`` (s), shared equally
  by the wheels;
- adhesion: a rolling wheel transmits ``F_j = B_j + wheelRotatingMass * dv/dt`` as long as that
  is at most ``adhesionCoefficient * P_j``, with P_j the contact force it receives
  (``wheel[j].contactForce``, N); beyond it the wheel slides and ``F_j = mu * P_j`` (no
  difference between static and sliding friction), so the force on the car never exceeds
  ``mu * sum_j P_j``; a sliding wheel with a brake force above ``mu * P_j`` slows down until it
  locks (omega_j = 0);
- wheel-slide protection: a wheel whose slip velocity ``v - omega_j R`` exceeds
  ``wsp.releaseSlip`` (m/s) has its brake released (B_j = 0) until the slip falls below
  ``wsp.reapplySlip``; the rail then spins it back up. Below a speed of ``wsp.releaseSlip``
  the slip can no longer reach the threshold: the wheel may lock, as with a real WSP that
  is inactive near standstill;
- standstill: once the speed reaches 0 the brake holds the car (speed, acceleration and slip 0).

Outputs: ``speed`` (m/s), ``acceleration`` (m/s^2, forward positive), ``wheel[j].slipVelocity``
(m/s), ``distance`` (m since t = 0), ``brakeForce`` (N, sum of F_j over the last step),
``cylinderForce`` (N), ``wheel[j].released`` (1 while the WSP releases wheel j). The contact
forces are held over each communication step; inside it the model takes RK4 sub-steps of at
most ``maxStep`` and locates the instant of standstill within a sub-step.

``analytic_stop`` gives the stopping time and distance for a constant demand on rolling wheels
(no adhesion limit reached): the model's own reference value.
"""

from __future__ import annotations

import math

from pythonfmu import Fmi2Causality, Fmi2Initial, Fmi2Slave, Fmi2Variability, Real


def analytic_stop(initial_speed: float, brake_start: float, demand: float, time_constant: float):
    """Stopping time (s, from t = 0) and distance (m, from t = 0) of a car at ``initial_speed``
    whose deceleration rises as ``demand * (1 - exp(-u / time_constant))``, u = t - brake_start.

    v(u) = v0 - a (u - tau (1 - e^{-u/tau})),
    x(u) = v0 t_b + v0 u - a (u^2/2 - tau u + tau^2 (1 - e^{-u/tau})).
    """
    v0, a, tau = initial_speed, demand, time_constant

    def speed(u):
        return v0 - a * (u - tau * (1.0 - math.exp(-u / tau)))

    # v is decreasing and convex-free enough for Newton from the no-lag estimate plus tau.
    u = v0 / a + tau
    for _ in range(100):
        step = speed(u) / (-a * (1.0 - math.exp(-u / tau)))
        u -= step
        if abs(step) < 1e-15 * max(1.0, u):
            break
    distance = v0 * brake_start + v0 * u - a * (
        0.5 * u * u - tau * u + tau * tau * (1.0 - math.exp(-u / tau))
    )
    return brake_start + u, distance


class BrakeModel(Fmi2Slave):
    author = "railvti examples"
    # The wheels the brake acts on (one rail's share) and their mass. build.py writes
    # WagonBrake.fmu from this file with these two lines changed (a wagon: 4 wheels,
    # M_c + 2 M_t + 4 M_w = 41 800 kg) and the class renamed.
    wheel_count = 2  # quarter car
    default_mass = 20900.0  # Table 1's quarter car: M_c + M_t + 2 M_w
    description = (
        "Brake model of a freight car's share on one rail: longitudinal dynamics, brake demand "
        "with first-order brake-cylinder lag, adhesion limit mu * P_j per wheel from the contact "
        "forces, wheel-slide protection (built with pythonfmu)"
    )

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        n = self.wheel_count
        wheels = range(1, n + 1)
        self.mass = self.default_mass
        self.wheelRotatingMass = 500.0
        self.initialSpeed = 70.0 / 3.6
        self.brakeStart = 0.5
        self.demandDeceleration = 1.0
        self.cylinderTimeConstant = 0.5
        self.adhesionCoefficient = 0.25
        self.releaseSlip = 1.0
        self.reapplySlip = 0.2
        self.maxStep = 1e-4
        # Inputs.
        self.contact_force = [102514.5] * n
        # State: distance, speed, cylinder force, peripheral speeds omega_j R.
        self.distance = 0.0
        self.speed = self.initialSpeed
        self.cylinderForce = 0.0
        self.peripheral = [self.initialSpeed] * n
        self.sliding = [False] * n
        self.released = [False] * n
        self.stopped = False
        self.acceleration = 0.0
        self.brakeForce = 0.0

        def parameter(name, attribute, description):
            self.register_variable(
                Real(
                    name,
                    causality=Fmi2Causality.parameter,
                    variability=Fmi2Variability.tunable,
                    description=description,
                    getter=lambda: getattr(self, attribute),
                    setter=lambda value: setattr(self, attribute, value),
                ),
                nested=False,
            )

        parameter("mass", "mass", "Car's share of mass on the braked wheels (kg)")
        parameter("wheelRotatingMass", "wheelRotatingMass",
                  "Rotating inertia of one wheel as an equivalent mass J_w / R^2 (kg)")
        parameter("initialSpeed", "initialSpeed", "Speed at t = 0 (m/s)")
        parameter("brakeStart", "brakeStart", "Instant the brake demand is applied (s)")
        parameter("demandDeceleration", "demandDeceleration",
                  "Demanded deceleration, as a step at brakeStart (m/s2)")
        parameter("cylinderTimeConstant", "cylinderTimeConstant",
                  "Time constant of the first-order brake-cylinder lag (s)")
        parameter("adhesionCoefficient", "adhesionCoefficient",
                  "Wheel-rail adhesion coefficient mu (also the sliding friction)")
        parameter("wsp.releaseSlip", "releaseSlip",
                  "Slip velocity above which wheel-slide protection releases a wheel's brake (m/s)")
        parameter("wsp.reapplySlip", "reapplySlip",
                  "Slip velocity below which wheel-slide protection reapplies the brake (m/s)")
        parameter("maxStep", "maxStep", "Largest internal RK4 sub-step (s)")

        for j in wheels:
            self.register_variable(
                Real(
                    f"wheel[{j}].contactForce",
                    causality=Fmi2Causality.input,
                    variability=Fmi2Variability.continuous,
                    description=f"Wheel-rail contact force on wheel {j} (N)",
                    getter=lambda i=j - 1: self.contact_force[i],
                    setter=lambda value, i=j - 1: self.contact_force.__setitem__(i, value),
                ),
                nested=False,
            )

        def output(name, getter, description):
            self.register_variable(
                Real(
                    name,
                    causality=Fmi2Causality.output,
                    variability=Fmi2Variability.continuous,
                    # Exact start values (the state at t = 0): pythonfmu writes no
                    # InitialUnknowns, which calculated outputs would need.
                    initial=Fmi2Initial.exact,
                    description=description,
                    getter=getter,
                ),
                nested=False,
            )

        output("speed", lambda: self.speed, "Speed of the car (m/s)")
        output("acceleration", lambda: self.acceleration,
               "Forward acceleration of the car (m/s2, negative when braking)")
        for j in wheels:
            output(f"wheel[{j}].slipVelocity", lambda i=j - 1: self.speed - self.peripheral[i],
                   f"Slip velocity v - omega R of wheel {j} (m/s; 0 rolling, = speed locked)")
        output("distance", lambda: self.distance, "Distance travelled since t = 0 (m)")
        output("brakeForce", lambda: self.brakeForce,
               "Longitudinal rail force on the car, sum over the wheels (N, retarding positive)")
        output("cylinderForce", lambda: self.cylinderForce,
               "Brake force the cylinder applies, all wheels together (N)")
        for j in wheels:
            output(f"wheel[{j}].released", lambda i=j - 1: 1.0 if self.released[i] else 0.0,
                   f"1 while wheel-slide protection releases the brake of wheel {j}")

    # -----------------------------------------------------------------------------------------
    def exit_initialization_mode(self):
        n = self.wheel_count
        self.speed = self.initialSpeed
        self.peripheral = [self.initialSpeed] * n
        self.distance = 0.0
        self.cylinderForce = 0.0
        self.sliding = [False] * n
        self.released = [False] * n
        self.stopped = self.initialSpeed <= 0.0
        self.acceleration, _ = self._accelerations(self._state(), self._demand(0.0))[0:2]
        self.brakeForce = 0.0

    def _state(self):
        return [self.distance, self.speed, self.cylinderForce, *self.peripheral]

    def _demand(self, time):
        if time < self.brakeStart:
            return 0.0
        return (self.mass + self.wheel_count * self.wheelRotatingMass) * self.demandDeceleration

    def _accelerations(self, state, demand):
        """(dv/dt, rail forces F_j, d(omega_j R)/dt) in the current modes."""
        n = self.wheel_count
        cylinder = state[2]
        mu = self.adhesionCoefficient
        brake = [0.0 if self.released[i] else cylinder / n for i in range(n)]
        rolling_mass = self.mass
        pushing = 0.0
        for i in range(n):
            if self.sliding[i]:
                pushing += mu * max(self.contact_force[i], 0.0)
            else:
                pushing += brake[i]
                rolling_mass += self.wheelRotatingMass
        accel = -pushing / rolling_mass
        forces, wheel_accel = [0.0] * n, [0.0] * n
        for i in range(n):
            if self.sliding[i]:
                forces[i] = mu * max(self.contact_force[i], 0.0)
                wheel_accel[i] = (forces[i] - brake[i]) / self.wheelRotatingMass
                if state[3 + i] <= 0.0 and wheel_accel[i] < 0.0:
                    wheel_accel[i] = 0.0  # locked: the brake holds the wheel
            else:
                forces[i] = brake[i] + self.wheelRotatingMass * accel
                wheel_accel[i] = accel
        return accel, forces, wheel_accel

    def _rate(self, state, demand):
        accel, _, wheel_accel = self._accelerations(state, demand)
        return [state[1], accel, (demand - state[2]) / self.cylinderTimeConstant, *wheel_accel]

    def _update_modes(self, demand):
        """Mode changes at the end of a sub-step: adhesion lost or regained, WSP."""
        n = self.wheel_count
        mu = self.adhesionCoefficient
        for i in range(n):
            self.peripheral[i] = min(max(self.peripheral[i], 0.0), self.speed)
        for _ in range(n + 1):  # a change of one wheel changes the others' rolling force
            changed = False
            accel, forces, _ = self._accelerations(self._state(), demand)
            for i in range(n):
                limit = mu * max(self.contact_force[i], 0.0)
                if not self.sliding[i] and forces[i] > limit * (1.0 + 1e-12):
                    self.sliding[i], changed = True, True
                elif self.sliding[i] and self.peripheral[i] >= self.speed:
                    brake = 0.0 if self.released[i] else self.cylinderForce / n
                    if brake + self.wheelRotatingMass * accel <= limit:
                        self.sliding[i], changed = False, True
            if not changed:
                break
        for i in range(n):
            slip = self.speed - self.peripheral[i]
            if not self.released[i] and slip > self.releaseSlip:
                self.released[i] = True
            elif self.released[i] and slip < self.reapplySlip:
                self.released[i] = False

    def do_step(self, current_time, step_size):
        end = current_time + step_size
        time = current_time
        while time < end - 1e-12 * step_size and not self.stopped:
            h = min(self.maxStep, end - time)
            if time < self.brakeStart < time + h and self.brakeStart - time > 1e-12:
                h = self.brakeStart - time  # the demand steps exactly at brakeStart
            demand = self._demand(time + 0.5 * h)
            y = self._state()
            k1 = self._rate(y, demand)
            k2 = self._rate([a + 0.5 * h * b for a, b in zip(y, k1)], demand)
            k3 = self._rate([a + 0.5 * h * b for a, b in zip(y, k2)], demand)
            k4 = self._rate([a + h * b for a, b in zip(y, k3)], demand)
            new = [a + h / 6.0 * (b + 2.0 * c + 2.0 * d + e)
                   for a, b, c, d, e in zip(y, k1, k2, k3, k4)]
            if new[1] <= 0.0:
                # Standstill inside this sub-step: locate it on the cubic Hermite of v.
                fraction = self._zero_fraction(y[1], k1[1], new[1], k4[1], h)
                h *= fraction
                new = [a + h / 6.0 * (b + 2.0 * c + 2.0 * d + e)
                       for a, b, c, d, e in zip(y, k1, k2, k3, k4)]
                new[1] = 0.0
                new[3:] = [0.0] * self.wheel_count
                self.stopped = True
            self.distance, self.speed, self.cylinderForce = new[:3]
            self.peripheral = new[3:]
            time += h
            if not self.stopped:
                self._update_modes(self._demand(time))
        if self.stopped:
            n = self.wheel_count
            self.speed, self.peripheral, self.acceleration = 0.0, [0.0] * n, 0.0
            self.sliding, self.released = [False] * n, [False] * n
            # The cylinder goes on filling (exactly, the demand is constant); the car stands.
            demand = self._demand(end)
            decay = math.exp(-max(end - time, 0.0) / self.cylinderTimeConstant)
            self.cylinderForce = demand + (self.cylinderForce - demand) * decay
            self.brakeForce = 0.0
            return True
        accel, forces, _ = self._accelerations(self._state(), self._demand(end))
        self.acceleration = accel
        self.brakeForce = sum(forces)
        return True

    @staticmethod
    def _zero_fraction(v0, a0, v1, a1, h):
        """Fraction of the sub-step at which v crosses 0 (bisection on the Hermite cubic)."""
        def v(s):
            h00 = 2 * s**3 - 3 * s**2 + 1
            h10 = s**3 - 2 * s**2 + s
            h01 = -2 * s**3 + 3 * s**2
            h11 = s**3 - s**2
            return h00 * v0 + h10 * h * a0 + h01 * v1 + h11 * h * a1
        lo, hi = 0.0, 1.0
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            if v(mid) > 0.0:
                lo = mid
            else:
                hi = mid
        return hi
