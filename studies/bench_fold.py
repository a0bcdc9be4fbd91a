"""Benchmark: rigid folding of Miura-ori sheets of increasing size with the bar-and-hinge model.

Each sheet (n × n parallelogram panels, a = b = 10 mm, γ = 60°, E = 3 GPa, t = 0.2 mm, linear
fold stiffness 0.1 N per unit length, N4B5, linear panel-bending law), supported at its central
panel, is folded from flat
to the rigid-folding state θ = 0.7 rad (Schenk & Guest 2013) by ramping all rest angles in 50
steps, with the panel self-intersection check after every step and the Newton tolerance
``rtol = 1e-6`` (relative to the fold hinges' force scale; the final deviation from the closed
form shows the accuracy). Reported per size: panels, nodes, DOF, steps done, linear solves
(Newton iterations) and tangent factorisations (modified Newton), build (pattern, model,
system) and fold wall and CPU time, the CPU time spent in the factorisations, and the largest
deviation of the final sheet from the closed-form folded shape (after removing the rigid
motion). The growth exponents are the log-log slopes of fold wall and CPU time against panels
over the sizes with at least 400 panels; ``target`` compares the 10,000-panel, 50-step row
(build + fold) with the issue's 10 s.

Panel bending is linear here (``--bend-law superlinear`` for kfea's default): the panels of a
rigid fold stay flat, where the super-linear law's tangent is its floor ``0.001 L₀ k`` (energy
``∝ |Δθ|^{7/3}`` has zero curvature at rest), so every panel is a nearly singular mode of the
Newton tangent; at 10,000 panels that costs 77 factorisations and 173 solves for the 50 steps
instead of 57 and 125 (11.4 s wall instead of 8 s, measured 2026-12-14).

Each size runs with every Newton linear solver of ``--solver`` (default ``auto``; ``superlu``:
SuperLU in symmetric mode on the nested-dissection order; ``multifrontal``: kfea's multifrontal
LDLᵀ, the choice of ``auto`` without ``pypardiso``; ``pardiso``: MKL PARDISO through the
optional ``pypardiso`` with ``--pardiso-threads`` threads, default 2, Cholesky first and LDLᵀ
for indefinite tangents; :class:`kfea.fold.linalg.TangentFactorizer`). The JSON's
``by_solver`` holds the growth exponents and the target line of each; ``growth_exponent(_cpu)``
and ``target`` are those of the last solver. ``factor_cpu_s`` is the CPU time of the
factorisations, ``tangent_cpu_s`` that of assembling the tangents they factorise.

Run: ``python studies/bench_fold.py [--max-panels 10000] [--steps 50] [--solver ...]``.
Every run is a fresh subprocess (:func:`kfea.study.bench.run_in_child`) with single-threaded
BLAS (``--threads``); times are wall-clock on whatever else the machine is doing (the 1-minute
load averages before and after each size go in the JSON and the one before in the table's last
column; the CPU times are the fairer measure on a shared machine). Saves
``reports/bench/fold.json`` atomically after every size (:func:`kfea.study.bench.save_report`).
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time
from pathlib import Path

import numpy as np

SIDES = (5, 10, 20, 40, 70, 100)
OUTPUT = Path("reports/bench/fold.json")
A = B = 10e-3
GAMMA = math.radians(60)
THETA = 0.7


def run_case(
    n: int,
    steps: int = 50,
    *,
    rtol: float = 1e-6,
    check: bool = True,
    bend_law: str = "linear",
    solver: str = "auto",
    threads: int | None = None,
) -> dict:
    """Fold one ``n × n`` Miura sheet supported at its central panel; returns the measured row.

    ``bend_law``: the panel-bending law (``"linear"`` by default here, see the module
    docstring; ``"superlinear"`` is kfea's default). ``solver``, ``threads``: the Newton's
    ``linear_solver`` and PARDISO threads (:func:`kfea.fold.solvers.fold_factorizer`).
    """
    from scipy.spatial import cKDTree

    import kfea.fold.solvers as solvers
    from kfea.fold import FoldSystem, NewtonOptions, Stiffness, fold, from_pattern
    from kfea.fold.kinematics import miura_nodes, miura_targets
    from kfea.pattern.generators.miura import miura_ori

    t0, c0 = time.perf_counter(), time.process_time()
    pattern = miura_ori(n, n, a=A, b=B, gamma=GAMMA)
    model = from_pattern(pattern)
    stiffness = Stiffness(
        modulus=3e9, thickness=0.2e-3, fold="linear", fold_k=0.1, bend_law=bend_law
    )
    system = FoldSystem(model, stiffness)
    fixed = solvers.support_dofs(model, solvers.central_panel(model))
    build_s, build_cpu = time.perf_counter() - t0, time.process_time() - c0
    counts = {"factor_cpu_s": 0.0, "tangent_cpu_s": 0.0}
    original_init = solvers.Newton.__init__
    original_factorize, original_evaluate = solvers.Newton.factorize, solvers.Newton.evaluate

    def counting_init(self, *args, **kw):  # keep a handle on the solver to read its counters
        original_init(self, *args, **kw)
        counts["newton"] = self

    def timed(method, key):
        def run(*args, **kw):
            c = time.process_time()
            try:
                return method(*args, **kw)
            finally:
                if key == "factor_cpu_s" or kw.get("tangent", True):
                    counts[key] += time.process_time() - c

        return run

    solvers.Newton.__init__ = counting_init
    solvers.Newton.factorize = timed(original_factorize, "factor_cpu_s")
    solvers.Newton.evaluate = timed(original_evaluate, "tangent_cpu_s")
    t1, c1 = time.perf_counter(), time.process_time()
    try:
        result = fold(
            system,
            miura_targets(pattern, GAMMA, THETA),
            steps=steps,
            fixed=fixed,
            check_intersections=check,
            options=NewtonOptions(rtol=rtol, linear_solver=solver, threads=threads),
        )
    finally:
        solvers.Newton.__init__ = original_init
        solvers.Newton.factorize, solvers.Newton.evaluate = original_factorize, original_evaluate
    fold_s, fold_cpu = time.perf_counter() - t1, time.process_time() - c1
    exact = miura_nodes(n, n, A, B, GAMMA, THETA)[
        cKDTree(miura_nodes(n, n, A, B, GAMMA, 0.0)).query(model.nodes)[1]
    ]
    newton = counts["newton"]
    factorizer = newton.factorizer
    return {
        "panels": n * n,
        "solver": solver,
        "backends": factorizer.counts,
        "pardiso_threads": factorizer.pardiso_threads,
        "fallbacks": factorizer.fallbacks,
        "bend_law": bend_law,
        "nodes": model.n_nodes,
        "dof": 3 * model.n_nodes,
        "steps": steps,
        "steps_done": len(result.frames) - 1,
        "completed": result.completed,
        "stop_reason": result.stop_reason,
        "linear_solves": newton.solves,
        "factorizations": newton.factorizations,
        "build_s": build_s,
        "build_cpu_s": build_cpu,
        "fold_s": fold_s,
        "fold_cpu_s": fold_cpu,
        "factor_cpu_s": counts["factor_cpu_s"],
        "tangent_cpu_s": counts["tangent_cpu_s"],
        "wall_s": build_s + fold_s,
        "cpu_s": build_cpu + fold_cpu,
        "max_deviation_m": float(np.abs(_aligned(result.last.x, exact) - exact).max()),
    }


def _aligned(x: np.ndarray, ref: np.ndarray) -> np.ndarray:
    xc, rc = x.mean(axis=0), ref.mean(axis=0)
    u, _, vt = np.linalg.svd((x - xc).T @ (ref - rc))
    d = np.sign(np.linalg.det(u @ vt))
    return (x - xc) @ (u @ np.diag([1, 1, d]) @ vt) + rc


def growth(rows: list[dict], key: str = "fold_s", min_panels: int = 400) -> float | None:
    """Log-log slope of ``key`` (fold wall time by default) against panel count over the
    completed sizes with at least ``min_panels`` panels
    (:func:`kfea.study.bench.growth_exponent`)."""
    from kfea.study.bench import growth_exponent

    return growth_exponent(
        rows, key, size="panels", where=lambda r: r["panels"] >= min_panels and r["completed"]
    )


def target_line(
    rows: list[dict],
    panels: int = 10000,
    steps: int = 50,
    limit_s: float = 10.0,
    solver: str | None = None,
):
    """The issue's target, a ``panels``-panel sheet folded in ``steps`` steps in ``limit_s``
    (build + fold, wall and CPU), against the measured row of ``solver`` (any if None; None if
    not run)."""
    row = next(
        (
            r
            for r in rows
            if r["panels"] == panels and r["steps"] == steps and solver in (None, r.get("solver"))
        ),
        None,
    )
    if row is None:
        return None
    return {
        "solver": row.get("solver"),
        "panels": panels,
        "steps": steps,
        "target_s": limit_s,
        "wall_s": row["wall_s"],
        "cpu_s": row["cpu_s"],
        "completed": row["completed"],
        "met": bool(row["completed"] and row["wall_s"] <= limit_s),
        "cpu_over_target": row["cpu_s"] / limit_s,
        "load_average_1min": row.get("load_average_1min"),
    }


COLUMNS = (
    ("solver", "solver", "{:>8s}"),
    ("panels", "panels", "{:>7d}"),
    ("dof", "DOF", "{:>6d}"),
    ("steps_done", "steps", "{:>5d}"),
    ("linear_solves", "solves", "{:>6d}"),
    ("factorizations", "factor", "{:>6d}"),
    ("build_s", "build s", "{:>8.2f}"),
    ("build_cpu_s", "b cpu s", "{:>8.2f}"),
    ("fold_s", "fold s", "{:>8.2f}"),
    ("fold_cpu_s", "f cpu s", "{:>8.2f}"),
    ("factor_cpu_s", "LU cpu", "{:>8.2f}"),
    ("tangent_cpu_s", "K cpu", "{:>8.2f}"),
    ("max_deviation_m", "dev m", "{:>9.2e}"),
)


def _width(fmt: str) -> int:
    """Field width of a ``{:>Nx}`` column format."""
    return int(fmt[3:].rstrip("}").split(".")[0].rstrip("dsfe"))


def main(argv: list[str] | None = None) -> int:
    """Run the sizes, print the table, save the JSON (after every size)."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--max-panels", type=int, default=10000)
    ap.add_argument("--steps", type=int, default=50)
    ap.add_argument("--threads", type=int, default=1, help="BLAS threads [1]")
    ap.add_argument(
        "--solver",
        default="auto",
        help="comma-separated NewtonOptions.linear_solver values, each run at every size, "
        "e.g. superlu,pardiso [auto]",
    )
    ap.add_argument("--pardiso-threads", type=int, default=2, help="PARDISO threads [2]")
    ap.add_argument("--bend-law", default="linear", choices=("linear", "superlinear"))
    ap.add_argument("-o", "--output", type=Path, default=OUTPUT)
    args = ap.parse_args(argv)
    solvers = [name.strip() for name in args.solver.split(",") if name.strip()]
    rows: list[dict] = []
    print(" ".join(f"{h:>{_width(fmt)}}" for _, h, fmt in COLUMNS), flush=True)
    from kfea.study.bench import machine, run_in_child, save_report

    doc = {
        "benchmark": "bar-and-hinge rigid Miura folding",
        "parameters": {"a_m": A, "b_m": B, "gamma_rad": GAMMA, "theta_rad": THETA},
        "support": "central panel (kfea.fold.solvers.central_panel)",
        "bend_law": args.bend_law,
        "blas_threads": args.threads,
        "pardiso_threads": args.pardiso_threads,
        "solvers": solvers,
        "machine": machine(),
    }
    for n in SIDES:
        if n * n > args.max_panels:
            break
        for solver in solvers:
            load = os.getloadavg()[0]
            call = (
                f"b.run_case({n}, {args.steps}, bend_law={args.bend_law!r}, solver={solver!r}, "
                f"threads={args.pardiso_threads!r})"
            )
            r = run_in_child(__file__, call, threads=args.threads)
            r["load_average_1min"] = [load, os.getloadavg()[0]]
            rows.append(r)
            print(
                " ".join(fmt.format(r[k]) for k, _, fmt in COLUMNS)
                + f" {load:5.2f}"
                + ("" if r["completed"] else f"  stopped: {r['stop_reason']}"),
                flush=True,
            )
            mine = [row for row in rows if row["solver"] == solver]
            doc.update(
                growth_exponent=growth(mine),
                growth_exponent_cpu=growth(mine, "fold_cpu_s"),
                target=target_line(rows, steps=args.steps, solver=solver),
            )
            doc.setdefault("by_solver", {})[solver] = {
                k: doc[k] for k in ("growth_exponent", "growth_exponent_cpu", "target")
            }
            doc["rows"] = rows
            save_report(doc, args.output)
    for solver in solvers:
        print(
            f"{solver}: growth exponent (fold wall / CPU time vs panels, ≥ 400 panels): "
            f"{doc['by_solver'][solver]['growth_exponent']} / "
            f"{doc['by_solver'][solver]['growth_exponent_cpu']}"
        )
        t = doc["by_solver"][solver]["target"]
        if t:
            print(
                f"{solver}: target {t['panels']} panels, {t['steps']} steps in {t['target_s']} s: "
                f"{t['wall_s']:.1f} s wall, {t['cpu_s']:.1f} s CPU "
                f"(1-min load {t['load_average_1min']}) -> " + ("met" if t["met"] else "NOT met")
            )
    return 0


if __name__ == "__main__":
    sys.exit(main())
