"""Numbers from runs: the statistics of sweeps and reports (:mod:`~gtsom_nav.analysis.stats`),
the summaries of one run's rows (:mod:`~gtsom_nav.analysis.runs`), what a GTSOM network
learnt and a recorder of it over a stream (:mod:`~gtsom_nav.analysis.gtsom`), and the input
streams the GTSOM is judged on (:mod:`~gtsom_nav.analysis.streams`).

Pure numpy over plain values: imports nothing of gtsom_nav. The constants live in
:mod:`~gtsom_nav.analysis.constants`, without numpy.
"""

from __future__ import annotations

import importlib
from typing import Any

#: The names, by the module that defines them: imported on first use (PEP 562), so that
#: ``import gtsom_nav.analysis`` costs no numpy until a statistic is asked for.
_LAZY = {
    "BOOTSTRAP_REPS": "constants",
    "BOOTSTRAP_SEED": "constants",
    "CONFIDENCE": "constants",
    "CURVE_PERIOD": "constants",
    "EVAL_AVERAGE_LAST": "constants",
    "SUCCESS_WINDOW": "constants",
    "greedy_rates": "runs",
    "summarize": "runs",
    "summarize_evaluation": "runs",
    "bootstrap_band": "stats",
    "interquartile_mean": "stats",
    "median": "stats",
    "moving_average": "stats",
    "stratified_bootstrap_ci": "stats",
}


def __getattr__(name: str) -> Any:
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'gtsom_nav.analysis' has no attribute {name!r}")
    value = getattr(importlib.import_module(f"gtsom_nav.analysis.{module}"), name)
    globals()[name] = value
    return value


__all__ = [
    "BOOTSTRAP_REPS",
    "BOOTSTRAP_SEED",
    "CONFIDENCE",
    "CURVE_PERIOD",
    "EVAL_AVERAGE_LAST",
    "SUCCESS_WINDOW",
    "bootstrap_band",
    "greedy_rates",
    "interquartile_mean",
    "median",
    "moving_average",
    "stratified_bootstrap_ci",
    "summarize",
    "summarize_evaluation",
]
