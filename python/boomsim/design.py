"""Axes over scenario keys and the designs that combine them into runs.

An axis is a scenario key (any key `boomsim run --set` takes, e.g. ``boom.K_x_N_per_m``) with
either a list of values or a distribution. Every axis maps a number u in [0, 1) to a value, its
inverse cumulative distribution, so that all three designs share one definition:

- ``grid``: the full Cartesian product of the axes' values (lists, linspace, logspace only),
  the last axis varying fastest;
- ``lhs``: a Latin hypercube of N points in [0, 1)^d (scipy.stats.qmc.LatinHypercube, seeded),
  mapped through each axis: every axis is cut into N equally likely strata and each stratum is
  sampled once;
- ``monte_carlo``: N independent uniform points (numpy's PCG64 generator, seeded), mapped the same
  way.

The same file and seed give the same runs, in the same order, on any machine.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import numpy as np
from scipy import stats
from scipy.stats import qmc

from .strict_yaml import Node, SpecError

DESIGNS = ("grid", "lhs", "monte_carlo")
_DISCRETE = ("values", "linspace", "logspace")
_CONTINUOUS = ("uniform", "loguniform", "normal", "lognormal")


@dataclass
class Axis:
    key: str                 # the scenario key
    kind: str                # values | linspace | logspace | uniform | loguniform | normal | lognormal
    values: list = field(default_factory=list)  # discrete kinds: the values, in order
    a: float = 0.0           # continuous kinds: the distribution's two parameters
    b: float = 0.0

    @property
    def discrete(self) -> bool:
        return self.kind in _DISCRETE

    def value_at(self, u: float):
        """The axis's value at the probability u in [0, 1) (its inverse CDF)."""
        if self.discrete:
            return self.values[min(int(u * len(self.values)), len(self.values) - 1)]
        if self.kind == "uniform":
            return self.a + u * (self.b - self.a)
        if self.kind == "loguniform":
            return math.exp(math.log(self.a) + u * (math.log(self.b) - math.log(self.a)))
        # Normal and log-normal: u = 0 would be -inf; the generators never return exactly 0 for
        # a continuous design, but clip to the open interval all the same.
        z = float(stats.norm.ppf(min(max(u, 1e-300), 1.0 - 1e-16)))
        if self.kind == "normal":
            return self.a + self.b * z
        return math.exp(self.a + self.b * z)  # lognormal: ln(value) ~ N(a, b)

    def describe(self) -> dict:
        if self.discrete:
            return {"key": self.key, "kind": self.kind, "values": self.values}
        names = {"uniform": ("min", "max"), "loguniform": ("min", "max"),
                 "normal": ("mean", "sd"), "lognormal": ("mu_ln", "sigma_ln")}[self.kind]
        return {"key": self.key, "kind": self.kind, names[0]: self.a, names[1]: self.b}


@dataclass
class Design:
    kind: str
    axes: list[Axis]
    samples: int | None = None
    seed: int | None = None

    def points(self) -> list[list]:
        """The runs' axis values, one list per run in the design's order."""
        if self.kind == "grid":
            return [list(p) for p in itertools.product(*[a.values for a in self.axes])]
        d = len(self.axes)
        if self.kind == "lhs":
            u = qmc.LatinHypercube(d=d, seed=np.random.default_rng(self.seed)).random(self.samples)
        else:
            u = np.random.default_rng(self.seed).random((self.samples, d))
        return [[ax.value_at(float(u[i, j])) for j, ax in enumerate(self.axes)]
                for i in range(self.samples)]

    def describe(self) -> dict:
        out = {"kind": self.kind, "axes": [a.describe() for a in self.axes]}
        if self.kind != "grid":
            out["samples"] = self.samples
            out["seed"] = self.seed
        return out


