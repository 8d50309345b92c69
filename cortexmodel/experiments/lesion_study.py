"""``cortexmodel lesion``: intact and lesioned circuits on the same seeds, side by side.

Outputs (all written atomically): ``lesions.json`` (``intact`` metrics; ``lesions`` per label
with its areas, severity, metrics and ``findings``), ``metrics.csv``/``metrics.md`` (one row
per metric, one column per circuit), ``findings.csv``/``findings.md`` (each literature finding
marked reproduced or not, with the metric that decides it), ``runs/`` and ``summary.csv`` (the
underlying sweep), and ``figures/lesion_<label>.png`` (aperture and gating traces, intact
against lesioned, for the first condition and seed).
"""

from __future__ import annotations

import csv
import io
import os
from pathlib import Path

from cortexmodel.experiments.lesions import (
    METRIC_DOCS,
    aggregate,
    findings_for,
    intact_findings,
)
from cortexmodel.experiments.sweep import (
    SweepConfig,
    lesion_sets,
    plan_runs,
    read_run_result,
    run_sweep,
)
from cortexmodel.io import atomic_write, write_json_atomic, write_text_atomic


def study_config(
    base: SweepConfig, labels: list[str] | None = None, severity: float | None = None
) -> SweepConfig:
    """The sweep of a lesion study: intact, then each label (default: the base's lesions)."""
    lesions = ["intact", *(labels if labels else [x for x in base.lesions if x != "intact"])]
    update = {"lesions": tuple(lesions), "parameters": {}}
    if severity is not None:
        update["severities"] = (float(severity),)
    data = base.model_dump()
    data.update(update)
    data["run"] = "cortexmodel.experiments.lesions:run_lesion_trial"
    return SweepConfig.model_validate(data)


def _rows_by_lesion(config: SweepConfig, out_dir: Path) -> dict[tuple[str, float], list[dict]]:
    """The runs' metrics grouped by (lesion label, severity), read once from ``runs/``."""
    rows: dict[tuple[str, float], list[dict]] = {}
    for spec in plan_runs(config):
        data = read_run_result(out_dir / "runs" / f"{spec.key}.json")
        rows.setdefault((spec.lesion_label, spec.severity), []).append(data["metrics"])
    return rows


def run_lesion_study(
    config: SweepConfig,
    out_dir: str | os.PathLike,
    *,
    jobs: int = 1,
    scheduler: str | None = None,
    progress: bool = True,
    figures: bool = True,
) -> dict:
    """Run a lesion study (resumable) and write its outputs; returns the JSON document."""
    out_dir = Path(out_dir)
    run_sweep(config, out_dir, jobs=jobs, scheduler=scheduler, progress=progress)
    rows = _rows_by_lesion(config, out_dir)
    intact = aggregate(rows[("intact", 0.0)])
    doc: dict = {
        "config": config.name,
        "conditions": list(config.conditions),
        "trials_per_condition": config.trials_per_condition,
        "seed": config.seed,
        "intact": intact,
        "intact_findings": intact_findings(intact),
        "lesions": {},
    }
    for label, areas in lesion_sets(config):
        if not areas:
            continue
        for severity in config.severities:
            name = label if len(config.severities) == 1 else f"{label}@{severity:g}"
            metrics = aggregate(rows[(label, float(severity))])
            doc["lesions"][name] = {
                "areas": list(areas),
                "severity": severity,
                "metrics": metrics,
                "findings": findings_for(areas, intact, metrics),
            }
    write_json_atomic(out_dir / "lesions.json", doc)
    _write_tables(doc, out_dir)
    if figures:
        from cortexmodel.experiments.lesion_figures import trace_figures

        trace_figures(config, out_dir / "figures")
    return doc


def _fmt(value) -> str:
    if value is None:
        return ""
    return f"{value:.3f}" if isinstance(value, float) else str(value)


def _write_tables(doc: dict, out_dir: Path) -> None:
    names = ["intact", *doc["lesions"]]
    columns = [doc["intact"], *(v["metrics"] for v in doc["lesions"].values())]
    metrics = [m for m in METRIC_DOCS if m in doc["intact"]]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["metric", *names, "meaning"])
    for m in metrics:
        w.writerow([m, *(_fmt(c.get(m)) for c in columns), METRIC_DOCS[m]])
    write_text_atomic(out_dir / "metrics.csv", buf.getvalue())
    md = ["| metric | " + " | ".join(names) + " | meaning |", "|---" * (len(names) + 2) + "|"]
    md += [
        f"| {m} | "
        + " | ".join(_fmt(c.get(m)) or "n/a" for c in columns)
        + f" | {METRIC_DOCS[m]} |"
        for m in metrics
    ]
    findings = [("intact", f) for f in doc["intact_findings"]]
    findings += [(name, f) for name, v in doc["lesions"].items() for f in v["findings"]]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["lesion", "source", "expected", "metric", "observed", "reproduced", "testable"])
    for name, f in findings:
        w.writerow(
            [
                name,
                f["source"],
                f["expected"],
                f["metric"] or "",
                f["observed"],
                f["reproduced"],
                f["testable"],
            ]
        )
    write_text_atomic(out_dir / "findings.csv", buf.getvalue())
    fm = ["| lesion | finding (source) | metric | observed | reproduced |", "|---|---|---|---|---|"]
    for name, f in findings:
        mark = "yes" if f["reproduced"] else ("not testable" if not f["testable"] else "**no**")
        fm.append(
            f"| {name} | {f['expected']} ({f['source']}) | {f['metric'] or '-'} | "
            f"{f['observed']} | {mark} |"
        )
    text = (
        f"# Lesion study {doc['config']}\n\n{len(doc['conditions'])} conditions x "
        f"{doc['trials_per_condition']} trials, seed {doc['seed']}; intact and lesioned "
        "circuits run on the same seeds.\n\n## Findings\n\n"
        + "\n".join(fm)
        + "\n\n## Metrics\n\n"
        + "\n".join(md)
        + "\n"
    )
    atomic_write(out_dir / "report.md", lambda p: p.write_text(text, encoding="utf-8"))
    write_text_atomic(out_dir / "metrics.md", "\n".join(md) + "\n")
    write_text_atomic(out_dir / "findings.md", "\n".join(fm) + "\n")
