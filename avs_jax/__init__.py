"""avs_jax: a JAX-accelerated, vectorised simulator of attention-based active visual search."""

__version__ = "0.1.0"
