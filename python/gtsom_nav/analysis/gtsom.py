"""What a GTSOM network learnt, as plain values."""

from __future__ import annotations

from typing import Any

__all__ = ["group_of_units"]


def group_of_units(gtsom: Any) -> dict[int, int]:
    """Each unit's group (0-based) by unit id, of a :class:`gtsom_nav.Gtsom`."""
    return dict(zip(gtsom.ids.tolist(), gtsom.group_labels().tolist()))
