"""Figures of the body: one Waterloo reach seen from above and the side, its speed and joints.

Rebuild with ``python -m cortexmodel.body.figures --out figures/body [--condition R-4-90-MM]``.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np


def reach(label: str, duration_s: float = 1.0):
    """A start-to-grasp transport for condition ``label`` (see ``docs/body.md``)."""
    from cortexmodel.body import (
        WristPose,
        build_body,
        build_scene,
        condition_from_label,
        forward_markers,
        grasp_hand_axes,
        inverse_kinematics,
        load_body,
        object_frame,
        reference_vf_state,
        start_pose,
        task_space_trajectory,
        wrist_from_placement,
    )
    from cortexmodel.body.arm import arm_forward
    from cortexmodel.paths import load_reference

    desc = load_body()
    body = build_body(desc)
    cond = condition_from_label(label)
    scene = build_scene(cond, desc)
    frame = object_frame(scene)
    place = load_reference()["empirical_wrist_placement"]["summary"]
    wrist, _ = wrist_from_placement(frame, place["r_mm"], place["phi_rad"])
    vf0, vf1 = reference_vf_state(cond, "initial"), reference_vf_state(cond, "final")
    end = WristPose(wrist, grasp_hand_axes(frame, wrist, body.hand, vf1))
    start = start_pose(scene, body, vf0)
    q0 = inverse_kinematics(body.arm, start.wrist_mm, start.hand_axes).angles
    traj = task_space_trajectory(body.arm, q0, end, duration_s)
    s = traj.progress[:, None]
    vf = type(vf0).from_array(vf0.as_array() + s * (vf1.as_array() - vf0.as_array()))
    markers = forward_markers(body, traj.angles, vf, scene.dowel_centre_mm)
    return scene, traj, markers, arm_forward(body.arm, traj.angles)


def plot_reach(label: str, out: Path) -> Path:
    """Draw the reach of ``label`` into ``out/reach_<label>.png`` and return the path."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from cortexmodel.body import JOINT_NAMES

    scene, traj, m, pose = reach(label)
    t = traj.t_s
    speed = np.linalg.norm(np.gradient(m["wrist"], t, axis=0), axis=1)
    plt.rcParams.update({"font.size": 11})
    fig = plt.figure(figsize=(14, 8.5), constrained_layout=True)
    grid = fig.add_gridspec(2, 3)
    colours = {"thumb": "tab:red", "index": "tab:blue", "index_mp": "tab:cyan",
               "wrist": "black", "forearm": "tab:grey"}
    for k, (i, j, title) in enumerate([(0, 1, "top view (x-y)"), (1, 2, "side view (y-z)")]):
        ax = fig.add_subplot(grid[k, 0])
        for frac in (0.0, 0.5, 1.0):
            n = round(frac * (len(t) - 1))
            chain = np.stack([pose.shoulder_mm[n], pose.elbow_mm[n], m["wrist"][n],
                              m["index_mp"][n], m["index"][n]])
            ax.plot(chain[:, i], chain[:, j], "-o", color="0.4", alpha=0.4 + 0.6 * frac,
                    ms=3, lw=2, label="arm at 0/50/100 %" if frac == 0 else None)
            thumb = np.stack([m["wrist"][n], m["thumb"][n]])
            ax.plot(thumb[:, i], thumb[:, j], "-", color="tab:red", alpha=0.4 + 0.6 * frac)
        for name, c in colours.items():
            ax.plot(m[name][:, i], m[name][:, j], color=c, lw=1.2, label=name)
        ends = np.stack([scene.thumb_end_mm, scene.index_end_mm])
        ax.plot(ends[:, i], ends[:, j], color="peru", lw=6, solid_capstyle="butt",
                label=f"dowel ({scene.dowel_length_mm:.0f} mm)")
        ax.plot(*scene.start_mark_mm[[i, j]], "kx", ms=10, mew=2, label="start mark")
        ax.plot(*scene.shoulder_mm[[i, j]], "s", color="tab:purple", ms=9, label="shoulder")
        ax.axhline(0, color="0.6", lw=1, ls="--")
        ax.annotate(["table edge", "table top"][k], (0.01, 0.0), xycoords=("axes fraction",
                    "data"), xytext=(0, 3), textcoords="offset points", color="0.4")
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel(["x (mm, to the right)", "y (mm, away from the subject)"][k])
        ax.set_ylabel(["y (mm, away from the subject)", "z (mm, up)"][k])
        ax.set_title(f"{label}: {title}")
        ax.grid(alpha=0.3)
        if k == 0:
            ax.legend(fontsize=8, loc="upper right", ncol=2)
    ax = fig.add_subplot(grid[0, 1:])
    ax.plot(100 * t / t[-1], speed, color="black", lw=2)
    ax.axvline(50, color="tab:red", ls=":", label="50 % of movement time")
    ax.set_xlabel("movement time (%)")
    ax.set_ylabel("wrist speed (mm/s)")
    ax.set_title("minimum-jerk transport: bell-shaped speed")
    ax.legend(fontsize=9)
    ax.grid(alpha=0.3)
    ax = fig.add_subplot(grid[1, 1:])
    q = traj.angles.as_array()
    for jdx, name in enumerate(JOINT_NAMES):
        ax.plot(t, q[:, jdx], lw=1.8, label=name.replace("_", " "))
    ax.set_xlabel("time (s)")
    ax.set_ylabel("joint angle (rad)")
    ax.set_title("joint angles (closed-form IK at 200 Hz)")
    ax.legend(fontsize=8, ncol=2, loc="best")
    ax.grid(alpha=0.3)
    out.mkdir(parents=True, exist_ok=True)
    path = out / f"reach_{label}.png"
    from cortexmodel.io import atomic_write

    atomic_write(path, lambda tmp: fig.savefig(tmp, dpi=110, format="png"))
    plt.close(fig)
    return path


def make_reference_figures(out_dir: Path) -> list[Path]:
    """The reach figures of R-4-90-MM and R-4-45-SM into ``out_dir/body``."""
    return [plot_reach(label, Path(out_dir) / "body") for label in ("R-4-90-MM", "R-4-45-SM")]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", type=Path, default=Path("figures/body"))
    parser.add_argument("--condition", action="append", default=None)
    args = parser.parse_args(argv)
    for label in args.condition or ["R-4-90-MM", "R-4-45-SM"]:
        print(plot_reach(label, args.out))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
