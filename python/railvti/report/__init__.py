"""`railvti report`: the source paper's figures re-run with our FMUs, as docs/validation.md.

Every number of PAPER.md is set beside ours with the difference and what explains it. The model
is MODEL.md's and is never tuned to the paper: where the two differ, the report says why (a
parameter the paper does not give, a different definition, a figure that cannot follow from
Table 1, the paper's K = N mode truncation), with MODEL.md's independently computed check values
as the third opinion. The convergence in the step size and in the mode count closes it.

Data flows one way: `runs` (every case, through the sweep's case runner) → `numbers` (typed
records, also written to docs/validation/numbers.json) → `figures` and `render` (the
Markdown), so a fresh computation can be checked against the committed report.
"""

from __future__ import annotations

import json
import shutil
import time
from pathlib import Path

from .figures import figures
from .numbers import Numbers, compute
from .render import ReportMeta, render
from .runs import jobs, run_all

__all__ = ["Numbers", "ReportMeta", "compute", "figures", "generate", "jobs", "render",
           "report_meta", "run_all"]


def report_meta(fmu: str | Path, runs: int) -> ReportMeta:
    return ReportMeta(fmu_name=Path(fmu).name, runs=runs)


def generate(out_dir: str | Path = "docs", fmu: str | Path | None = None,
             quick: bool = False, processes: int = 2, log=print) -> Numbers:
    """Runs everything and writes out_dir/validation.md, out_dir/validation/*.png and
    out_dir/validation/numbers.json from scratch. Returns the numbers."""
    from ..model import default_fmu

    fmu = Path(fmu) if fmu else default_fmu()
    if not fmu.is_file():
        raise FileNotFoundError(f"{fmu}: no such FMU (cargo run --release -p fmu-build -- package)")
    began = time.perf_counter()
    count = len(jobs(quick))
    log(f"railvti report: {count} runs of {fmu} on {processes} processes")
    runs = run_all(fmu, quick, processes)
    numbers = compute(runs)
    out_dir = Path(out_dir)
    folder = out_dir / "validation"
    if folder.exists():
        shutil.rmtree(folder)
    folder.mkdir(parents=True)
    for name, figure in figures(runs, numbers).items():
        figure.savefig(folder / f"{name}.png", dpi=100, metadata={"Software": None})
    (folder / "numbers.json").write_text(
        json.dumps(numbers.to_json(), indent=1, sort_keys=True) + "\n")
    (out_dir / "validation.md").write_text(render(numbers, report_meta(fmu, count)))
    log(f"wrote {out_dir / 'validation.md'} and {folder}/ ({time.perf_counter() - began:.0f} s)")
    return numbers
