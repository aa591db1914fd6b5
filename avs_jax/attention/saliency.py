"""The attention modes: how bottom-up (AIM) and top-down (backprojection) maps make f.

- ``BU``: f = info′ (AIM thresholded at its ``th_AIM`` percentile), computed on the host.
- ``TD``: f = bp, the template histogram backprojected on the image, on device.
- ``BU+TD``: f = η(ω_a info′ + ω_b bp), info′ scaled to [0, 1] by its maximum first.
- ``BU+BU*TD`` (the paper's BU+BU⊙TD): the image is masked by M = [info′ > 0], the masked
  image is backprojected (masked pixels give 0), then combined as in BU+TD.

NOSAL and PRIOR use no saliency. Which map a method uses is its
:class:`~avs_jax.methods.Method` entry's flags.
"""

from __future__ import annotations

import os
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np

from avs_jax.attention.aim import AimPool, load_basis, threshold_percentile
from avs_jax.attention.backprojection import backproject
from avs_jax.config import ConfigError
from avs_jax.methods import Method


def _unit(x: jax.Array) -> jax.Array:
    top = jnp.max(x)
    return jnp.where(top > 0, x / jnp.where(top > 0, top, 1.0), 0.0)


def saliency_map(
    method: Method,
    rgb: jax.Array,
    info_prime: jax.Array | None,
    hist: jax.Array | None,
    omega_a: jax.Array,
    omega_b: jax.Array,
    binarize: bool = False,
    chromaticity_first: bool = False,
) -> jax.Array:
    """f for one image under an attending ``method`` (static).

    Args:
      rgb: (H, W, 3) uint8 image; info_prime: (H, W) float32 thresholded AIM map (bottom-up
        methods); hist: (bins, bins, bins) float32 template histogram (top-down methods).
    Returns:
      (H, W) float32 f >= 0.
    """
    if not method.attends:
        raise ValueError(f"method {method.name!r} has no saliency")
    if not method.top_down:
        return _unit(info_prime)
    if not method.bottom_up:
        return backproject(rgb, hist, chromaticity_first, binarize)
    info = _unit(info_prime)
    if method.masked:
        mask = info > 0
        masked = jnp.where(mask[..., None], rgb, jnp.zeros_like(rgb))
        bp = jnp.where(mask, backproject(masked, hist, chromaticity_first, binarize), 0.0)
    else:
        bp = backproject(rgb, hist, chromaticity_first, binarize)
    return _unit(omega_a * info + omega_b * bp)


BUILTIN_BASIS = Path(__file__).resolve().parent / "data" / "basis_room_21x21x3_25.npz"


def basis_path(name: str) -> Path:
    """``attention.basis``: "builtin" (our shipped ICA basis) or a .npz / .mat file."""
    path = BUILTIN_BASIS if name == "builtin" else Path(name)
    if path.is_dir():
        raise ConfigError(f"attention.basis = '{name}': {path} is a folder, not a basis file")
    if not path.is_file():
        raise ConfigError(f"attention.basis = '{name}': basis file {path} not found")
    return path


def load_attention_basis(name: str) -> np.ndarray:
    """The AIM basis named by ``attention.basis``, (n, p, p, 3) float64; ConfigError if bad."""
    try:
        return load_basis(basis_path(name), dtype=np.float64)
    except ValueError as e:
        if isinstance(e, ConfigError):
            raise
        raise ConfigError(f"attention.basis = '{name}': {e}") from e


def check_camera_fits(basis: np.ndarray, width: int, height: int) -> None:
    """ConfigError unless the camera image is at least as large as the AIM filters."""
    p = int(basis.shape[1])
    for field, value in (("camera.width", width), ("camera.height", height)):
        if value < p:
            raise ConfigError(
                f"{field} = {value} is smaller than the AIM basis filters "
                f"({p} x {p}); AIM methods need >= {p}"
            )


class HostAim:
    """The host side of BU attention, for ``jax.pure_callback``.

    Called with (..., H, W, 3) uint8 images and (...) bool ``active`` flags (the leading axes
    are the worlds of a vmapped batch), it returns (..., H, W) float32 info′: AIM on a thread
    pool, thresholded at the ``th_aim`` quantile, zeros for inactive worlds (not computed).
    """

    def __init__(self, basis: np.ndarray, bins: int, th_aim: float, workers: int = 0):
        self.patch = int(basis.shape[1])
        self.th_aim = th_aim
        self.pool = AimPool(basis, workers=workers or (os.cpu_count() or 1), bins=bins)

    def __call__(self, rgb: np.ndarray, active: np.ndarray) -> np.ndarray:
        rgb = np.asarray(rgb)
        lead, (h, w) = rgb.shape[:-3], rgb.shape[-3:-1]
        flat = rgb.reshape(-1, h, w, 3)
        act = np.broadcast_to(np.asarray(active), lead).reshape(-1)
        out = np.zeros((flat.shape[0], h, w), np.float32)
        if act.any():
            out[act] = threshold_percentile(self.pool(flat[act]), self.th_aim)
        return out.reshape(*lead, h, w)
