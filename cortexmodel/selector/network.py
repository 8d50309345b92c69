"""The Approach Vector Selector as a Brian2 rate network (section V.7, figure 28).

Objects (all named, so that compiled code is found again in the cache):

* ``avs_cells``: one neuron per (member b, r_i, phi_j), holding both fields T and F as rate
  variables (the cross-coupling K f[F_ij] / K f[T_ij] is then local);
* ``avs_pools``: every inhibitory pool, each with a T and an F variable: the row pools U / X
  of every member, then the column pools V / Y, then the extension's global pools G_T / G_F;
* ``avs_members``: one neuron per batch member, holding its parameters and the
  convergence/divergence book-keeping;
* Synapses ``avs_neighbours`` (the W1 neighbour sums, ``(summed)``), ``avs_to_pools`` (pool
  inputs, ``(summed)``), ``avs_to_members`` (moving / diverged cell counts) and
  ``avs_to_batch`` (how many members are done). Pools and member parameters reach the cells
  through linked variables.

The schedule (``when='groups'``, explicit ``order``) follows the step of
:mod:`cortexmodel.selector.equations` exactly, so the network agrees with the numpy reference
to rounding error. Code generation targets:

* ``cpp_standalone`` (default): compiled once per network *structure* (batch size, grid,
  neighbourhood, dt, maximum duration, snapshots); inputs and all parameters are variables,
  so a new problem of the same structure reruns the binary with ``device.run(run_args=...)``
  and no compilation. The run stops early, in C++, when every member is done.
* ``numpy`` / ``cython``: Brian2's runtime targets (``numpy`` needs no compiler; tests use it).
"""

from __future__ import annotations

import hashlib
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cortexmodel.errors import ValidationError
from cortexmodel.paths import PROJECT_DIR
from cortexmodel.selector.equations import NEIGHBOUR_OFFSETS, PARAM_NAMES, Problem, RunState

TARGETS = ("cpp_standalone", "numpy", "cython")


def cache_dir() -> Path:
    """Where Brian2's compiled code lives: ``$CORTEXMODEL_BRIAN_CACHE`` or ``.brian_cache``."""
    return Path(os.environ.get("CORTEXMODEL_BRIAN_CACHE", PROJECT_DIR / ".brian_cache"))


def import_brian2():
    """Import brian2 with matplotlib's config and Cython's cache kept inside the project."""
    os.environ.setdefault("MPLCONFIGDIR", str(PROJECT_DIR / ".mplconfig"))
    os.environ.setdefault("MPLBACKEND", "Agg")
    import brian2

    brian2.prefs.codegen.runtime.cython.cache_dir = str(cache_dir() / "cython")
    brian2.prefs.logging.file_log = False
    return brian2


@dataclass
class _Built:
    key: tuple
    net: object
    groups: dict
    monitor: object | None
    directory: Path | None


_STANDALONE: dict[str, _Built | None] = {"built": None}

CELL_PARAMS = ("I_T", "I_F")
STATE_EQS_CELLS = """
dT/dt = act * rT / (tau_T * tau_unit) : 1
dF/dt = act * rF / (tau_F * tau_unit) : 1
rT : 1
rF : 1
fT : 1
fF : 1
mov : 1
nbT : 1
nbF : 1
I_T : 1 (constant)
I_F : 1 (constant)
member : integer (constant)
row_pool : integer (constant)
col_pool : integer (constant)
glob_pool : integer (constant)
U_r : 1 (linked)
X_r : 1 (linked)
V_c : 1 (linked)
Y_c : 1 (linked)
GT_m : 1 (linked)
GF_m : 1 (linked)
act : 1 (linked)
"""
LINKED_MEMBER_PARAMS = tuple(p for p in PARAM_NAMES if p not in ("row_norm", "col_norm"))

