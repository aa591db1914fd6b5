"""The planner study (see avs_jax.study.planner_study): the same command as ``avs-jax bench
planner-study``.

python bench/planner_study.py [--config smoke.toml] [--quick] [--out DIR] [...]
"""

from __future__ import annotations

import sys

from avs_jax.study.planner_study import study_main

if __name__ == "__main__":
    sys.exit(study_main(sys.argv[1:]))
