"""`parametric_study()`: the seed's passive parametric analysis (seed §3.4, docs/guide/study.md).

m2, k1 and c1 are each set to 50 %, 100 % and 200 % of their defaults (one at a time, the
others at their defaults — nothing is recomputed), and each case is simulated over the 0.06 m
bump for 5 s.  Tables 3.3 (m2), 3.4 (k1) and 3.5 (c1) list body-mode frequency, settling time,
peak body displacement and peak body acceleration; Figures 3.6–3.11 show body acceleration and
displacement against time, three curves each.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass, field
from pathlib import Path

from tqdm import tqdm

from .io.atomic import write_text
from .io.figures import save
from .core.model import as_model
from .io.plotting import LABELS
from .runway import Bump, RunwayInput
from .simulation.simulate import simulate

FACTORS = (0.5, 1.0, 2.0)
CASE_LABELS = ("50 %", "baseline", "200 %")
#: varied parameter -> (table number, acceleration figure, displacement figure, description)
STUDIES = {
    "m2": ("3.3", "3.6", "3.7", "unsprung mass"),
    "k1": ("3.4", "3.8", "3.9", "landing gear stiffness"),
    "c1": ("3.5", "3.10", "3.11", "landing gear damping coefficient"),
}
ROWS = (
    ("body_mode_natural_frequency_rad_s", "Body mode frequency (rad/s)"),
    ("settling_time_s", "Body settling time (s)"),
    ("peak_body_displacement_m", "Body peak displacement (m)"),
    ("peak_body_acceleration_m_s2", "Body peak acceleration (m/s²)"),
)


@dataclass
class StudyTable:
    """One of Tables 3.3–3.5.

    Attributes
    ----------
    number : str
        Seed table number, e.g. ``"3.3"``.
    parameter : str
        Varied parameter (``"m2"``, ``"k1"``, ``"c1"``).
    values : dict
        Metric name → list of three values (50 %, baseline, 200 %); settling time None when the
        response did not settle.
    results : list of SimulationResult
        The three runs.
    """

    number: str
    parameter: str
    description: str
    values: dict
    results: list

    def markdown(self) -> str:
        """The table as GitHub Markdown."""
        head = f"| Characteristic | {' | '.join(f'{c} of {self.parameter}' if c != 'baseline' else c for c in CASE_LABELS)} |"
        lines = [f"**Table {self.number}** Dynamic response for change in {self.description}", "", head,
                 "|---|" + "---:|" * len(CASE_LABELS)]
        for key, label in ROWS:
            cells = [fmt(v) for v in self.values[key]]
            lines.append(f"| {label} | {' | '.join(cells)} |")
        return "\n".join(lines) + "\n"


def fmt(v) -> str:
    """Table cell text: 6 significant digits, "did not settle" for None.

    Parameters
    ----------
    v : float or None

    Returns
    -------
    str
    """
    return "did not settle" if v is None else f"{v:.6g}"


@dataclass
class StudyResult:
    """Tables 3.3–3.5 and the files written.

    Attributes
    ----------
    tables : dict
        Parameter name → :class:`StudyTable`.
    files : list of pathlib.Path
        CSV, Markdown and PNG files written (empty without ``out_dir``).
    """

    tables: dict
    files: list = field(default_factory=list)




def _write_csv(path: Path, table: StudyTable) -> Path:
    import io

    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(["characteristic", *[f"{f:g}x {table.parameter}" for f in FACTORS]])
    for key, _ in ROWS:
        w.writerow([key, *["" if v is None else repr(float(v)) for v in table.values[key]]])
    return write_text(path, buf.getvalue())


def figure(table: StudyTable, signal: str, number: str):
    """Figure 3.6–3.11: ``signal`` (``"body_acceleration"`` or ``"z1"``) for the three cases.

    Parameters
    ----------
    table : StudyTable
    signal : str
    number : str
        Seed figure number for the title.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 4))
    for label, res in zip(CASE_LABELS, table.results):
        name = "baseline" if label == "baseline" else f"{label} of {table.description}"
        ax.plot(res.t, res[signal], label=name)
    what = "Acceleration" if signal == "body_acceleration" else "Displacement"
    ax.set_title(f"Figure {number}: {what} response for different {table.description} (0.06 m bump)")
    ax.set_xlabel("time [s]")
    ax.set_ylabel(LABELS[signal])
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    return fig


def parametric_study(model="passive", params=None, runway: RunwayInput | None = None, *,
                     t_end: float = 5.0, dt: float = 1e-3, out_dir=None, progress: bool = False,
                     **overrides) -> StudyResult:
    """Run the seed's parametric study (m2, k1, c1 at 50 %, 100 %, 200 %) of a quarter gear.

    Parameters
    ----------
    model : str or Model
        A small-motion quarter gear with parameters m2, k1, c1 (default ``"passive"``).
    params : ParameterGroup, optional
        Baseline (default the model's defaults).
    runway : RunwayInput, optional
        Excitation (default the 0.06 m × 44 m bump at 55 m/s from 0.5 s).
    t_end, dt : float
        Run length and output interval [s].
    out_dir : path-like, optional
        If given, write ``table_3_3.csv``/``.md`` … and ``figure_3_6.png`` … there.
    progress : bool
        Show a progress bar.
    **overrides : float
        Parameter overrides of the baseline.

    Returns
    -------
    StudyResult

    Examples
    --------
    >>> s = parametric_study()
    >>> round(s.tables["c1"].values["body_mode_natural_frequency_rad_s"][1], 3)
    5.462
    """
    m = as_model(model)
    base = m.params(params, **overrides)
    runway = runway or Bump()
    tables = {}
    bar = tqdm(total=3 * len(FACTORS), desc="parametric study", unit="run", disable=not progress)
    for name, (number, _, _, description) in STUDIES.items():
        results = []
        for f, label in zip(FACTORS, CASE_LABELS):
            results.append(simulate(m, base.replace(**{name: f * getattr(base, name)}), runway,
                                    t_end=t_end, dt=dt, label=label))
            bar.update()
        metrics = [r.metrics().to_dict() for r in results]
        values = {key: [m[key] for m in metrics] for key, _ in ROWS}
        tables[name] = StudyTable(number, name, description, values, results)
    bar.close()
    study = StudyResult(tables)
    if out_dir is not None:
        out = Path(out_dir)
        out.mkdir(parents=True, exist_ok=True)
        for name, (number, fig_a, fig_d, _) in STUDIES.items():
            t = tables[name]
            stem = f"table_{number.replace('.', '_')}"
            study.files.append(_write_csv(out / f"{stem}.csv", t))
            study.files.append(write_text(out / f"{stem}.md", t.markdown()))
            for signal, number_f in (("body_acceleration", fig_a), ("z1", fig_d)):
                path = out / f"figure_{number_f.replace('.', '_')}.png"
                study.files.append(save(figure(t, signal, number_f), path))
    return study