SMOOTH = "clip((X - h0) / (h1 - h0), 0, 1)**2 * (3 - 2 * clip((X - h0) / (h1 - h0), 0, 1))"
# a cell's status: 1 if moving, + BAD_FLAG if diverged; summed per member in one pass
BAD_FLAG = 2**20
RATES_CODE = """
rT = -T + W0_T*fT + W1_T*nbT + K_T*fF + WI_T*I_T - Wg_T*(clip(U_r - h0, 0, inf) + clip(V_c - h0, 0, inf)) - Wgl_T*clip(GT_m - h0, 0, inf)
rF = -F + W0_F*fF + W1_F*nbF + K_F*fT + WI_F*I_F - Wg_F*(clip(X_r - h0, 0, inf) + clip(Y_c - h0, 0, inf)) - Wgl_F*clip(GF_m - h0, 0, inf)
mov = int(abs(rT) > tol or abs(rF) > tol) + BAD_FLAG * int(not (abs(T) < bound and abs(F) < bound))
"""  # noqa: E501
MEMBER_EQS = (
    "\n".join(f"{p} : 1 (constant)" for p in PARAM_NAMES)
    + """
nmov : 1
nbad : 1
quiet : 1
done : 1
act : 1
diverged : 1
newly : 1
conv_step : 1
step : 1
window_steps : 1 (constant)
tol : 1 (constant)
bound : 1 (constant)
"""
)
MONITOR_CODE = """
nbad = int(nmov > BAD_FLAG - 0.5)
nmov = nmov - BAD_FLAG * nbad
quiet = (quiet + 1) * int(nmov < 0.5)
diverged = diverged + int(nbad > 0.5 and done < 0.5)
newly = int(done < 0.5 and nbad < 0.5 and quiet >= window_steps)
conv_step = conv_step + (step - window_steps + 1 - conv_step) * newly
done = int(done > 0.5 or nbad > 0.5 or quiet >= window_steps)
act = 1 - done
step = step + 1
"""
POOL_EQS = """
dP_T/dt = act * (-P_T + norm * in_T) / (tau_P * tau_unit) : 1
dP_F/dt = act * (-P_F + norm * in_F) / (tau_P * tau_unit) : 1
in_T : 1
in_F : 1
member : integer (constant)
norm : 1 (constant)
tau_P : 1 (linked)
act : 1 (linked)
"""


def _structure_key(problem: Problem, record: bool) -> tuple:
    return (problem.shape, problem.neighbourhood, problem.dt_tau, problem.max_steps,
            problem.tau_s, bool(record))


def _indices(problem: Problem):
    B, n_r, n_phi = problem.shape
    b, i, j = np.meshgrid(np.arange(B), np.arange(n_r), np.arange(n_phi), indexing="ij")
    cell = (b * n_r * n_phi + i * n_phi + j).ravel()
    pre, post = [], []
    for di, dj in NEIGHBOUR_OFFSETS[problem.neighbourhood]:
        ok = ((i + di >= 0) & (i + di < n_r) & (j + dj >= 0) & (j + dj < n_phi)).ravel()
        src = (b * n_r * n_phi + (i + di) * n_phi + (j + dj)).ravel()
        pre.append(src[ok])
        post.append(cell[ok])
    row_pool = (b * n_r + i).ravel()
    col_pool = (B * n_r + b * n_phi + j).ravel()
    glob_pool = (B * (n_r + n_phi) + b).ravel()
    pool_member = np.concatenate([np.repeat(np.arange(B), n_r), np.repeat(np.arange(B), n_phi),
                                  np.arange(B)])
    return {
        "member": b.ravel().astype(np.int32),
        "row_pool": row_pool.astype(np.int32),
        "col_pool": col_pool.astype(np.int32),
        "glob_pool": glob_pool.astype(np.int32),
        "pool_member": pool_member.astype(np.int32),
        "pool_pre": np.tile(cell, 3).astype(np.int32),
        "pool_post": np.concatenate([row_pool, col_pool, glob_pool]).astype(np.int32),
        "nb_pre": np.concatenate(pre).astype(np.int32),
        "nb_post": np.concatenate(post).astype(np.int32),
    }


