"""Figures of a lesion study: aperture and gating traces, intact against lesioned."""

from __future__ import annotations

from pathlib import Path

from cortexmodel.experiments.sweep import SweepConfig, lesion_sets, plan_runs

TRACES = (  # series, panel title, y label
    ("aperture_mm", "Grip aperture (thumb-index markers)", "mm"),
    ("gate_kinesthetic", "Kinesthetic gate, area 5 -> MI", "0-1"),
    ("gate_tactile", "Cutaneous gate, area 5 -> MI", "0-1"),
    ("enclose_inhibition", "Enclose inhibition, SMA -> MI", "0-1"),
    ("schema_enclose", "Enclose schema activation", "0-1"),
)


def trace_figures(config: SweepConfig, out_dir: Path) -> list[Path]:
    """One figure per lesion set: its traces over the intact ones (first condition and seed)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from cortexmodel.circuit import lesion
    from cortexmodel.experiments.lesions import shipped_circuit
    from cortexmodel.io import atomic_write
    from cortexmodel.sim import run_trial

    first = plan_runs(config)[0]
    intact = run_trial(first.condition, seed=first.seed)
    written = []
    for label, areas in lesion_sets(config):
        if not areas:
            continue
        severity = max(config.severities)
        circuit = shipped_circuit()
        for area in areas:
            circuit = lesion(circuit, area, severity)
        lesioned = run_trial(first.condition, circuit=circuit, seed=first.seed)
        fig, axes = plt.subplots(len(TRACES), 1, figsize=(9, 10), sharex=True)
        for ax, (name, title, unit) in zip(axes, TRACES, strict=True):
            for result, colour, tag in (
                (intact, "#333333", "intact"),
                (lesioned, "#c0392b", f"{label} lesioned"),
            ):
                if name in result.series:
                    ax.plot(result.time_s, result.series[name], color=colour, lw=1.8, label=tag)
            ax.set_title(title, fontsize=10, loc="left")
            ax.set_ylabel(unit)
            ax.grid(alpha=0.3)
        axes[0].legend(loc="upper right", fontsize=9)
        axes[-1].set_xlabel("time (s)")
        fig.suptitle(
            f"{label} lesion (severity {severity:g}) against the intact circuit: "
            f"{first.condition}, seed {first.seed}",
            fontsize=12,
        )
        fig.tight_layout()
        path = out_dir / f"lesion_{label}.png"
        atomic_write(path, lambda p, fig=fig: fig.savefig(p, dpi=130))
        plt.close(fig)
        written.append(path)
    return written
