"""CLI commands of the circuit: ``areas``, ``validate`` and ``graph``."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from cortexmodel.paths import AREAS_DIR

#: Validators for other kinds of files (experiment configs, ...), tried by ``validate`` in
#: order: ``(claims(data) -> bool, validate(path) -> str)``. Other subpackages append to it.
EXTRA_VALIDATORS: list = []


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "areas", help="list the areas of the circuit with their roles and schemas"
    )
    p.add_argument(
        "--areas-dir",
        type=Path,
        default=AREAS_DIR,
        help="folder of area files (default: shipped areas/)",
    )
    p.add_argument("--schema", help="only the areas that contribute to this schema")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=_areas)

    p = subparsers.add_parser("validate", help="check area files or folders (and other configs)")
    p.add_argument("paths", nargs="+", type=Path, metavar="PATH")
    p.set_defaults(func=_validate)

    p = subparsers.add_parser(
        "graph", help="export the connectivity (png, svg, dot, graphml, gexf, json)"
    )
    p.add_argument(
        "--format",
        choices=("png", "svg", "dot", "graphml", "gexf", "json"),
        help="default: from --out's suffix",
    )
    p.add_argument("--out", type=Path, required=True, help="output file")
    p.add_argument(
        "--lesion",
        action="append",
        default=[],
        metavar="AREA",
        help="draw AREA lesioned (repeatable)",
    )
    p.add_argument(
        "--schema", help="highlight the areas that contribute to this schema (figure 40)"
    )
    p.add_argument(
        "--citations", action="store_true", help="label the edges with their citation codes"
    )
    p.add_argument(
        "--areas-dir",
        type=Path,
        default=AREAS_DIR,
        help="folder of area files (default: shipped areas/)",
    )
    p.set_defaults(func=_graph)

    p = subparsers.add_parser("figures", help="regenerate the reference figures in figures/")
    p.add_argument("--out", type=Path, default=None, help="folder (default: figures/)")
    p.add_argument("--only", action="append", default=[], metavar="PART",
                   help="only this part (circuit, hand, body, selector, sim); repeatable")
    p.set_defaults(func=_figures)


def _areas(args) -> int:
    from cortexmodel.circuit.loader import load_circuit

    circuit = load_circuit(args.areas_dir)
    ids = circuit.schema_areas(args.schema) if args.schema else circuit.ids
    rows = [circuit.area(i) for i in ids]
    if args.json:
        print(
            json.dumps(
                [
                    a.model_dump(exclude={"connections"}) | {"n_connections": len(a.connections)}
                    for a in rows
                ],
                indent=2,
            )
        )
        return 0
    from cortexmodel.circuit.spec import SYSTEMS

    rows.sort(key=lambda a: (SYSTEMS.index(a.system), a.id))
    width = max(len(a.id) for a in rows)
    for a in rows:
        schemas = ", ".join(a.schemas) or "-"
        print(f"{a.id:<{width}}  {a.name}  [{a.kind}, {a.system}]")
        print(f"{'':<{width}}  schemas: {schemas}")
        print(f"{'':<{width}}  {a.role}")
    print(
        f"\n{len(rows)} areas, {sum(len(a.connections) for a in rows)} outgoing connections",
        file=sys.stderr,
    )
    return 0


def _validate_area_path(path: Path) -> str:
    from cortexmodel.circuit.loader import area_files, load_circuit, read_area_file

    if path.is_dir():
        circuit = load_circuit(path)
        n_connections = sum(1 for _ in circuit.connections())
        return f"{path}: ok ({len(circuit)} areas, {n_connections} connections)"
    specs = read_area_file(path)
    siblings = (
        [p for p in area_files(path.parent) if p.resolve() != path.resolve()]
        if path.parent.is_dir()
        else []
    )
    context = path.parent if siblings and (path.parent / "citations.yaml").is_file() else AREAS_DIR
    load_circuit(context, extra_files=[path])
    return f"{path}: ok ({', '.join(s.id for s in specs)}; checked against {context})"


def _validate(args) -> int:
    from cortexmodel.config import read_yaml
    from cortexmodel.errors import CortexmodelError

    failures = 0
    for path in args.paths:
        try:
            if path.is_file():
                data = read_yaml(path)
                extra = next((fn for claims, fn in EXTRA_VALIDATORS if claims(data)), None)
                message = extra(path) if extra else _validate_area_path(path)
            elif path.is_dir():
                message = _validate_area_path(path)
            else:
                raise CortexmodelError(f"{path}: no such file or folder")
            print(message)
        except CortexmodelError as err:
            failures += 1
            print(f"cortexmodel validate: error: {err}", file=sys.stderr)
    return 2 if failures else 0


def _graph(args) -> int:
    from cortexmodel.circuit.export import export_circuit
    from cortexmodel.circuit.loader import load_circuit

    circuit = load_circuit(args.areas_dir)
    path = export_circuit(
        circuit,
        args.out,
        args.format,
        lesions=args.lesion,
        schema=args.schema,
        citations=args.citations,
    )
    g = circuit.graph()
    print(
        f"wrote {path} ({g.number_of_nodes()} areas, {g.number_of_edges()} connections)",
        file=sys.stderr,
    )
    return 0


def _figures(args) -> int:
    from cortexmodel.figures import make_all
    from cortexmodel.paths import FIGURES_DIR

    for path in make_all(args.out or FIGURES_DIR, tuple(args.only)):
        print(path)
    return 0