def _build(b2, problem: Problem, record: bool, standalone: bool) -> _Built:
    """Create the network objects for the structure of ``problem``."""
    B, n_r, n_phi = problem.shape
    dt = problem.dt_tau * problem.tau_s * b2.second
    clock = b2.Clock(dt=dt, name="avs_clock")
    idx = _indices(problem)
    if n_r * n_phi >= BAD_FLAG:
        raise ValidationError(f"grid {n_r} x {n_phi} too large for one member", field="I_T")
    ns = {"tau_unit": problem.tau_s * b2.second, "inf": np.inf, "n_members": float(B),
          "BAD_FLAG": float(BAD_FLAG)}

    members = b2.NeuronGroup(B, MEMBER_EQS, clock=clock, name="avs_members", namespace=ns,
                             order=10)
    cells = b2.NeuronGroup(B * n_r * n_phi, STATE_EQS_CELLS
                           + "\n".join(f"{p} : 1 (linked)" for p in LINKED_MEMBER_PARAMS)
                           + "\ntol : 1 (linked)\nbound : 1 (linked)",
                           method="euler", clock=clock, name="avs_cells", namespace=ns, order=10)
    # pools: the row pools (U, X) of every member, then the column pools (V, Y), then the
    # extension's global pools (G_T, G_F), as one group
    n_pools = B * (n_r + n_phi + 1)
    pools = b2.NeuronGroup(n_pools, POOL_EQS, method="euler", clock=clock, name="avs_pools",
                           namespace=ns, order=10)
    for name, value in idx.items():
        if name in ("member", "row_pool", "col_pool", "glob_pool"):
            setattr(cells, name, value)
    pools.member = idx["pool_member"]
    for name in (*LINKED_MEMBER_PARAMS, "tol", "bound", "act"):
        setattr(cells, name, b2.linked_var(members, name, index="member"))
    for var, pool_var, pool_index in (("U_r", "P_T", "row_pool"), ("X_r", "P_F", "row_pool"),
                                      ("V_c", "P_T", "col_pool"), ("Y_c", "P_F", "col_pool"),
                                      ("GT_m", "P_T", "glob_pool"),
                                      ("GF_m", "P_F", "glob_pool")):
        setattr(cells, var, b2.linked_var(pools, pool_var, index=pool_index))
    pools.tau_P = b2.linked_var(members, "tau_P", index="member")
    pools.act = b2.linked_var(members, "act", index="member")

    outputs = cells.run_regularly(
        SMOOTH.replace("X", "T").join(["fT = ", "\n"]) + SMOOTH.replace("X", "F").join(
            ["fF = ", "\n"]), when="groups", order=0, name="avs_outputs")
    neighbours = b2.Synapses(cells, cells, "nbT_post = fT_pre : 1 (summed)\n"
                             "nbF_post = fF_pre : 1 (summed)", clock=clock,
                             name="avs_neighbours", namespace=ns)
    neighbours.connect(i=idx["nb_pre"], j=idx["nb_post"])
    to_pools = b2.Synapses(cells, pools, "in_T_post = fT_pre : 1 (summed)\n"
                           "in_F_post = fF_pre : 1 (summed)", clock=clock, name="avs_to_pools",
                           namespace=ns)
    to_pools.connect(i=idx["pool_pre"], j=idx["pool_post"])
    rates = cells.run_regularly(RATES_CODE, when="groups", order=2, name="avs_rates")
    to_members = b2.Synapses(cells, members, "nmov_post = mov_pre : 1 (summed)", clock=clock,
                             name="avs_to_members", namespace=ns)
    to_members.connect(i=np.arange(B * n_r * n_phi, dtype=np.int32), j=idx["member"])
    monitor_code = members.run_regularly(MONITOR_CODE, when="groups", order=4,
                                         name="avs_convergence")
    for syn in (neighbours, to_pools):
        for upd in syn.summed_updaters.values():
            upd.order = 1
    for upd in to_members.summed_updaters.values():
        upd.order = 3
    objects = [members, cells, pools, outputs, neighbours, to_pools, rates, to_members,
               monitor_code]

    if standalone:
        stop_fn = _stop_function(b2)
        batch = b2.NeuronGroup(1, "ndone : 1\nstopped : 1", clock=clock, name="avs_batch",
                               namespace={**ns, "stop_when": stop_fn}, order=10)
        to_batch = b2.Synapses(members, batch, "ndone_post = done_pre : 1 (summed)",
                               clock=clock, name="avs_to_batch", namespace=ns)
        to_batch.connect(i=np.arange(B, dtype=np.int32), j=np.zeros(B, dtype=np.int32))
        for upd in to_batch.summed_updaters.values():
            upd.order = 5
        stopper = batch.run_regularly("stopped = stop_when(1.0 * int(ndone > n_members - 0.5))",
                                      when="groups", order=6, name="avs_stop")
        objects += [batch, to_batch, stopper]
    else:
        @b2.network_operation(clock=clock, when="groups", order=6, name="avs_stop")
        def _stop():
            if np.all(members.done[:] > 0.5):
                net.stop()

        objects.append(_stop)
    monitor = None
    if record:
        monitor = b2.StateMonitor(cells, ["T", "F"], record=True, clock=clock,
                                  name="avs_snapshots", when="start")
        objects.append(monitor)
    net = b2.Network(*objects, name="avs_network")
    groups = {"cells": cells, "members": members, "pools": pools}
    return _Built(key=(), net=net, groups=groups, monitor=monitor, directory=None)


def _stop_function(b2):
    code = """
    double stop_when(double flag) {
        if (flag > 0.5) Network::_globally_stopped = true;
        return flag;
    }
    """

    @b2.implementation("cpp", code, headers=['"network.h"'])
    @b2.check_units(flag=1, result=1)
    def stop_when(flag):
        return flag

    return stop_when


