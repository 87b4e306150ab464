"""The report's runs: every case it needs, each run by the sweep's case runner
(`sweep.run_history`) on a pool of processes, all through VehicleTrack.fmu at the paper's
78 µs unless said otherwise (MODEL.md's W1 also through WagonTrack.fmu, found beside it)."""

from __future__ import annotations

from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

from ..fmu import Run, capture_fmu_log, digest
from ..model import PAPER_STEP, SCENARIOS
from ..sweep import run_history

OUTPUTS = (
    "wheel[1].contactForce", "wheel[2].contactForce", "wheel[1].bearingForce",
    "wheel[2].bearingForce", "wheel[1].displacement", "wheel[2].displacement",
    "wheel[1].railDisplacement", "wheel[2].railDisplacement", "wheel[1].flatDepth",
    "wheel[2].flatDepth", "wheel[1].position", "wheel[2].position", "bogie.displacement",
    "bogie.pitch", "monitor.padForce", "monitor.ballastForce", "monitor.railDisplacement",
    "monitor.sleeperDisplacement", "monitor.ballastDisplacement",
)
PEAKS = ("wheel[1].contactForce", "wheel[2].contactForce", "wheel[1].displacement",
         "wheel[1].railDisplacement", "wheel[1].flatDepth", "wheel[2].flatDepth")
# The scenarios of Figs. 4–6 and the paper's "102, 82, 63 kN" (N) for each.
LOADS = {"S1": 102.5145e3, "S2": 82e3, "S3": 63e3}

# The step and mode-count studies. Rail mode k is stable with RK4 for ω_k·h ≤ 2.5 (the FMU
# refuses more): 189 modes at 78 µs, about 1.9 per sleeper bay.
STEPS = (156e-6, 78e-6, 39e-6, 19.5e-6, 9.75e-6)
MODES = ((100, 78e-6), (125, 78e-6), (150, 78e-6), (189, 78e-6), (200, 39e-6),
         (400, 15.6e-6), (800, 3.9e-6))


# MODEL.md's W1 (the paper's Fig. 2 question: does the quarter car give the impact of a whole
# car?): one wagon of the defaults on a fixed rail of N = K = 150, its front wheel at 30 m,
# 27 km/h, S4's flat on wheel 1 (WagonTrack.fmu's defaults but for the fixed rail), and the
# quarter car of S4 on the same rail at the same place.
W1_STOP = 0.25
W1_WAGON = {"track.travelling": False}
W1_QUARTER = {"track.travelling": False, "track.sleeperCount": 150, "track.modeCount": 150,
              "vehicle.initialPosition": 30.0}
WAGON_FMU = "WagonTrack"
WAGON_OUTPUTS = (
    *(f"wheel[{j}].contactForce" for j in range(1, 5)), "carBody.pitch",
    "bogie[1].displacement", "bogie[2].displacement",
)
W1_WAGON_RUN, W1_QUARTER_RUN = "W1 wagon", "W1 quarter car"


def no_flat(name: str) -> str:
    """The run of scenario `name` with perfect wheels."""
    return f"{name} no flat"


def step_study(name: str, step: float) -> str:
    return f"{name} h={step:.3e}"


def mode_study(name: str, modes: int) -> str:
    return f"{name} K={modes}"


@dataclass(frozen=True)
class Job:
    """One run of the report: start values of the FMU `fmu` (a model identifier; its .fmu sits
    beside VehicleTrack.fmu), stop time, communication step and the outputs sampled after every
    step."""

    name: str
    start: dict
    stop_time: float
    step: float
    outputs: tuple = OUTPUTS
    fmu: str = "VehicleTrack"

    @property
    def steps(self) -> float:
        return self.stop_time / self.step


def jobs(quick: bool = False) -> list[Job]:
    """Every run of the report; `quick`: only those at the paper's step (S1–S4, S1–S3 with
    perfect wheels and W1), without the convergence studies."""
    s4, s1 = SCENARIOS["S4"], SCENARIOS["S1"]
    out = [Job("S4", s4.start, s4.stop_time, PAPER_STEP),
           Job(W1_WAGON_RUN, W1_WAGON, W1_STOP, PAPER_STEP, WAGON_OUTPUTS, WAGON_FMU),
           Job(W1_QUARTER_RUN, {**s4.start, **W1_QUARTER}, W1_STOP, PAPER_STEP,
               ("wheel[1].contactForce", "wheel[2].contactForce"))]
    for name in LOADS:
        case = SCENARIOS[name]
        out.append(Job(name, case.start, case.stop_time, PAPER_STEP))
        out.append(Job(no_flat(name), {**case.start, "wheel[2].flat[1].depth": 0.0},
                       case.stop_time, PAPER_STEP))
    if quick:
        return out
    for h in STEPS:
        for case in (s4, s1):
            out.append(Job(step_study(case.name, h), {**case.start, "solver.maxStep": h},
                           case.stop_time, h, PEAKS))
    for k, h in MODES:
        for case in (s4, s1):
            out.append(Job(mode_study(case.name, k),
                           {**case.start, "solver.maxStep": h, "track.modeCount": k},
                           case.stop_time, h, PEAKS))
    return out


def _start_worker():
    capture_fmu_log(True)


def _run(fmu_bytes: bytes, sha256: str, job: Job) -> Run:
    return run_history(fmu_bytes, sha256, job.start, job.stop_time, job.step, list(job.outputs))


def run_all(fmu: str | Path, quick: bool = False, processes: int = 2) -> dict[str, Run]:
    """Job name -> its time histories, for every job of `jobs(quick)`. `fmu` is
    VehicleTrack.fmu; the other FMUs a job names are read from the same folder."""
    fmu = Path(fmu)
    todo = jobs(quick)
    archives = {}
    for name in {job.fmu for job in todo}:
        path = fmu if name == "VehicleTrack" else fmu.with_name(f"{name}.fmu")
        if not path.is_file():
            raise FileNotFoundError(f"{path}: no such FMU (the report runs {name}.fmu beside "
                                    f"{fmu.name}: cargo run --release -p fmu-build -- package)")
        data = path.read_bytes()
        archives[name] = (data, digest(data))
    # The longest runs first, so that the pool's last job is a short one.
    todo.sort(key=lambda job: -job.steps)
    names = [job.name for job in todo]
    archive = [archives[job.fmu][0] for job in todo]
    sha256 = [archives[job.fmu][1] for job in todo]
    if processes > 1:
        with ProcessPoolExecutor(processes, initializer=_start_worker) as pool:
            runs = pool.map(_run, archive, sha256, todo)
            return dict(zip(names, runs))
    return {job.name: _run(data, sha, job) for data, sha, job in zip(archive, sha256, todo)}
