"""Figures and renders, from values: a run's figures (:mod:`~gtsom_nav.plots.run`), a sweep's
(:mod:`~gtsom_nav.plots.sweep`), the GTSOM's
behaviour over its test streams (:mod:`~gtsom_nav.plots.gtsom_dynamics`), pictures of a
world (:mod:`~gtsom_nav.plots.render`) and animated episodes (:mod:`~gtsom_nav.plots.animate`).

matplotlib loads on first use (:func:`~gtsom_nav.plots.figures.pyplot`), Pillow likewise.
"""
