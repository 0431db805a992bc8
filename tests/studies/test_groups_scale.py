"""The groups' scale (studies/run_groups_scale.py, docs/design.md "Groups"): a cluster that
holds a single unit is linked to another cluster, so the groups never outnumber the clusters
of two or more units, and wider clusters hold more units."""

from __future__ import annotations

from studies import run_groups_scale as study


def test_a_cluster_of_one_unit_never_stands_as_a_group_of_its_own():
    rows = [study.measure(seed, 0.03, 60_000) for seed in range(6)]
    assert any(r["single"] for r in rows) and any(not r["single"] for r in rows)  # both cases
    for r in rows:
        assert sum(r["per_cluster"]) == r["units"]
        assert 1 <= r["groups"] <= study.CLUSTERS - r["single"], r


def test_wider_clusters_hold_more_units_each():
    narrow = study.measure(4, 0.03, 60_000)
    wide = study.measure(4, 0.06, 60_000)
    assert min(wide["per_cluster"]) > max(narrow["per_cluster"])
    assert study.measure(4, 0.03, 60_000) == narrow  # the same seed, the same network
