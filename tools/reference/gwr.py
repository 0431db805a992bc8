"""A plain Grow-When-Required network (Marsland, Shapiro & Nehmzow 2002), in numpy.

The yardstick for the GTSOM's growth and quantization error: the same streams fed to both,
one input at a time. Not part of the package: it is a reference, kept short and literal.

Marsland et al. 2002, "A self-organising network that grows when required", Neural Networks
15(8-9): winner s and second t; connect s-t (age 0); activity a = exp(-||x - w_s||); if
a < a_T and the winner's firing counter h_s < h_T, insert r at (w_s + x)/2 with edges r-s,
r-t and drop s-t; otherwise move s by e_b*h_s and its neighbours by e_n*h_n. Age s's edges,
drop those older than a_max and the nodes left without edges. Firing counters fall while a
node fires: dh = tau*(kappa*(1 - h) - 1), tau_b for the winner and tau_n for its neighbours.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class GwrParams:
    activity_threshold: float = 0.9  #: a_T: insert when exp(-distance) < a_T (the paper's 0.9)
    firing_threshold: float = 0.1  #: h_T: insert only when the winner has fired enough
    winner_rate: float = 0.1  #: e_b
    neighbour_rate: float = 0.01  #: e_n
    tau_winner: float = 0.3  #: tau_b, firing-counter rate of the winner
    tau_neighbour: float = 0.1  #: tau_n, of its neighbours
    kappa: float = 1.05  #: firing-counter recovery constant
    max_edge_age: int = 50  #: a_max, steps


class Gwr:
    """A GWR over inputs of dimension ``dim``; ``rng`` places the first two nodes."""

    def __init__(self, dim: int, params: GwrParams | None = None, *, seed: int = 0) -> None:
        self.p = params or GwrParams()
        rng = np.random.default_rng(seed)
        self.w = rng.random((2, dim))
        self.h = np.ones(2)
        self.edges: dict[tuple[int, int], int] = {(0, 1): 0}

    @property
    def n_units(self) -> int:
        return len(self.w)

    def winners(self, x: np.ndarray) -> np.ndarray:
        """The winning node of each row of ``x`` (no learning)."""
        d = ((x[:, None, :] - self.w[None, :, :]) ** 2).sum(axis=2)
        return d.argmin(axis=1)

    def quantization_error(self, x: np.ndarray) -> float:
        """Mean distance of the rows of ``x`` to their winners."""
        d = np.sqrt(((x[:, None, :] - self.w[None, :, :]) ** 2).sum(axis=2))
        return float(d.min(axis=1).mean())

    def neighbours(self, i: int) -> list[int]:
        return [b if a == i else a for (a, b) in self.edges if i in (a, b)]

    def step(self, x: np.ndarray) -> int:
        p = self.p
        d = np.sqrt(((self.w - x) ** 2).sum(axis=1))
        order = np.argsort(d, kind="stable")
        s, t = int(order[0]), int(order[1])
        self.edges[(min(s, t), max(s, t))] = 0
        if np.exp(-d[s]) < p.activity_threshold and self.h[s] < p.firing_threshold:
            r = self.n_units
            self.w = np.vstack([self.w, 0.5 * (self.w[s] + x)])
            self.h = np.append(self.h, 1.0)
            del self.edges[(min(s, t), max(s, t))]
            self.edges[(s, r)] = 0
            self.edges[(t, r)] = 0
        else:
            self.w[s] += p.winner_rate * self.h[s] * (x - self.w[s])
            for n in self.neighbours(s):
                self.w[n] += p.neighbour_rate * self.h[n] * (x - self.w[n])
        self.h[s] += p.tau_winner * (p.kappa * (1.0 - self.h[s]) - 1.0)
        for n in self.neighbours(s):
            self.h[n] += p.tau_neighbour * (p.kappa * (1.0 - self.h[n]) - 1.0)
        for e in list(self.edges):
            if s in e:
                self.edges[e] += 1
                if self.edges[e] > p.max_edge_age:
                    del self.edges[e]
        self._drop_isolated(keep=s)
        return s

    def groups(self) -> int:
        """Connected components of the node graph."""
        parent = list(range(self.n_units))

        def find(i: int) -> int:
            while parent[i] != i:
                parent[i] = parent[parent[i]]
                i = parent[i]
            return i

        for a, b in self.edges:
            parent[find(a)] = find(b)
        return len({find(i) for i in range(self.n_units)})

    def _drop_isolated(self, keep: int) -> None:
        linked = {i for e in self.edges for i in e} | {keep}
        if len(linked) == self.n_units:
            return
        kept = sorted(linked)
        remap = {old: new for new, old in enumerate(kept)}
        self.w = self.w[kept]
        self.h = self.h[kept]
        self.edges = {(remap[a], remap[b]): age for (a, b), age in self.edges.items()}
