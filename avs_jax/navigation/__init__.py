"""The navigation stack, all in JAX and written for one world (vmapped outside).

- :mod:`~avs_jax.navigation.scan`: the laser scan, a planar fan of rays against the geoms the
  robot can collide with;
- :mod:`~avs_jax.navigation.costmap`: the navigation map (log-odds occupancy cleared along each
  beam and marked at its hit) and its inflation into a traversal cost;
- :mod:`~avs_jax.navigation.field`: the global planner, a cost-to-go field to the goal;
- :mod:`~avs_jax.navigation.controller`: path following in MJX physics to a goal pose.
"""
