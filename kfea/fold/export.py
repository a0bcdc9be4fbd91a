"""Write a fold simulation: VTU series with a ParaView ``.pvd`` index, a GIF (or MP4)
animation, FOLD frames.

All writes are atomic (:func:`kfea.fileio.atomic_path`).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from kfea.fileio import atomic_path
from kfea.fold.foldfile import fold_frames
from kfea.fold.results import FoldResult


def _atomic(path: Path, write) -> None:
    """Create the folder, then ``write(tmp)`` into a same-suffix temporary file moved onto
    ``path`` (:func:`kfea.fileio.atomic_path`; writers here choose the format by extension)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(path, keep_suffix=True) as tmp:
        write(tmp)


def save_vtu(result: FoldResult, path: str | Path, *, every: int = 1) -> list[Path]:
    """Write one VTU per frame (``<stem>_0000.vtu`` …) and the ``<stem>.pvd`` series index.

    Point data: displacement (m). Cell data (triangles): panel index. Field data per frame: the
    energies. Bars are written as a second block of line cells with their Green strain and
    axial force; the hinges' fold angles go on the bar of their axis (degrees, + valley).
    """
    import meshio

    path = Path(path)
    stem = path.with_suffix("")
    m = result.model
    key = {tuple(b): i for i, b in enumerate(m.bars.tolist())}
    hinge_bar = np.array(
        [key[(min(j, k), max(j, k))] for j, k in m.hinges[:, :2].tolist()], dtype=np.int64
    )
    written = []
    frames = result.frames[::every]
    for n, fr in enumerate(frames):
        angle = np.zeros(len(m.bars))
        angle[hinge_bar] = np.degrees(fr.fold_angle)
        mesh = meshio.Mesh(
            fr.x,
            [("triangle", m.triangles), ("line", m.bars)],
            point_data={"displacement_m": fr.x - m.nodes},
            cell_data={
                "panel": [m.triangle_panel.astype(float), np.full(len(m.bars), -1.0)],
                "bar_green_strain": [np.zeros(len(m.triangles)), fr.bar_strain],
                "bar_force_N": [np.zeros(len(m.triangles)), fr.bar_force],
                "fold_angle_deg": [np.zeros(len(m.triangles)), angle],
            },
        )
        out = Path(f"{stem}_{n:04d}.vtu")
        _atomic(out, lambda p, mesh=mesh: meshio.write(p, mesh, file_format="vtu"))
        written.append(out)
    entries = "\n".join(
        f'    <DataSet timestep="{fr.load_factor + fr.stage - 1 if fr.stage else 0.0:.6g}" '
        f'part="0" file="{w.name}"/>'
        for fr, w in zip(frames, written, strict=True)
    )
    pvd = (
        '<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n  <Collection>\n'
        f"{entries}\n  </Collection>\n</VTKFile>\n"
    )
    pvd_path = Path(f"{stem}.pvd")
    _atomic(pvd_path, lambda p: p.write_text(pvd, encoding="utf-8"))
    return [pvd_path, *written]


ANIMATION_WRITERS = {".gif": "pillow", ".mp4": "ffmpeg"}


def animation_writer(path: str | Path) -> str:
    """The matplotlib writer of an animation file by its extension: ``.gif`` (Pillow) or
    ``.mp4`` (ffmpeg, when installed); anything else is an :class:`InputError` — raised before
    a long solve, not after it."""
    from kfea.errors import InputError

    suffix = Path(path).suffix.lower()
    if suffix not in ANIMATION_WRITERS:
        raise InputError("an animation is a .gif or .mp4 file", where=str(path))
    writer = ANIMATION_WRITERS[suffix]
    if writer == "ffmpeg":
        from matplotlib.animation import writers

        if not writers.is_available("ffmpeg"):
            raise InputError("writing MP4 needs ffmpeg on the PATH; write a .gif", where=str(path))
    return writer


def save_gif(
    result: FoldResult, path: str | Path, *, every: int = 1, fps: int = 10, dpi: int = 80
) -> Path:
    """Render the motion as an animation (matplotlib, Agg): a GIF (Pillow) or, with ffmpeg
    installed, an MP4 — by the extension of ``path`` (:func:`animation_writer`)."""
    writer = animation_writer(path)
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    from matplotlib.animation import FFMpegWriter, FuncAnimation, PillowWriter
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    m = result.model
    frames = result.frames[::every]
    if frames[-1] is not result.frames[-1]:
        frames.append(result.frames[-1])
    allx = np.concatenate([f.x for f in frames])
    lo, hi = allx.min(axis=0), allx.max(axis=0)
    centre, half = 0.5 * (lo + hi), 0.5 * float((hi - lo).max()) or 1.0
    fig = plt.figure(figsize=(5, 5))
    ax = fig.add_subplot(projection="3d")
    coll = Poly3DCollection(
        frames[0].x[m.triangles], facecolor="#8fb8de", edgecolor="#2b4a6b", linewidths=0.3
    )
    ax.add_collection3d(coll)
    for setter, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre, strict=True):
        setter(c - half, c + half)
    ax.set_axis_off()
    title = ax.set_title("")

    def update(n):
        coll.set_verts(frames[n].x[m.triangles])
        rho = np.degrees(np.abs(frames[n].fold_angle[m.folds])).max() if len(m.folds) else 0.0
        title.set_text(f"frame {n}: max |fold angle| {rho:.1f}°")
        return (coll, title)

    anim = FuncAnimation(fig, update, frames=len(frames), blit=False)
    path = Path(path)
    try:
        chosen = PillowWriter(fps=fps) if writer == "pillow" else FFMpegWriter(fps=fps)
        _atomic(path, lambda p: anim.save(p, writer=chosen, dpi=dpi))
    finally:
        plt.close(fig)
    return path


def save_fold(result: FoldResult, path: str | Path, *, unit: str = "mm", every: int = 1) -> Path:
    """Write the FOLD frames (:func:`kfea.fold.foldfile.fold_frames`) as JSON."""
    data = fold_frames(result, unit=unit, every=every)
    path = Path(path)
    _atomic(path, lambda p: p.write_text(json.dumps(data), encoding="utf-8"))
    return path