def read_axis(key: str, node: Node) -> Axis:
    """One axis: `KEY: [v1, v2, ...]` or `KEY: {values|linspace|logspace|uniform|...: ...}`."""
    if not node.is_map():
        return Axis(key, "values", _values(node))
    m = node.map()
    kinds = [k for k in m.keys() if k in _DISCRETE + _CONTINUOUS]
    if len(kinds) != 1 or len(m.keys()) != 1:
        raise node.error(
            "a map with the keys " + " ".join(m.keys()) if m.keys() else "an empty map",
            "one of: a list of values, or a map with one key of " + ", ".join(_DISCRETE + _CONTINUOUS))
    kind = kinds[0]
    v = m.get(kind)
    if kind == "values":
        return Axis(key, kind, _values(v))
    if kind in ("linspace", "logspace"):
        items = v.items("[first, last, count]")
        if len(items) != 3:
            raise v.error(f"a list of {len(items)}", "[first, last, count]")
        positive = kind == "logspace"
        first = items[0].number(0.0 if positive else None, lo_open=positive)
        last = items[1].number(0.0 if positive else None, lo_open=positive)
        n = items[2].integer(1, 100000)
        if n == 1:
            values = [first]
        elif kind == "linspace":
            values = [float(x) for x in np.linspace(first, last, n)]
        else:
            values = [float(x) for x in np.geomspace(first, last, n)]
        return Axis(key, kind, values)
    pair = v.items("[a, b]")
    if len(pair) != 2:
        raise v.error(f"a list of {len(pair)}", "two numbers")
    if kind == "uniform":
        a = pair[0].number()
        b = pair[1].number()
        if not b > a:
            raise pair[1].error(repr(b), f"a maximum above the minimum {a!r}")
    elif kind == "loguniform":
        a = pair[0].number(0.0, lo_open=True)
        b = pair[1].number(0.0, lo_open=True)
        if not b > a:
            raise pair[1].error(repr(b), f"a maximum above the minimum {a!r}")
    elif kind == "normal":
        a = pair[0].number()
        b = pair[1].number(0.0, lo_open=True)
    else:
        a = pair[0].number()
        b = pair[1].number(0.0, lo_open=True)
    return Axis(key, kind, a=a, b=b)


def _values(node: Node) -> list:
    items = node.items("a list of values or a map (values, linspace, logspace, uniform, ...)")
    if not items:
        raise node.error("an empty list", "one value or more")
    out = []
    for i in items:
        if not i.is_scalar():
            raise i.error("a list or map", "a number, a text or true/false")
        text = i.scalar_text()
        try:
            out.append(i.integer() if i.node.style is None and text.lstrip("+-").isdigit()
                       else i.number())
        except SpecError:
            out.append(text)  # a text value (e.g. a boom model name), passed on as written
    return out


def read_design(m, axes_node: Node) -> Design:
    """The design from a sweep map's `design`, `samples`, `seed` and `axes` keys."""
    kind_node = m.get("design")
    kind = kind_node.choice(list(DESIGNS)) if kind_node is not None else "grid"
    amap = axes_node.map("a map of scenario keys to values or distributions")
    if not amap.keys():
        raise axes_node.error("an empty map", "one axis or more")
    axes = [read_axis(k, amap.get(k)) for k in amap.keys()]
    amap.finish()
    samples = m.get("samples")
    seed = m.get("seed")
    if kind == "grid":
        for k, ax in zip(amap.keys(), axes):
            if not ax.discrete:
                raise amap.get(k).error(f"a {ax.kind} distribution",
                                        "values, linspace or logspace (a grid takes lists; "
                                        "use design: lhs or monte_carlo for distributions)")
        for extra, name in ((samples, "samples"), (seed, "seed")):
            if extra is not None:
                raise extra.error(f"'{name}' with design: grid",
                                  "no samples or seed (a grid runs every combination)")
        n = math.prod(len(a.values) for a in axes)
        if n > 1_000_000:
            raise axes_node.error(f"a grid of {n} runs", "at most 1,000,000 runs")
        return Design(kind, axes)
    if samples is None:
        raise m.owner.error("no such key", f"a required key 'samples' for design: {kind}",
                            key=m.owner._child_path("samples"))
    if seed is None:
        raise m.owner.error("no such key", f"a required key 'seed' for design: {kind} "
                            "(the same seed gives the same runs)",
                            key=m.owner._child_path("seed"))
    return Design(kind, axes, samples.integer(1, 1_000_000), seed.integer(0, 2**63 - 1))
