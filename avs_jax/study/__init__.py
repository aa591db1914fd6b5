"""The planner study's planners: what the production planner is measured with and against.

- :mod:`avs_jax.study.optimisers`: the optax planner of :mod:`avs_jax.planner`, instrumented:
  the best iterate at several checkpoints of one run (:func:`optimise_trace`), J and gradient
  evaluation counts, finite-difference gradients, and the decisions of several restart
  counts K and lengths M from one run (:func:`plan_optax_grid`).
- :mod:`avs_jax.study.references`: reference planners on the same J: the exhaustive action
  lattice, greedy look-ahead and the paper's interior point with finite differences.

The study itself, ``avs-jax bench planner-study``, is :mod:`avs_jax.study.planner_study`
(its options :mod:`~avs_jax.study.options`, problems :mod:`~avs_jax.study.problems`, the
planners as decision functions :mod:`~avs_jax.study.decisions`, whole searches with a chosen
planner :mod:`~avs_jax.study.searches`, tables and files :mod:`~avs_jax.study.output`).
"""

from avs_jax.study.optimisers import (
    PlanGrid,
    Trace,
    fd_evaluations,
    fd_value_and_grad,
    optimise_trace,
    plan_optax_grid,
    seed_evaluations,
)
from avs_jax.study.references import (
    action_lattice,
    plan_greedy,
    plan_greedy_sequence,
    plan_lattice,
    plan_scipy_fd,
    utility_jit,
)

__all__ = [
    "PlanGrid",
    "Trace",
    "action_lattice",
    "fd_evaluations",
    "fd_value_and_grad",
    "optimise_trace",
    "plan_greedy",
    "plan_greedy_sequence",
    "plan_lattice",
    "plan_optax_grid",
    "plan_scipy_fd",
    "seed_evaluations",
    "utility_jit",
]
