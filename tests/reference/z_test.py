"""The statistical rule of DESIGN.md for two independent Monte Carlo estimates
of one image: a per-pixel two-sample Z test with a Sidak-corrected
alpha = 0.01, passing when >= 99.75% of the pixel channels pass.

It is the criterion of Mitsuba 3's render tests (src/render/tests/
test_renders.py: z_test() and test_render()), there applied to one render
against a reference whose per-pixel variance comes from Mitsuba's moment
integrator. Here neither side is a reference: each side is K independent
renders (different seeds), whose mean is the estimate and whose sample
variance over the K renders, divided by K, is the variance of that mean. The
statistic is z = |mean_a - mean_b| / sqrt(var_a + var_b), its two-sided
p-value erfc(z / sqrt 2). As in Mitsuba the Sidak correction counts pixels
(1 - (1 - alpha)^(1 / pixels)) and each side's per-sample variance is floored
at 1e-4 (a pixel that every sample sees alike would otherwise divide by 0).

With the variance estimated from K renders the statistic is closer to a
Student t with about 2 (K - 1) degrees of freedom than to a normal; K >= 8 keeps
its heavier tails well below the 0.25% of channels the rule allows to fail.
"""
import math
from dataclasses import dataclass

import numpy as np

ALPHA = 0.01
PASS_FRACTION = 0.9975
SAMPLE_VARIANCE_FLOOR = 1e-4


@dataclass
class Estimate:
    """One side: the mean of K renders and the variance of that mean."""
    mean: np.ndarray       # (height, width, channels)
    variance: np.ndarray   # variance of `mean`, same shape
    renders: int
    spp: int               # samples per pixel of each render


def estimate(renders, spp):
    """The Estimate of a stack of independent renders (K, height, width, channels)."""
    stack = np.asarray(renders, dtype=np.float64)
    k = stack.shape[0]
    if k < 2:
        raise ValueError("the variance needs at least two independent renders")
    per_render = np.maximum(stack.var(axis=0, ddof=1), SAMPLE_VARIANCE_FLOOR / spp)
    return Estimate(stack.mean(axis=0), per_render / k, k, spp)


@dataclass
class Result:
    z: np.ndarray          # per pixel channel
    p_value: np.ndarray
    passed: np.ndarray     # p_value > alpha_sidak
    alpha_sidak: float
    pass_fraction: float
    ok: bool


def z_test(a, b, alpha=ALPHA, pass_fraction=PASS_FRACTION):
    """Two-sample Z test of Estimates `a` and `b`, pixel channel by pixel channel."""
    if a.mean.shape != b.mean.shape:
        raise ValueError(f"image shapes differ: {a.mean.shape} and {b.mean.shape}")
    z = np.abs(a.mean - b.mean) / np.sqrt(a.variance + b.variance)
    p_value = np.vectorize(math.erfc)(z / math.sqrt(2.0))
    pixels = a.mean.shape[0] * a.mean.shape[1]
    alpha_sidak = 1.0 - (1.0 - alpha) ** (1.0 / pixels)
    passed = p_value > alpha_sidak
    fraction = float(np.count_nonzero(passed)) / passed.size
    return Result(z, p_value, passed, alpha_sidak, fraction, fraction >= pass_fraction)


def worst(result, a, b, count=5):
    """Lines describing the `count` pixel channels of largest z."""
    order = np.argsort(result.z, axis=None)[::-1][:count]
    lines = []
    for flat in order:
        y, x, c = np.unravel_index(flat, result.z.shape)
        lines.append(
            f"  pixel ({x}, {y}) {'RGB'[c]}: {a.mean[y, x, c]:.5f} +- {math.sqrt(a.variance[y, x, c]):.5f}"
            f" vs {b.mean[y, x, c]:.5f} +- {math.sqrt(b.variance[y, x, c]):.5f},"
            f" z = {result.z[y, x, c]:.2f}, p = {result.p_value[y, x, c]:.2e}")
    return lines
