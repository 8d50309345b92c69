"""Speed of sweeps: the lesion study of configs/lesions.yaml on 1 and 2 workers.

Prints the wall time and runs per second for each worker count, and the speed-up of 2 workers
over 1 in the same process (each run in a fresh temporary folder, so nothing is resumed).
Target (issue 6/6): the full configs/lesions.yaml in under 3 minutes on 2 cores.

    python bench/sweep.py [--config configs/lesions.yaml] [--workers 1 2] [--json]
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from cortexmodel.experiments.sweep import load_sweep, plan_runs, run_sweep  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", type=Path, default=ROOT / "configs" / "lesions.yaml")
    parser.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--json", action="store_true", help="print the figures as one JSON object")
    args = parser.parse_args()
    config = load_sweep(args.config)
    n_runs = len(plan_runs(config))
    results = {"config": str(args.config), "runs": n_runs}
    for workers in args.workers:
        with tempfile.TemporaryDirectory() as tmp:
            start = time.perf_counter()
            run_sweep(config, tmp, jobs=workers, progress=not args.json)
            elapsed = time.perf_counter() - start
        results[f"workers{workers}_s"] = elapsed
        results[f"workers{workers}_runs_per_s"] = n_runs / elapsed
    if 1 in args.workers and 2 in args.workers:
        results["speedup_2_over_1"] = results["workers1_s"] / results["workers2_s"]
    results["target_s"] = 180.0
    if args.json:
        print(json.dumps(results, indent=2))
        return 0
    print(f"\nsweep bench: {args.config.name}, {n_runs} runs")
    print(f"{'workers':>8} {'time (s)':>10} {'runs/s':>8}")
    for workers in args.workers:
        print(f"{workers:>8} {results[f'workers{workers}_s']:>10.1f} "
              f"{results[f'workers{workers}_runs_per_s']:>8.2f}")
    if "speedup_2_over_1" in results:
        print(f"speed-up of 2 workers over 1: {results['speedup_2_over_1']:.2f}x")
    best = min(results[f"workers{w}_s"] for w in args.workers)
    print(f"target: full config under 180 s on 2 cores: {'met' if best < 180 else 'missed'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
