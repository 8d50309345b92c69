"""``cortexmodel space``: the pad opposition space and solution maps of a hand."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "space",
        help="solution maps I_T, I_F of a hand for an opposition vector (figures 14, 30, 31)",
        description="Compute the pad opposition space of a hand and the wrist placements "
        "(r, phi) where it can grasp an opposition vector (Iberall 1987, section V.8). Writes "
        "DIR/solution_maps.npz (arrays I_T, I_F, r_mm, phi_rad, K_T, K_F) and figures.",
    )
    p.add_argument("--hand", type=Path, default=None,
                   help="hand file (default: configs/hands/waterloo_subject.yaml)")
    p.add_argument("--object-mm", type=float, default=None,
                   help="magnitude |V| of the opposition vector in mm (default: 40)")
    p.add_argument("--epsilon-rad", type=float, default=None,
                   help="alignment tolerance of the pad normals in rad (default: the hand "
                   "file's solution_maps.epsilon_rad)")
    p.add_argument("--out", type=Path, required=True, help="output directory")
    p.add_argument("--no-figures", action="store_true", help="write only the .npz file")
    p.add_argument("--json", action="store_true", help="print a JSON summary on stdout")
    p.set_defaults(func=run_space)


def summary(maps) -> dict:
    """Totals and peak cells of the maps, as plain data (used by ``--json``)."""
    out = {"object_mm": maps.object_mm, "epsilon_rad": maps.epsilon_rad,
           "grid": {"r_mm": [round(float(maps.r_edges_mm[0]), 9) + 0.0,
                             round(float(maps.r_edges_mm[-1]), 9)],
                    "phi_rad": [round(float(maps.phi_edges_rad[0]), 9) + 0.0,
                                round(float(maps.phi_edges_rad[-1]), 9)],
                    "shape": list(maps.I_T.shape)}}
    for name in ("I_T", "I_F", "K_T", "K_F"):
        values = getattr(maps, name)
        if values is None:
            continue
        r, phi, count = maps.peak(name)
        out[name] = {"total": float(values.sum()), "nonzero_cells": int((values > 0).sum()),
                     "peak": {"r_mm": r, "phi_rad": phi, "count": count}}
    return out


def run_space(args: argparse.Namespace) -> int:
    from cortexmodel.errors import CortexmodelError
    from cortexmodel.hand.model import DEFAULT_HAND_PATH, load_hand
    from cortexmodel.hand.solution_maps import compute_solution_maps

    hand = load_hand(args.hand or DEFAULT_HAND_PATH)
    if args.out.exists() and not args.out.is_dir():
        raise CortexmodelError(f"--out {args.out} exists and is not a directory")
    maps = compute_solution_maps(hand, args.object_mm, args.epsilon_rad, kinematic_maps=True)
    written = [maps.save_npz(args.out / "solution_maps.npz")]
    if not args.no_figures:
        from cortexmodel.hand.figures import space_figures

        written += space_figures(hand, maps, args.out)
    info = summary(maps)
    info["hand"] = hand.name
    info["files"] = [str(p) for p in written]
    if args.json:
        print(json.dumps(info, indent=2))
    else:
        for name in ("I_T", "I_F", "K_T", "K_F"):
            pk = info[name]["peak"]
            print(f"{name}: total {info[name]['total']:.0f}, peak {pk['count']:.0f} at "
                  f"r = {pk['r_mm']:.0f} mm, phi = {pk['phi_rad']:.2f} rad")
        for path in written:
            print(f"wrote {path}", file=sys.stderr)
    return 0
