"""``cortexmodel taxonomy`` and ``cortexmodel plan``: chapter III as commands."""

from __future__ import annotations

import argparse
import json
from pathlib import Path


def register(subparsers) -> None:
    t = subparsers.add_parser(
        "taxonomy", help="the classic taxonomies re-read as oppositions (tables 3-5)",
        description="Print tables 3, 4 and 5 of Iberall (1987): each posture's oppositions, "
        "VF1 mapping and VF2 mappings.")
    t.add_argument("--source", default=None,
                   help="only this taxonomy (Schlesinger 1919, Napier 1956, Cutkosky and Wright "
                   "1986; a case-insensitive prefix such as 'napier' works)")
    t.add_argument("--opposition", default=None, help="only postures using this opposition "
                   "(pad, palm, side)")
    t.add_argument("--json", action="store_true", help="print JSON on stdout")
    t.set_defaults(func=run_taxonomy)

    p = subparsers.add_parser(
        "plan", help="oppositions and virtual-finger mappings for a task file",
        description="Map a task's requirements (configs/tasks/*.yaml) to oppositions and "
        "virtual fingers with the rules of chapter III, and print the reasons.")
    p.add_argument("task", type=Path, help="task file (YAML)")
    p.add_argument("--hand", type=Path, default=None,
                   help="hand file for the finger widths (default: the Waterloo subject)")
    p.add_argument("--json", action="store_true", help="print JSON on stdout")
    p.set_defaults(func=run_plan)


def _opp_text(o: dict) -> str:
    return f"{o['opposition']} (VF1 {o['vf1']}, VF2 {', '.join(o['vf2'])})"


def run_taxonomy(args: argparse.Namespace) -> int:
    from cortexmodel.opposition.taxonomy import query

    rows = query(args.source, opposition=args.opposition)
    if args.json:
        print(json.dumps([r.as_dict() for r in rows], indent=2))
        return 0
    source = None
    for r in rows:
        if r.source != source:
            source = r.source
            print(f"\nTable {r.table}: {source}")
            print(f"  {'posture':28s} {'opposition':10s} {'VF1':6s} VF2 mappings")
        for k, o in enumerate(r.oppositions):
            name = r.posture if k == 0 else ""
            print(f"  {name:28s} {o.opposition:10s} {o.vf1:6s} {', '.join(o.vf2)}")
    return 0


def run_plan(args: argparse.Namespace) -> int:
    from cortexmodel.hand.model import DEFAULT_HAND_PATH, load_hand
    from cortexmodel.opposition.planner import plan
    from cortexmodel.opposition.tasks import load_task

    task = load_task(args.task)
    hand = load_hand(args.hand or DEFAULT_HAND_PATH)
    result = plan(task, hand.finger_widths).as_dict()
    if args.json:
        print(json.dumps(result, indent=2))
        return 0
    print(f"task {result['task']}")
    for ph in result["phases"]:
        print(f"  phase {ph['phase']}: "
              + "; ".join(_opp_text(o) for o in ph["oppositions"])
              + f"; VF3 {', '.join(ph['vf3']) or 'none'}; thumb {ph['thumb']}")
        for reason in ph["reasons"]:
            print(f"    - {reason}")
    return 0
