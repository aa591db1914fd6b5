"""``python -m avs_jax`` runs the ``avs-jax`` command."""

import sys

from avs_jax.cli import main

sys.exit(main())
