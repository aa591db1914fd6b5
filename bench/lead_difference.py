"""Whether one method's lead over another differs between two runs of other configurations.

``avs-jax compare RUN --methods A B`` asks whether A leads B on the configurations of one run;
this asks whether that lead is the same in a second run made on other configurations (other
offices, say), where the two runs share no pair to match. Per scope (all targets, then each
target), in each run: the pairs of A and B (trials, or with ``--seed-means`` configurations
(layout, target, start), each method's trials averaged over the seeds both ran, as ``avs-jax
compare --seed-means`` pairs them) and their mean difference A − B in actions with its
percentile bootstrap interval; then the difference of the two leads (RUN − OTHER) with an
interval that resamples each run's pairs on its own, and a two-sample permutation p of it
(both runs' differences pooled and dealt to the runs at random:
:func:`avs_jax.statistics.two_sample_permutation_p`). The permutation treats the
configurations of both runs as exchangeable under the null, so the p speaks of two families
of configurations whose leads are spread alike.

    python bench/lead_difference.py RUN OTHER --methods TD BU [--seed-means]
        [--bootstrap 2000] [--permutations 10000] [--seed 0]

Printed as markdown; nothing is written.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from common import markdown_table  # noqa: E402

from avs_jax.compare import (  # noqa: E402
    chosen_methods,
    common_trials,
    method_rows,
    pair_labels,
    seed_means,
)
from avs_jax.config import ConfigError  # noqa: E402
from avs_jax.report import ReportError, Run, load_run, pair_up, scopes_of  # noqa: E402
from avs_jax.statistics import (  # noqa: E402
    bootstrap_means,
    percentile_interval,
    rng_for,
    two_sample_permutation_p,
)


def lead_differences(
    run: Run, a: str, b: str, targets: list[int], by_seed_means: bool
) -> np.ndarray:
    """A − B in actions over the pairs of one run whose target is in ``targets``: float64,
    shape (pairs,), in key order; pairs of configuration means with ``by_seed_means``."""
    rows_a, rows_b = method_rows(run, a, targets), method_rows(run, b, targets)
    if by_seed_means:
        rows_a, rows_b = (seed_means(r) for r in common_trials(rows_a, rows_b))
    mine, theirs = pair_up(rows_a, rows_b, ("actions",))
    return mine[:, 0] - theirs[:, 0]


def lead_comparison(
    run: Run,
    other: Run,
    a: str,
    b: str,
    by_seed_means: bool = False,
    n_boot: int = 2000,
    n_perm: int = 10_000,
    seed: int = 0,
) -> list[dict]:
    """Per scope of ``run`` (all targets, then each target): each run's pairs, mean lead and
    its interval, and the difference of the leads with its interval and permutation p.
    Raises ReportError when a run lacks one of the methods or the runs' scene families or
    numbers of targets differ."""
    for r in (run, other):
        chosen_methods(r, [a, b], "lead_difference.py")
    if run.config.scene.family != other.config.scene.family:
        raise ReportError(
            f"scene.family: {run.path} has {run.config.scene.family!r}, {other.path} "
            f"{other.config.scene.family!r}: the leads per target need the same targets"
        )
    if run.config.trials.targets != other.config.trials.targets:
        raise ReportError(
            f"trials.targets: {run.path} has {run.config.trials.targets}, {other.path} "
            f"{other.config.trials.targets}: the leads per target need the same targets"
        )
    out = []
    for scope, targets in scopes_of(run.config):
        # Each run's interval is drawn as avs-jax compare draws it (the same numbers); the
        # difference's from streams of its own, one per run, so the two are independent.
        compare_labels = ("paired", *pair_labels(scope, a, b))
        labels = ("lead", scope, a, b)
        sides = []
        boots = []
        for name, r in (("run", run), ("other", other)):
            d = lead_differences(r, a, b, targets, by_seed_means)
            boots.append(bootstrap_means(d, rng_for(seed, *labels, name), n_boot))
            own = bootstrap_means(d, rng_for(seed, *compare_labels), n_boot)
            sides.append(
                {
                    "pairs": int(d.size),
                    "mean": float(d.mean()) if d.size else float("nan"),
                    "ci": percentile_interval(own),
                    "differences": d,
                }
            )
        x, y = sides[0]["differences"], sides[1]["differences"]
        out.append(
            {
                "scope": scope,
                "run": sides[0],
                "other": sides[1],
                "difference": sides[0]["mean"] - sides[1]["mean"],
                "difference_ci": percentile_interval(boots[0] - boots[1]),
                "permutation_p": two_sample_permutation_p(
                    x, y, rng_for(seed, *labels, "permutation"), n_perm
                ),
            }
        )
    return out


def _interval(ci: tuple[float, float]) -> str:
    return f"[{ci[0]:.2f}, {ci[1]:.2f}]"


def table_lines(rows: list[dict]) -> list[str]:
    """A Markdown table of :func:`lead_comparison`'s rows."""
    head = [
        "scope",
        "pairs (run / other)",
        "lead A − B in run [95 % CI]",
        "lead A − B in other [95 % CI]",
        "run − other [95 % CI]",
        "permutation p",
    ]
    body = [
        [
            r["scope"],
            f"{r['run']['pairs']} / {r['other']['pairs']}",
            f"{r['run']['mean']:.2f} {_interval(r['run']['ci'])}",
            f"{r['other']['mean']:.2f} {_interval(r['other']['ci'])}",
            f"{r['difference']:.2f} {_interval(r['difference_ci'])}",
            f"{r['permutation_p']:.3g}",
        ]
        for r in rows
    ]
    return markdown_table(head, body)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run_dir", help="folder of the first run")
    parser.add_argument("other_dir", help="folder of the run of other configurations")
    parser.add_argument("--methods", nargs=2, required=True, metavar=("A", "B"))
    parser.add_argument("--seed-means", action="store_true", help="pair configuration means")
    parser.add_argument("--bootstrap", type=int, default=2000, help="bootstrap resamples")
    parser.add_argument("--permutations", type=int, default=10_000, help="permutation draws")
    parser.add_argument("--seed", type=int, default=0, help="seed of bootstrap and permutations")
    args = parser.parse_args(argv)
    if args.bootstrap < 1 or args.permutations < 1:
        parser.error(
            f"--bootstrap {args.bootstrap}, --permutations {args.permutations}: both must be >= 1"
        )
    a, b = args.methods
    if a == b:
        parser.error(f"--methods {a} {b}: two different methods")
    try:
        run, other = load_run(args.run_dir), load_run(args.other_dir)
        rows = lead_comparison(
            run, other, a, b, args.seed_means, args.bootstrap, args.permutations, args.seed
        )
    except (ConfigError, OSError) as e:
        print(f"lead_difference.py: error: {e}", file=sys.stderr)
        return 2
    pairing = "configuration means over the seeds" if args.seed_means else "trials"
    print(f"# Lead of {a} over {b} in actions: {run.path} (run) against {other.path} (other)\n")
    print(
        f"Pairs: {pairing}. Intervals: 95 % percentile bootstrap, {args.bootstrap} resamples, "
        f"seed {args.seed}, each run's pairs resampled on their own; permutation p: "
        f"{args.permutations} draws dealing both runs' differences at random.\n"
    )
    print("\n".join(table_lines(rows)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
