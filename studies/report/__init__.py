"""The results report: every measurement behind docs/results.md, rerunnable.

:func:`build_report` runs each *method* of each *study* over the same seeds as an ordinary
sweep, then writes a markdown report from a template and the figures
(:mod:`~studies.report.writer`: running in ``running``, tables and bars in ``tables``, the
template's text in ``markdown``, figures in ``figure``); the measures and statistics are
:mod:`~studies.report.measures`. The studies of docs/results.md, and its prose,
live outside the package: studies/run_report.py and studies/report/results.template.md.
"""

from studies.report.markdown import check_template, default_template, write_markdown
from studies.report.measures import (
    GROUP_RANGE,
    Method,
    MethodSummary,
    RunMeasures,
    Study,
    dqn_budget,
    measure_run,
    typical_seed,
)
from studies.report.running import run_study
from studies.report.tables import bars
from studies.report.writer import build_report

__all__ = [
    "GROUP_RANGE",
    "Method",
    "MethodSummary",
    "RunMeasures",
    "Study",
    "bars",
    "build_report",
    "check_template",
    "default_template",
    "dqn_budget",
    "measure_run",
    "run_study",
    "typical_seed",
    "write_markdown",
]
