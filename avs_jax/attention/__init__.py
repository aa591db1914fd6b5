"""Visual attention: bottom-up AIM saliency and top-down colour backprojection.

Submodules (import them directly; nothing is re-exported here, so importing this package
pulls in neither OpenCV nor JAX):

- ``avs_jax.attention.aim``: AIM self-information saliency on the host (numpy + OpenCV).
- ``avs_jax.attention.backprojection``: C1C2C3 histogram backprojection in JAX.
- ``avs_jax.attention.ica``: our FastICA training of the AIM basis on rendered scenes.
- ``avs_jax.attention.saliency``: the modes BU, TD, BU+TD, BU+BU*TD and the host AIM callback.
- ``avs_jax.attention.templates``: the target's colour histogram, rendered.
"""
