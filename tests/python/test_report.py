"""docs/validation.md: its numbers equal a fresh computation with the packaged FMU, and the
paper's contact-force ratios (PAPER.md, Figs. 4–6) stand beside ours. The report names no
GUID, so a change of the FMU's interface alone leaves it as it is.

The fresh computation is the report's subset at the paper's step (S1–S4 and the S1–S3 runs
with perfect wheels); the convergence studies are taken from numbers.json as committed.
"""

import json
import math
from pathlib import Path

import pytest

from railvti import report

REPO = Path(__file__).resolve().parents[2]
DOCS = REPO / "docs"


@pytest.fixture(scope="module")
def committed():
    return json.loads((DOCS / "validation" / "numbers.json").read_text())


@pytest.fixture(scope="module")
def fresh(fmu_path):
    runs = report.run_all(fmu_path, quick=True, processes=2)
    return report.compute(runs).to_json()


def _pairs(a, b, path=""):
    if isinstance(a, dict):
        assert set(a) <= set(b), f"{path}: {set(a) - set(b)} missing from numbers.json"
        for key in a:
            yield from _pairs(a[key], b[key], f"{path}/{key}")
    elif isinstance(a, list):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            yield from _pairs(x, y, f"{path}[{i}]")
    else:
        yield path, a, b


def test_numbers_equal_a_fresh_computation(fresh, committed):
    count = 0
    for path, new, old in _pairs(fresh, committed):
        assert math.isclose(new, old, rel_tol=1e-9, abs_tol=1e-15), (
            f"{path}: fresh {new!r}, docs/validation/numbers.json {old!r}: regenerate the "
            "report with `railvti report`")
        count += 1
    assert count > 80


def test_markdown_is_rendered_from_those_numbers(fresh, committed, fmu_path):
    merged = {**committed, **fresh}
    meta = report.report_meta(fmu_path, len(report.jobs()))
    expected = report.render(report.Numbers.from_json(merged), meta)
    text = (DOCS / "validation.md").read_text()
    assert text == expected, "docs/validation.md differs from a fresh render: `railvti report`"
    assert "GUID" not in text
    for name in ("fig2", "fig3", "fig4", "fig5", "fig6", "fig7", "fig8", "fig9", "fig10",
                 "convergence"):
        assert f"(validation/{name}.png)" in text
        assert (DOCS / "validation" / f"{name}.png").stat().st_size > 10_000


def test_paper_contact_force_ratios_stand_beside_ours(fresh):
    text = (DOCS / "validation.md").read_text()
    lines = text.splitlines()
    i = lines.index("| peak contact force / static load | paper | 1.77 | 1.96 | 2.45 "
                    "| agrees to the digits published |")
    ours = [fresh[s]["ratio P2"] for s in ("S1", "S2", "S3")]
    assert lines[i + 1] == "| | ours | " + " | ".join(f"{r:.2f}" for r in ours) + " | |"
    # MODEL.md's S1 with K = N: rear peak 181.7 kN over W = 102.5145 kN.
    assert abs(ours[0] - 181.69e3 / 102514.5) < 2e-3
    # Figs. 3 (S4) ratios, with ours: MODEL.md's 221.6 kN and 127.1 kN over W.
    assert "| Fig. 3a: peak front contact force / static load | 2.37 | 2.16 |" in text
    assert "| Fig. 3b: peak rear contact force / static load | 1.62 | 1.24 |" in text
    assert abs(fresh["S4"]["peak P1"] - 221.6e3) < 0.1e3
    # Every difference in the tables has an explanation that exists.
    for anchor in ("a-figs-2-and-3-are-not-table-1", "b-bearing-force",
                   "c-pad-force-at-one-sleeper", "d-ballast-force", "e-track-deflections",
                   "f-frequencies-and-durations-read-from-plots", "g-the-125-hz-of-fig-3",
                   "h-lift-off", "i-bogie"):
        assert f"(#{anchor})" in text
        letter = anchor[0].upper()
        assert any(line.startswith(f"### {letter}. ") for line in lines), anchor


def test_the_wagon_against_the_quarter_car_is_model_md_w1(fresh):
    """The report's Fig. 2 section: MODEL.md W1 to the rounding of its last digit, and the
    body pitch moving the impact by some 0.02 %."""
    w1 = fresh["W1"]
    for key, check in (("quarter car peak P1", 221.57e3), ("quarter car min P1", 18.27e3),
                       ("quarter car peak P2", 127.14e3), ("wagon peak P1", 221.61e3),
                       ("wagon min P1", 18.27e3), ("wagon peak P2", 127.16e3)):
        assert w1[key] == pytest.approx(check, rel=5e-4), key
    change = w1["wagon peak P1"] / w1["quarter car peak P1"] - 1.0
    assert 1e-4 < change < 4e-4, change
    assert w1["wagon wheels 3-4, largest departure from W"] < 0.025 * 102514.5
    assert w1["wagon leading bogie displacement range"] > \
        10 * w1["wagon trailing bogie displacement range"]
    text = (DOCS / "validation.md").read_text()
    assert "## Fig. 2's question: the quarter car against the whole wagon (W1)" in text
