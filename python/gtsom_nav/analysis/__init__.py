"""Numbers from runs: the statistics of sweeps and reports (:mod:`~gtsom_nav.analysis.stats`),
the summaries of one run's rows (:mod:`~gtsom_nav.analysis.runs`), what a GTSOM network
learnt and a recorder of it over a stream (:mod:`~gtsom_nav.analysis.gtsom`), and the input
streams the GTSOM is judged on (:mod:`~gtsom_nav.analysis.streams`).

Pure numpy over plain values: imports nothing of gtsom_nav.
"""

from gtsom_nav.analysis.runs import greedy_rates, summarize, summarize_evaluation
from gtsom_nav.analysis.stats import (
    BOOTSTRAP_REPS,
    BOOTSTRAP_SEED,
    CONFIDENCE,
    CURVE_PERIOD,
    EVAL_AVERAGE_LAST,
    SUCCESS_WINDOW,
    bootstrap_band,
    interquartile_mean,
    median,
    moving_average,
    stratified_bootstrap_ci,
)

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
