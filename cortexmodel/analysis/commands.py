"""``cortexmodel analyze``: the chapter IV kinematic analysis of recorded or simulated trials."""

from __future__ import annotations

import argparse
import json
import sys


def register(subparsers) -> None:
    """Add the ``analyze`` command."""
    parser = subparsers.add_parser(
        "analyze",
        help="kinematic analysis of grasping trials (chapter IV): tables, figures, summary.json",
        description=(
            "Filter, cut and time-normalise marker trials (CSV in the canonical layout, or C3D), "
            "measure aperture, r, phi, wrist angle, VF1 and VF2 (chapter IV), and write per-"
            "condition tables (tables 6, 8-13), figures (figures 17-24) and DIR/summary.json."
        ),
    )
    parser.add_argument("paths", nargs="+", metavar="PATH",
                        help="trial files (.csv, .c3d) or folders holding them")
    parser.add_argument("--manifest", metavar="FILE",
                        help="CSV (file,condition) or YAML (file: condition) labelling trials; "
                        "without it the condition key (e.g. R-4-45-MS) is read from file names")
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder")
    parser.add_argument("--no-figures", action="store_true", help="skip the figures")
    parser.add_argument("--json", action="store_true", help="print summary.json to stdout")
    parser.set_defaults(func=run_analyze)


def run_analyze(args: argparse.Namespace) -> int:
    """Run the analysis; exit 0, or 1 if no trial could be analysed."""
    import warnings

    from cortexmodel.analysis.outputs import write_outputs
    from cortexmodel.analysis.pipeline import (
        AnalysisWarning,
        analyze_recordings,
        load_recordings,
        print_progress,
    )

    recordings = load_recordings(args.paths, args.manifest)
    print(f"analyze: {len(recordings)} trials", file=sys.stderr, flush=True)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AnalysisWarning)  # progress lines already say it
        result = analyze_recordings(recordings, progress=print_progress)
        outputs = write_outputs(result, args.out, figures=not args.no_figures)
    for exclusion in result.excluded:
        print(f"analyze: warning: excluded {exclusion.source}: {exclusion.reason}",
              file=sys.stderr)
    for condition in outputs["summary"]:
        if len(result.by_condition(condition)) < 2:
            print(f"analyze: warning: {condition} has one trial; its sd is null",
                  file=sys.stderr)
    print(f"analyze: {len(result.trials)} analysed, {len(result.excluded)} excluded, "
          f"{len(outputs['summary'])} conditions; wrote {len(outputs['files'])} files to "
          f"{args.out}", file=sys.stderr)
    if args.json:
        print(json.dumps(outputs["summary"], indent=2))
    return 0 if result.trials else 1
