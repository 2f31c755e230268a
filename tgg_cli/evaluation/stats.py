"""Accuracy with confidence intervals, and the paper's figures to compare with."""

from __future__ import annotations

import math

# Paul et al. 2017, §4.2
PAPER = {"all": 0.925, "short": 0.902, "long": 0.947}
CHANCE = 1.0 / 27.0  # 1/9 for the object times 1/3 for the action


def wilson_interval(k: int, n: int, z: float = 1.96) -> tuple[float, float]:
    """95 % Wilson score interval for k successes out of n trials."""
    if n == 0:
        return (0.0, 1.0)
    p = k / n
    denom = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom
    return (max(0.0, centre - half), min(1.0, centre + half))


def rate(k: int, n: int) -> dict[str, float | int | list[float]]:
    lo, hi = wilson_interval(k, n)
    return {"correct": k, "n": n, "accuracy": (k / n) if n else 0.0, "ci95": [lo, hi]}
