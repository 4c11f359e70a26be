"""Every figure the tool draws has a title, axis labels with units, a legend and the expected curves."""

import os
import re

import matplotlib.pyplot as plt
import pytest

from sim import simulate
from sim.runway import Bump
from sim.study import STUDIES, figure, parametric_study

UNIT = re.compile(r"\[[^\]]+\]")


def check_axes(ax, n_curves, *, legend=True):
    """One axes: labelled x and y with units, the expected number of curves, a legend naming them."""
    assert UNIT.search(ax.get_xlabel()), f"x label without unit: {ax.get_xlabel()!r}"
    assert UNIT.search(ax.get_ylabel()), f"y label without unit: {ax.get_ylabel()!r}"
    lines = [ln for ln in ax.get_lines() if not ln.get_label().startswith("_")]
    assert len(lines) == n_curves, f"{ax.get_title()!r}: {len(lines)} labelled curves, expected {n_curves}"
    if legend:
        leg = ax.get_legend()
        assert leg is not None, f"{ax.get_title()!r}: no legend"
        assert [t.get_text() for t in leg.get_texts()] == [ln.get_label() for ln in lines]


def has_title(fig):
    return bool(fig._suptitle and fig._suptitle.get_text()) or any(ax.get_title() for ax in fig.axes)


@pytest.fixture(scope="module")
def study():
    return parametric_study()


@pytest.mark.parametrize("name", list(STUDIES))
@pytest.mark.parametrize("signal", ["body_acceleration", "z1"])
def test_parametric_figures_3_6_to_3_11(study, name, signal):
    number = STUDIES[name][1] if signal == "body_acceleration" else STUDIES[name][2]
    fig = figure(study.tables[name], signal, number)
    assert f"Figure {number}" in fig.axes[0].get_title()
    check_axes(fig.axes[0], 3)
    labels = [ln.get_label() for ln in fig.axes[0].get_lines()]
    assert "baseline" in labels and any("50 %" in lb for lb in labels) and any("200 %" in lb for lb in labels)
    plt.close(fig)


def test_simulation_result_plot():
    fig = simulate(label="baseline").plot()
    assert has_title(fig) and len(fig.axes) == 3
    for ax in fig.axes[:-1]:
        assert UNIT.search(ax.get_ylabel())
        assert len(ax.get_lines()) == 1 and ax.get_legend() is not None
    check_axes(fig.axes[-1], 1)
    plt.close(fig)


def test_runway_plot():
    ax = Bump().plot()
    assert ax.get_title().startswith("Runway input")
    check_axes(ax, 1)
    plt.close(ax.figure)


@pytest.fixture(scope="module")
def report_figures(tmp_path_factory):
    """Every figure a quick `landing-gear report` draws, captured as it is saved."""
    from matplotlib.figure import Figure

    from sim.report import build_report

    captured = []
    original = Figure.savefig

    def record(self, fname, *args, **kwargs):
        captured.append(self)
        return original(self, fname, *args, **kwargs)

    Figure.savefig = record
    before = os.environ.get("LANDING_GEAR_WORKERS")
    os.environ["LANDING_GEAR_WORKERS"] = "2"  # the optimisations start first, in two worker processes
    try:
        ctx = build_report(tmp_path_factory.mktemp("report"), quick=True, progress=False)
    finally:
        Figure.savefig = original
        os.environ["LANDING_GEAR_WORKERS"] = before if before is not None else "1"
    return ctx, captured


#: the seed's figures: 3 parameter values; the quick report's active plots: every case but the robust one
EXPECTED_CURVES = {"Figure 3.": 3, "Active gear, 0.10 m bump": 5}


@pytest.mark.slow
def test_report_has_every_section_and_figure(report_figures):
    ctx, figs = report_figures
    text = (ctx.out / "README.md").read_text()
    assert "_Omitted:" not in text, "a report section was omitted"
    pngs = sorted(p.name for p in ctx.out.glob("*.png"))
    assert len(figs) >= len(pngs) >= 15, pngs
    for name in pngs:
        assert name in text, f"{name} is written but not shown in README.md"


@pytest.mark.slow
def test_every_report_figure_is_titled_labelled_and_has_legends(report_figures):
    _, figs = report_figures
    for fig in figs:
        title = (fig._suptitle.get_text() if fig._suptitle else "") or fig.axes[0].get_title()
        assert title, "figure without a title"
        bottom = max(fig.axes, key=lambda ax: -ax.get_position().y0)
        ticks = [t.get_text() for t in bottom.get_xticklabels() if t.get_text()]
        categorical = bool(ticks) and all(t.isalpha() for t in ticks)  # e.g. ISO 8608 classes A..E
        assert bottom.get_xlabel() and (categorical or UNIT.search(bottom.get_xlabel())), (
            f"{title}: x label without unit {bottom.get_xlabel()!r}")
        for ax in fig.axes:
            ylabel = ax.get_ylabel()
            assert UNIT.search(ylabel) or ylabel == "samples", f"{title}: y label without unit {ylabel!r}"
            lines = [ln for ln in ax.get_lines() if not ln.get_label().startswith("_")]
            leg = ax.get_legend()
            assert leg is not None and len(leg.get_texts()) >= 1, f"{title}: axes without legend"
            for prefix, n in EXPECTED_CURVES.items():
                if title.startswith(prefix):
                    assert len(lines) == n, f"{title}: {len(lines)} curves, expected {n}"


@pytest.mark.slow
def test_report_keeps_section_order_while_the_optimisations_run_first(report_figures):
    """The active section's optimisations start first in worker processes and the other sections compute
    meanwhile, yet README.md lists the sections in report order, each with its wall and compile time."""
    from sim.report import _sections

    ctx, _ = report_figures
    text = (ctx.out / "README.md").read_text()
    titles = [t for t in re.findall(r"^## (.+)$", text, re.M)]
    assert titles == [s[1] for s in _sections()]
    assert set(ctx.timings) == {s[0] for s in _sections()}
    assert all(t["wall_s"] > 0 and t["compile_s"] >= 0 for t in ctx.timings.values())
    active = text.split("## Passive vs active gear")[1].split("\n## ")[0]
    assert "from the start of its optimisations in worker processes" in active
    # the active section spans the others: its optimisations ran while they computed
    others = sum(t["wall_s"] for name, t in ctx.timings.items() if name != "active")
    assert ctx.timings["active"]["wall_s"] > others
