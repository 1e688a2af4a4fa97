"""Intervals for success rates: Wilson's score interval for a rate, and a paired difference between two policies
evaluated on the same episodes (task, env seed) with a t interval over those pairs."""

import math
from dataclasses import dataclass

from scipy import stats

Z95 = 1.959963984540054  # the standard normal's 97.5 % quantile


@dataclass(frozen=True)
class Rate:
    """`successes` of `n` episodes, the rate and its Wilson 95 % interval [low, high]."""

    successes: int
    n: int
    rate: float
    low: float
    high: float


def wilson(successes: int, n: int, z: float = Z95) -> Rate:
    """Wilson's score interval: (p + z^2/2n -+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n), p = successes / n."""
    if not 0 <= successes <= n or n == 0:
        raise ValueError(f"need 0 <= successes <= n and n > 0, got {successes} of {n}")
    rate = successes / n
    centre = rate + z * z / (2 * n)
    half = z * math.sqrt(rate * (1 - rate) / n + z * z / (4 * n * n))
    scale = 1 + z * z / n
    low, high = (centre - half) / scale, (centre + half) / scale
    return Rate(successes, n, rate, max(0.0, min(rate, low)), min(1.0, max(rate, high)))  # rounding: keep p inside


@dataclass(frozen=True)
class Difference:
    """Mean of a - b over `n` paired episodes, with its 95 % t interval [low, high]."""

    mean: float
    n: int
    low: float
    high: float

    @property
    def within_noise(self) -> bool:
        """The interval holds zero: no difference shown."""
        return self.low <= 0 <= self.high


def paired_difference(a: list[float], b: list[float]) -> Difference:
    """a[i] - b[i] (success, or a success rate over training seeds, of the same episode i) averaged, with the
    interval mean +- t_{0.975, n-1} * sd / sqrt(n); all-equal differences give a zero-width interval."""
    if len(a) != len(b) or len(a) < 2:
        raise ValueError(f"need two equal-length lists of >= 2 paired values, got {len(a)} and {len(b)}")
    diffs = [x - y for x, y in zip(a, b, strict=True)]
    n = len(diffs)
    mean = sum(diffs) / n
    sd = math.sqrt(sum((d - mean) ** 2 for d in diffs) / (n - 1))
    half = float(stats.t.ppf(0.975, n - 1)) * sd / math.sqrt(n)
    return Difference(mean, n, mean - half, mean + half)
