"""Experiments: one run into a run folder (:mod:`~gtsom_nav.experiments.run`), where runs
execute (:mod:`~gtsom_nav.experiments.backends`), sweeps of runs
(:mod:`~gtsom_nav.experiments.plan`, :mod:`~gtsom_nav.experiments.sweep`), baselines on the
same task
(:mod:`~gtsom_nav.experiments.baselines`) and the GTSOM demo
(:mod:`~gtsom_nav.experiments.demo`). Import the module you need: nothing loads here.
"""
