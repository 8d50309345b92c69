"""Figure of one trial: aperture, wrist speed, schema activations and gating over time.

In the style of the dissertation's kinematic plots (figures 17-24: aperture and transport
against time) and of its coordinated control programs (figures 11, 27, 40: which schema is
active when), with the trial's events marked on every panel.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from cortexmodel.sim.result import EVENT_NAMES, TrialResult

#: Schemas drawn as activation bands, top to bottom, and their labels.
SCHEMA_ROWS = (
    ("visual_perception", "Visual perception"),
    ("approach_vector_selector", "Approach Vector Selector"),
    ("orient_trunk", "Orient Trunk"),
    ("move_fast", "Move_fast"),
    ("move_slow", "Move_slow"),
    ("orient_wrist", "Orient Wrist"),
    ("preshape", "Preshape"),
    ("enclose", "Enclose"),
    ("lift", "Lift"),
)
_EVENT_LABELS = {"grasp_command": "grasp command", "selector_converged": "selector converged",
                 "reach_onset": "reach onset", "peak_aperture": "peak aperture",
                 "enclose_onset": "enclose onset", "contact": "contact", "lift": "lift"}


def plot_trial(result: TrialResult, path: str | Path, *, title: str | None = None) -> Path:
    """Draw the four-panel trial figure to ``path`` (PNG/SVG by suffix) and return the path."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = result.time_s
    s = result.series
    plt.rcParams.update({"font.size": 12})
    fig, all_axes = plt.subplots(5, 1, figsize=(12, 12.5), sharex=True,
                                 gridspec_kw={"height_ratios": [0.45, 1.0, 1.0, 1.6, 1.0]})
    strip, axes = all_axes[0], all_axes[1:]
    ax = axes[0]
    ax.plot(t, s["aperture_mm"], color="tab:blue", lw=2.2, label="aperture (thumb-index)")
    ax.plot(t, s["vf1_length_mm"], color="tab:orange", lw=1.2, ls="--", label="VF1 length")
    ax.plot(t, s["vf2_length_mm"], color="tab:green", lw=1.2, ls="--", label="VF2 length")
    ax.set_ylabel("length (mm)")
    ax.legend(loc="upper left", fontsize=10, ncol=3, frameon=False)
    ax.set_title("Grasp: aperture and virtual finger lengths", loc="left", fontsize=13)

    ax = axes[1]
    ax.plot(t, s["wrist_speed_mm_s"], color="black", lw=2.0, label="wrist marker speed")
    ax.set_ylabel("speed (mm/s)")
    ax2 = ax.twinx()
    ax2.plot(t, s["wrist_r_mm"], color="tab:purple", lw=1.2, ls="--", label="r (wrist to object)")
    ax2.set_ylabel("r (mm)", color="tab:purple")
    ax2.tick_params(axis="y", colors="tab:purple")
    lines = ax.get_lines() + ax2.get_lines()
    ax.legend(lines, [ln.get_label() for ln in lines], loc="upper right", fontsize=10,
              frameon=False)
    ax.set_title("Transport: wrist speed and distance to the object", loc="left", fontsize=13)

    ax = axes[2]
    colours = plt.get_cmap("tab10")
    for row, (key, _) in enumerate(SCHEMA_ROWS):
        y0 = len(SCHEMA_ROWS) - 1 - row
        act = np.clip(s[f"schema_{key}"], 0.0, 1.0)
        ax.fill_between(t, y0, y0 + 0.8 * act, color=colours(row % 10), alpha=0.85, lw=0)
        ax.axhline(y0, color="0.85", lw=0.6)
    ax.set_yticks(np.arange(len(SCHEMA_ROWS)) + 0.4)
    ax.set_yticklabels([label for _, label in SCHEMA_ROWS][::-1], fontsize=10.5)
    ax.set_ylim(-0.1, len(SCHEMA_ROWS))
    ax.set_title("Schema activations (band height = drive, 0-1)", loc="left", fontsize=13)

    ax = axes[3]
    ax.plot(t, s["gate_kinesthetic"], color="tab:blue", lw=2.0,
            label="kinesthetic gate (area 5 -> MI)")
    ax.plot(t, s["gate_tactile"], color="tab:red", lw=2.0, label="cutaneous gate (area 5 -> MI)")
    ax.plot(t, s["enclose_inhibition"], color="tab:gray", lw=2.0, ls="--",
            label="Enclose inhibition (SMA -> MI)")
    ax.fill_between(t, 0, s["contact_level"], color="tab:red", alpha=0.12, lw=0,
                    label="pads in contact (fraction)")
    ax.set_ylabel("signal (0-1)")
    ax.set_ylim(-0.05, 1.12)
    ax.set_xlabel("time (s)")
    ax.legend(loc="center right", fontsize=10, frameon=False)
    ax.set_title("Sensory gating on the circuit's edges", loc="left", fontsize=13)

    for ax in axes:
        ax.grid(alpha=0.25)
        for name in EVENT_NAMES:
            when = result.events.get(name)
            if when is not None:
                ax.axvline(when, color="0.45", lw=0.9, ls=":")
    strip.set_axis_off()
    strip.set_ylim(0, 1)
    ends = [-np.inf, -np.inf, -np.inf]  # right end (s) of the last label on each of 3 rows
    width_per_char = 0.02 * (t[-1] - t[0]) / 2.5  # label width in s, for a 12 inch figure
    for name in EVENT_NAMES:
        when = result.events.get(name)
        if when is None:
            continue
        half = 0.5 * width_per_char * len(_EVENT_LABELS[name])
        free = [k for k in range(3) if ends[k] < when - half]
        level = free[0] if free else int(np.argmin(ends))
        ends[level] = when + half
        strip.plot([when, when], [0, 0.62 - 0.3 * level], color="0.45", lw=0.9, ls=":")
        strip.text(when, 0.64 - 0.3 * level, _EVENT_LABELS[name],
                   ha="center", va="bottom", fontsize=10, color="0.15",
                   bbox={"facecolor": "white", "edgecolor": "none", "pad": 0.5})
    axes[-1].set_xlim(t[0], t[-1])
    o, sm = result.outcome, result.summary
    lesion = ", ".join(f"{a} {v:g}" for a, v in result.lesions) or "intact circuit"
    heading = title or f"Simulated trial {result.condition} (seed {result.seed}, {lesion})"
    detail = (f"success {o['success']}, {o['opposition']} opposition; movement time "
              f"{_fmt(sm.get('movement_time_s'), 's', 2)}; peak aperture "
              f"{_fmt(sm.get('peak_aperture_mm'), 'mm', 1)} at "
              f"{_fmt(sm.get('peak_aperture_time_pct'), '%', 0)} and peak speed at "
              f"{_fmt(sm.get('peak_speed_time_pct'), '%', 0)} of the movement")
    fig.suptitle(heading + "\n" + detail, fontsize=13.5)
    fig.tight_layout(rect=(0, 0, 1, 0.985))
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    from cortexmodel.io import atomic_write

    atomic_write(path, lambda tmp: fig.savefig(tmp, dpi=130, format=path.suffix.lstrip(".")))
    plt.close(fig)
    return path


def _fmt(value, unit: str, decimals: int) -> str:
    return "n/a" if value is None else f"{value:.{decimals}f} {unit}".replace(" %", "%")


def make_reference_figures(out_dir: Path) -> list[Path]:
    """``figures/trial_<condition>.png`` for a relaxed and a touching start (seed 0)."""
    from cortexmodel.sim.trial import run_trial

    out = []
    for key in ("R-4-45-MS", "T-8-90-SS"):
        out.append(plot_trial(run_trial(key, seed=0), Path(out_dir) / f"trial_{key}.png"))
    return out