def _initial_values(problem: Problem) -> dict[tuple[str, str], np.ndarray]:
    """Values of every per-problem variable (inputs, parameters, initial state)."""
    B, n_r, n_phi = problem.shape
    vals: dict[tuple[str, str], np.ndarray] = {
        ("cells", "T"): problem.T0.ravel(), ("cells", "F"): problem.F0.ravel(),
        ("cells", "I_T"): problem.I_T.ravel(), ("cells", "I_F"): problem.I_F.ravel(),
        ("members", "window_steps"): np.full(B, float(problem.window_steps)),
        ("members", "tol"): np.full(B, problem.tol_per_tau),
        ("members", "bound"): np.full(B, problem.divergence_bound),
        ("members", "act"): np.ones(B),
        ("pools", "norm"): np.concatenate([np.repeat(problem.params["row_norm"], n_r),
                                           np.repeat(problem.params["col_norm"], n_phi),
                                           np.ones(B)]),
    }
    for name in PARAM_NAMES:
        vals[("members", name)] = problem.params[name]
    return vals


def _collect(groups, problem: Problem, monitor, snapshot_steps) -> RunState:
    B, n_r, n_phi = problem.shape
    cells, members, pools = (groups[k] for k in ("cells", "members", "pools"))
    PT, PF = np.asarray(pools.P_T[:]), np.asarray(pools.P_F[:])
    nr, nc = B * n_r, B * n_phi
    step = np.asarray(members.step[:])
    conv = np.asarray(members.conv_step[:])
    done = np.asarray(members.done[:]) > 0.5
    diverged = np.asarray(members.diverged[:]) > 0.5
    conv_step = np.where(done & ~diverged, np.round(conv), -1).astype(np.int64)
    snaps = {}
    if monitor is not None and snapshot_steps:
        T_all, F_all = np.asarray(monitor.T[:]), np.asarray(monitor.F[:])
        for s in snapshot_steps:
            if s < T_all.shape[1]:
                snaps[s] = (T_all[:, s].reshape(B, n_r, n_phi).copy(),
                            F_all[:, s].reshape(B, n_r, n_phi).copy())
    return RunState(
        T=np.asarray(cells.T[:]).reshape(B, n_r, n_phi).copy(),
        F=np.asarray(cells.F[:]).reshape(B, n_r, n_phi).copy(),
        U=PT[:nr].reshape(B, n_r).copy(), X=PF[:nr].reshape(B, n_r).copy(),
        V=PT[nr:nr + nc].reshape(B, n_phi).copy(), Y=PF[nr:nr + nc].reshape(B, n_phi).copy(),
        G_T=PT[nr + nc:].copy(), G_F=PF[nr + nc:].copy(),
        converged_step=conv_step, diverged=diverged, steps=int(step.max()), snapshots=snaps,
    )


def run_brian2(problem: Problem, target: str = "cpp_standalone",
               snapshot_steps: tuple[int, ...] = ()) -> RunState:
    """Run ``problem`` on the Brian2 network with code-generation ``target``.

    The model is the same for every target; only where and how the code runs differs.
    """
    if target not in TARGETS:
        raise ValidationError(f"unknown Brian2 target {target!r}", field="target",
                              allowed=TARGETS)
    b2 = import_brian2()
    record = bool(snapshot_steps)
    if target == "cpp_standalone":
        return _run_standalone(b2, problem, record, snapshot_steps)
    b2.prefs.codegen.target = target
    b2.device.reinit() if b2.get_device().__class__.__name__ != "RuntimeDevice" else None
    b2.set_device("runtime")
    b2.start_scope()
    built = _build(b2, problem, record, standalone=False)
    for (group, var), value in _initial_values(problem).items():
        setattr(built.groups[group], var, value)
    built.net.run(problem.max_steps * problem.dt_tau * problem.tau_s * b2.second,
                  namespace={})
    return _collect(built.groups, problem, built.monitor, snapshot_steps)


def _run_standalone(b2, problem: Problem, record: bool, snapshot_steps) -> RunState:
    key = _structure_key(problem, record)
    built = _STANDALONE["built"]
    if built is None or built.key != key:
        digest = hashlib.sha1(repr(key).encode()).hexdigest()[:12]
        directory = cache_dir() / "standalone" / digest
        b2.set_device("cpp_standalone", build_on_run=False, directory=str(directory))
        b2.device.reinit()
        b2.device.activate(build_on_run=False, directory=str(directory))
        b2.prefs.devices.cpp_standalone.openmp_threads = 0
        built = _build(b2, problem, record, standalone=True)
        built.key = key
        built.directory = directory
        defaults = {(g, v): np.zeros_like(val) for (g, v), val in _initial_values(problem).items()}
        for (group, var), value in defaults.items():
            setattr(built.groups[group], var, value)
        built.net.run(problem.max_steps * problem.dt_tau * problem.tau_s * b2.second,
                      namespace={})
        b2.device.build(directory=str(directory), compile=True, run=False, with_output=False)
        _STANDALONE["built"] = built
    run_args = {getattr(built.groups[g], v): val
                for (g, v), val in _initial_values(problem).items()}
    b2.device.run(run_args=run_args, with_output=False)
    return _collect(built.groups, problem, built.monitor, snapshot_steps)
