"""Results of a fold simulation: frames of the motion and the quantities along the path.

A :class:`FoldResult` holds one :class:`Frame` per converged step (the flat start included) and
the reason the run stopped early, if it did. ``to_json()`` summarises (fold angles of every
pattern hinge per frame, energies, actuation moments, reactions); ``save_vtu`` / ``save_gif`` /
``to_fold`` (in :mod:`kfea.fold.export`) write the motion.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from kfea.fold.model import FOLD, BarHingeModel


@dataclass(frozen=True, eq=False)
class Frame:
    """One converged configuration.

    Attributes
    ----------
    x
        (N, 3) coordinates (m).
    theta
        (H,) dihedral angles of the hinge elements (rad, π flat).
    theta0
        (H,) their rest angles at this frame.
    moment
        (H,) hinge moments ``dΨ/dθ`` (N·m).
    actuation
        (H,) moment an actuator at each element supplies, in the fold-angle sense (N·m): the
        model's spring moment minus the passive spring's (rest flat) at the same angle.
    bar_strain, bar_force
        (B,) Green strain and axial force (N) of the bars.
    reactions
        (N, 3) support reactions (N).
    energy
        Stretching, folding and bending energy (J).
    load_factor
        Path parameter (ramp fraction, load factor λ).
    stage, step, iterations
        Where on the path the frame sits and the Newton iterations it took.
    """

    x: np.ndarray
    theta: np.ndarray
    theta0: np.ndarray
    moment: np.ndarray
    actuation: np.ndarray
    bar_strain: np.ndarray
    bar_force: np.ndarray
    reactions: np.ndarray
    energy: dict[str, float]
    load_factor: float = 0.0
    stage: int = 0
    step: int = 0
    iterations: int = 0

    @property
    def fold_angle(self) -> np.ndarray:
        """(H,) signed fold angles ``ρ = π − θ`` (rad; + valley)."""
        return np.pi - self.theta


@dataclass(eq=False)
class FoldResult:
    """The frames of a fold simulation and why it stopped.

    Attributes
    ----------
    model
        The bar-and-hinge model.
    frames
        Converged frames, the flat start first.
    stop_reason
        ``None`` when the path completed, else why it stopped at the last valid frame
        (penetration, angle limit reached, no convergence).
    wall_s, iterations
        Wall time of the solve and total Newton iterations.
    """

    model: BarHingeModel
    frames: list[Frame] = field(default_factory=list)
    stop_reason: str | None = None
    stop_kind: str | None = None
    wall_s: float = 0.0
    iterations: int = 0

    @property
    def completed(self) -> bool:
        """Whether the whole path was followed."""
        return self.stop_reason is None

    @property
    def last(self) -> Frame:
        """The last valid frame."""
        return self.frames[-1]

    def hinge_fold_angles(self, frame: Frame | None = None) -> dict[str, float]:
        """Mean signed fold angle (rad) of each pattern fold hinge at ``frame`` (default last)."""
        frame = frame or self.last
        return _per_hinge(self.model, frame.fold_angle, mean=True)

    def actuation_moments(self, frame: Frame | None = None) -> dict[str, float]:
        """Total actuation moment (N·m, fold-angle sense) of each pattern fold hinge."""
        frame = frame or self.last
        return _per_hinge(self.model, frame.actuation, mean=False)

    def to_frame(self):
        """A pandas DataFrame: one row per frame with energies, load factor and fold angles."""
        import pandas as pd

        rows = []
        for f in self.frames:
            row: dict[str, Any] = {"stage": f.stage, "step": f.step, "load_factor": f.load_factor}
            row.update(f.energy)
            row["iterations"] = f.iterations
            row.update({f"rho_{k}_rad": v for k, v in self.hinge_fold_angles(f).items()})
            rows.append(row)
        return pd.DataFrame(rows)

    def to_json(self, *, frames: bool = True) -> dict[str, Any]:
        """JSON-ready summary (SI units in the keys)."""
        m = self.model
        last = self.last
        lengths = _per_hinge(m, m.hinge_length, mean=False)
        act = self.actuation_moments()
        out: dict[str, Any] = {
            "model": m.summary(),
            "completed": self.completed,
            "stop_reason": self.stop_reason,
            "stop_kind": self.stop_kind,
            "frames": len(self.frames),
            "newton_iterations": self.iterations,
            "wall_s": self.wall_s,
            "energy_J": last.energy,
            "fold_angle_rad": self.hinge_fold_angles(),
            # the rest angles the hinges are driven to at the last frame: where the fold would
            # sit without the rest of the sheet (compare with fold_angle_rad)
            "rest_fold_angle_rad": _per_hinge(m, np.pi - last.theta0, mean=True),
            "actuation_moment_N_m": act,
            "actuation_moment_per_length_N": {k: v / lengths[k] for k, v in act.items()},
            "max_abs_bar_strain": float(np.abs(last.bar_strain).max())
            if len(last.bar_strain)
            else 0.0,
            "reaction_N": {
                str(n): last.reactions[n].tolist()
                for n in np.flatnonzero(np.abs(last.reactions).sum(axis=1) > 0)
            },
            "warnings": list(m.warnings),
        }
        if frames:
            out["path"] = [
                {
                    "stage": f.stage,
                    "step": f.step,
                    "load_factor": f.load_factor,
                    "iterations": f.iterations,
                    "energy_J": f.energy,
                    "fold_angle_rad": self.hinge_fold_angles(f),
                }
                for f in self.frames
            ]
        return out


def _per_hinge(model: BarHingeModel, values: np.ndarray, *, mean: bool) -> dict[str, float]:
    fold = np.flatnonzero(model.hinge_kind == FOLD)
    g = model.hinge_group[fold]
    n = len(model.group_names)
    total = np.bincount(g, weights=values[fold], minlength=n)
    count = np.bincount(g, minlength=n)
    return {
        model.group_names[i]: float(total[i] / count[i] if mean else total[i])
        for i in np.flatnonzero(count)
    }
