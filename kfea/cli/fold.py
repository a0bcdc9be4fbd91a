"""``kfea fold``: fold a pattern from flat with the bar-and-hinge model.

The fold hinges' stiffness is always an explicit choice: ``--hinges library`` takes the FEA's
hinge results — the shipped hinge-stiffness library (:mod:`kfea.rules.hinges`, queried per fold
hinge at its fold-line length W, its gap L (the hinge's ``length``, else ``--length-scale``), its
thickness and material), or ``--hinge-table FILE`` (one table, a ``kfea hinge`` result, or a
mapping hinge id → table with an optional ``"default"``) —, ``--hinges analytic`` the plate
formula ``k = E t³ / (12 (1 − ν²) L*)``, and ``--hinges linear --fold-k`` a given per-length
stiffness.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from kfea.cli.common import emit_json, info, positive_quantity, quantity


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "fold",
        help="fold a pattern from flat (bar-and-hinge model): frames, energies, actuation moments",
        description="Fold a pattern from flat by ramping the fold hinges' rest angles, all at once "
        "(--to) or as a fold sequence (--sequence). Stops at the last valid frame when panels "
        "penetrate or a fold locks (exit 1; the JSON says why). Quantities take units: "
        "'90 deg', '3 GPa', '0.2 mm'.",
    )
    p.add_argument(
        "pattern", metavar="PATTERN_FILE", help="pattern file (.kfea.json, .fold, .svg, ...)"
    )
    p.add_argument(
        "--to",
        type=quantity("angle"),
        help="fold angle of every M/V fold (e.g. '90 deg'); folds with their own angle in the "
        "pattern (FOLD edges_foldAngle) keep it",
    )
    p.add_argument(
        "--sequence", type=Path, help="JSON fold sequence: {'stages': [{'hinges': {...}}]}"
    )
    p.add_argument(
        "--steps", type=int, default=50, help="steps of the ramp (per stage if not given) [50]"
    )
    p.add_argument(
        "--hinges",
        choices=("library", "analytic", "linear"),
        required=True,
        help="fold-hinge stiffness: FEA tables (the shipped hinge library, or --hinge-table), "
        "the analytic plate formula, or a linear per-length stiffness (--fold-k)",
    )
    p.add_argument("--hinge-table", type=Path, help="hinge result JSON (table, or id → table)")
    p.add_argument(
        "--fold-k", type=positive_quantity("force"), help="per-length fold stiffness (N)"
    )
    p.add_argument(
        "--length-scale",
        type=positive_quantity("length"),
        help="L* of --hinges analytic; the gap L of fold hinges without one (--hinges library)",
    )
    p.add_argument("--material", help="material id for E and ν [the pattern's]")
    p.add_argument("--modulus", type=positive_quantity("pressure"), help="Young's modulus E")
    p.add_argument("--poisson", type=float, help="Poisson ratio ν")
    p.add_argument(
        "--thickness", type=positive_quantity("length"), help="sheet thickness [the pattern's]"
    )
    p.add_argument("--triangulation", choices=("N4B5", "N5B8"), default="N4B5", help="[N4B5]")
    p.add_argument("--bar-law", choices=("linear", "ogden"), default="linear", help="[linear]")
    p.add_argument(
        "--support",
        metavar="PANEL",
        help="panel held against rigid motion [the panel nearest the middle of the sheet]",
    )
    p.add_argument(
        "--no-intersection-check", action="store_true", help="skip the penetration check"
    )
    p.add_argument(
        "--rtol",
        type=float,
        default=1e-8,
        help="Newton tolerance relative to the fold hinges' force scale [1e-8]",
    )
    p.add_argument("--units", help="length unit of files that carry none (e.g. mm)")
    p.add_argument(
        "--animate", type=Path, metavar="GIF", help="write an animation (.gif; .mp4 with ffmpeg)"
    )
    p.add_argument("--vtu", type=Path, metavar="PVD", help="write a VTU series with a .pvd index")
    p.add_argument("--fold-out", type=Path, metavar="FOLD", help="write FOLD frames")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    p.set_defaults(run=run)


def _elastic(args: argparse.Namespace, pattern) -> tuple[float, float]:
    from kfea.errors import InputError

    E, nu = args.modulus, args.poisson
    material = args.material or pattern.material
    if (E is None or nu is None) and material:
        from kfea import materials

        card_E, card_nu = materials.get(material).elastic()
        E = card_E if E is None else E
        nu = card_nu if nu is None else nu
    if E is None:
        raise InputError("give --modulus or a material (--material, or the pattern's)")
    return float(E), 0.3 if nu is None else float(nu)


def _tables(path: Path) -> dict[str, Any]:
    from kfea.errors import InputError
    from kfea.fold.hinges import TableHinge

    data = _read_json(path)
    if isinstance(data, dict) and "angle_rad" in data:
        return {"default": TableHinge.from_json(data, where=str(path))}
    if not isinstance(data, dict):
        raise InputError(
            "a hinge table file is a table or a mapping hinge id → table", where=str(path)
        )
    return {k: TableHinge.from_json(v, where=f"{path}: {k}") for k, v in data.items()}


def _library_tables(args: argparse.Namespace, pattern, thickness: float) -> dict[str, Any]:
    """One table per fold hinge from the shipped hinge-stiffness library (module docstring)."""
    import numpy as np

    from kfea.errors import InputError
    from kfea.fold.hinges import TableHinge
    from kfea.rules import query_hinge, read_hinges

    library, _ = read_hinges()
    tables = {}
    for hinge in (h for h in pattern.hinges if h.kind == "fold"):
        where = f"--hinges library: fold hinge {hinge.id}"
        gap = hinge.length if hinge.length is not None else args.length_scale
        material = hinge.material or args.material or pattern.material
        if gap is None or material is None:
            raise InputError(
                "the library needs the hinge's gap length (--length-scale) and material "
                "(--material), or pass --hinge-table",
                where=where,
            )
        width = float(np.linalg.norm(np.subtract(*np.asarray(hinge.line, dtype=float))))
        try:
            found = query_hinge(
                library,
                width=width,
                length=gap,
                thickness=hinge.thickness or thickness,
                material=material,
            )
        except InputError as exc:
            raise InputError(f"{exc.message} (or pass --hinge-table)", where=where) from None
        tables[hinge.id] = TableHinge.from_json(found["table"], where=where)
    return tables


def _read_json(path: Path) -> Any:
    from kfea.errors import InputError

    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise InputError(f"cannot read ({exc.strerror})", where=str(path)) from None
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise InputError(f"not JSON ({exc})", where=str(path)) from None


def build(args: argparse.Namespace):
    """Pattern → model → system and the stages to run (shared with tests)."""
    from kfea.errors import InputError, KfeaError
    from kfea.fold import FoldSystem, Stiffness, from_pattern, parse_sequence, targets_from_pattern
    from kfea.fold.bars import BarLaw
    from kfea.io import read_pattern

    pattern = read_pattern(args.pattern, units=args.units)
    try:
        model = from_pattern(pattern, triangulation=args.triangulation)
    except KfeaError as exc:  # the model names the pattern's element; say which file too
        where = f"{args.pattern}: {exc.where}" if exc.where else str(args.pattern)
        raise type(exc)(exc.message, where=where) from None
    thickness = args.thickness or pattern.thickness
    if thickness is None:
        raise InputError("give --thickness (the pattern has none)")
    E, nu = _elastic(args, pattern)
    kw: dict[str, Any] = {}
    if args.hinges == "library":
        if args.hinge_table is not None:
            tables = _tables(args.hinge_table)
        else:
            tables = _library_tables(args, pattern, thickness)
        kw = {"fold": "table", "default_table": tables.pop("default", None), "tables": tables}
    elif args.hinges == "analytic":
        kw = {"fold": "analytic", "length_scale": args.length_scale}
    else:
        if args.fold_k is None:
            raise InputError("--hinges linear needs --fold-k (per-length stiffness, e.g. '0.01 N')")
        kw = {"fold": "linear", "fold_k": args.fold_k}
    stiffness = Stiffness(
        modulus=E, poisson=nu, thickness=thickness, bar_law=BarLaw(args.bar_law), **kw
    )
    system = FoldSystem(model, stiffness)
    if args.steps < 1:
        raise InputError(f"--steps must be ≥ 1, got {args.steps}")
    if args.sequence is not None and args.to is not None:
        raise InputError("give --to (every fold at once) or --sequence FILE, not both")
    if args.sequence is not None:
        data = _read_json(args.sequence)
        if isinstance(data, dict) and isinstance(data.get("stages"), list):
            for st in data["stages"]:
                if isinstance(st, dict):
                    st.setdefault("steps", args.steps)
        stages = parse_sequence(data, model, where=str(args.sequence))
    else:
        from kfea.fold.sequence import Stage

        try:
            targets = targets_from_pattern(model, args.to)
        except InputError as exc:
            hint = "" if args.to is not None else "; give --to ANGLE or --sequence FILE"
            raise InputError(exc.message + hint, where=str(args.pattern)) from None
        own = sorted({model.group_names[model.hinge_group[e]] for e in _own_angle(model)})
        if args.to is not None and own:
            info(
                f"kfea fold: {len(own)} fold(s) keep the pattern's own fold angle, not --to: "
                + ", ".join(own[:5])
                + (" ..." if len(own) > 5 else "")
            )
        stages = [Stage(targets, args.steps, "all")]
    return pattern, system, stages


def _own_angle(model):
    """Fold elements whose pattern hinge carries its own target fold angle."""
    import numpy as np

    return model.folds[np.isfinite(model.fold_target[model.folds])]


def run(args: argparse.Namespace) -> int:
    """Run ``kfea fold``; exit 0 (folded to the targets), 1 (stopped at the last valid frame:
    panels penetrate or a fold locked; the JSON says why), 3 (no convergence)."""
    from kfea.cli.common import Progress
    from kfea.errors import InputError
    from kfea.fold import NewtonOptions, fold
    from kfea.fold.solvers import central_panel, support_dofs

    if not 0 < args.rtol < 1:
        raise InputError(f"--rtol must be in (0, 1), got {args.rtol}")

    if args.animate:
        from kfea.fold.export import animation_writer

        animation_writer(args.animate)  # a bad extension fails now, not after the solve
    pattern, system, stages = build(args)
    result = fold(
        system,
        stages,
        fixed=support_dofs(system.model, args.support or central_panel(system.model)),
        check_intersections=not args.no_intersection_check,
        options=NewtonOptions(rtol=args.rtol),
        progress=Progress("fold"),
    )
    outputs = {}
    if args.vtu:
        from kfea.fold.export import save_vtu

        outputs["vtu"] = str(save_vtu(result, args.vtu)[0])
    if args.animate:
        from kfea.fold.export import save_gif

        outputs["animation"] = str(
            save_gif(result, args.animate, every=max(1, len(result.frames) // 40))
        )
    if args.fold_out:
        from kfea.fold.export import save_fold

        outputs["fold"] = str(save_fold(result, args.fold_out, unit=pattern.units or "mm"))
    doc = result.to_json(frames=True)
    doc["pattern"] = str(args.pattern)
    doc["outputs"] = outputs
    if result.stop_reason:
        info(f"kfea fold: stopped at the last valid frame: {result.stop_reason}")
    if args.json:
        emit_json(doc)
    else:
        _table(doc)
    return {None: 0, "convergence": 3}.get(result.stop_kind, 1)


def _table(doc: dict[str, Any]) -> None:
    import math

    print(
        f"{doc['pattern']}: {doc['model']['panels']} panels, {doc['model']['dof']} DOF, "
        f"{doc['frames']} frames, {doc['newton_iterations']} Newton iterations, "
        f"{doc['wall_s']:.2f} s"
    )
    print("completed" if doc["completed"] else f"stopped: {doc['stop_reason']}")
    print(f"{'hinge':<12} {'fold angle':>12} {'actuation':>14}")
    for name, rho in doc["fold_angle_rad"].items():
        act = doc["actuation_moment_N_m"].get(name, 0.0)
        print(f"{name:<12} {math.degrees(rho):>10.2f}° {act:>12.4g} N·m")
    for k, v in doc["energy_J"].items():
        print(f"{k:<14} {v:.4g}")
