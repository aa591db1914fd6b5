"""The camera's probabilistic non-detection model P(z = D̄ | s, τ) (paper eqs. 7-9).

For a pose s = (x, y, φ) and a cell centre τ at distance d and bearing θ relative to φ:

- distance model  D = exp(-σ d² / d_max²)
- angle model     A = β / (2 α Γ(1/β)) · exp(-(|θ| / α)^β)   (peak ≈ 0.503 for β = 100, α = 1)
  or, with ``peak_one``, A = exp(-(|θ| / α)^β)
- P(D̄ | s, τ) = 1 - p_dmax · D · A, and 1 for cells closer than d_min.
- With the range cut-off (DESIGN §4 "Range"), also 1 beyond d_max: hard in the belief
  update, a logistic of width ``range_cutoff_width`` in the planner's J (so gradients exist).
"""

from __future__ import annotations

import jax
import jax.numpy as jnp
from jax.scipy.special import gammaln

_TINY = 1e-12
_ANGLE_CLAMP = 2.0
"""(|θ|/α) is clamped here before the power: beyond it exp(-x^β) is 0 anyway for β >= 30,
and an unclamped x^β overflows float32 and turns the gradient into NaN."""


def wrap_angle(a: jax.Array) -> jax.Array:
    """Angles wrapped to [-π, π)."""
    return (a + jnp.pi) % (2 * jnp.pi) - jnp.pi


def distance_model(d: jax.Array, sigma: jax.Array, d_max: jax.Array) -> jax.Array:
    """D = exp(-σ d² / d_max²), any shape, float32."""
    return jnp.exp(-sigma * d**2 / d_max**2)


def angle_model(
    theta: jax.Array, alpha: jax.Array, beta: jax.Array, peak_one: bool = False
) -> jax.Array:
    """A(θ): the generalised-Gaussian field-of-view model, any shape, float32."""
    x = jnp.minimum(jnp.abs(theta) / alpha, _ANGLE_CLAMP)
    shape = jnp.exp(-jnp.power(x, beta))
    if peak_one:
        return shape
    return beta / (2.0 * alpha * jnp.exp(gammaln(1.0 / beta))) * shape


def peak_one_of(choice: str, model_peak_one: bool) -> bool:
    """Whether a part whose angle model is ``choice`` (one of ``config.ANGLE_PEAKS``: "model",
    "as_written", "one") uses the peak-1 form, given the robot's model ``model_peak_one``."""
    if choice == "model":
        return model_peak_one
    return choice == "one"


def detection_probability(
    pose: jax.Array,
    points: jax.Array,
    sigma: jax.Array,
    d_max: jax.Array,
    d_min: jax.Array,
    alpha: jax.Array,
    beta: jax.Array,
    p_dmax: jax.Array,
    peak_one: bool = False,
    cutoff_width: jax.Array | None = None,
    hard_cutoff: bool = False,
) -> jax.Array:
    """p_dmax · D · A for each point, 0 closer than d_min.

    Args:
      pose: (3,) float32 robot/camera state (x, y, φ).
      points: (..., 2) float32 positions τ.
      cutoff_width: if given, p is multiplied by the logistic σ((d_max - d) / width).
      hard_cutoff: p = 0 beyond d_max.
    Returns:
      (...,) float32 in [0, p_dmax · max A].
    """
    delta = points - pose[:2]
    d = jnp.sqrt(jnp.sum(delta**2, axis=-1) + _TINY)
    theta = wrap_angle(jnp.arctan2(delta[..., 1], delta[..., 0]) - pose[2])
    p = p_dmax * distance_model(d, sigma, d_max) * angle_model(theta, alpha, beta, peak_one)
    if cutoff_width is not None:
        p = p * jax.nn.sigmoid((d_max - d) / cutoff_width)
    if hard_cutoff:
        p = jnp.where(d > d_max, 0.0, p)
    return jnp.where(d < d_min, 0.0, p)


def non_detection(
    pose: jax.Array,
    points: jax.Array,
    params,
    peak_one: bool = False,
    beta: jax.Array | None = None,
    range_cutoff: str = "off",
) -> jax.Array:
    """P(D̄ | s, τ) for each point; ``params`` is a :class:`avs_jax.config.Params`.

    Args:
      pose: (3,) float32.
      points: (..., 2) float32.
      beta: optional override of the angle model's β (the planner's smoothed model).
      range_cutoff: "off", "hard" (P(D̄) = 1 beyond d_max) or "smooth" (a logistic of
        width ``params.range_cutoff_width`` around d_max).
    Returns:
      (...,) float32 in [0, 1].
    """
    return 1.0 - detection_probability(
        pose,
        points,
        params.sigma,
        params.d_max,
        params.d_min,
        params.alpha,
        params.beta if beta is None else beta,
        params.p_dmax,
        peak_one,
        params.range_cutoff_width if range_cutoff == "smooth" else None,
        range_cutoff == "hard",
    )
