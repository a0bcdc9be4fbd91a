"""Acceptance of issue 8 from the command line: ``kfea fold`` exactly as the issue writes it, on
pattern and FOLD files written by ``kfea pattern generate`` and read through the real readers,
with its VTU series (meshio), GIF animation (Pillow) and FOLD frames (kfea's FOLD reader)
checked against the JSON and against the dihedral angle recomputed from the written coordinates.
"""

import json
import math
import xml.etree.ElementTree as ET

import meshio
import numpy as np
import pytest
from PIL import Image

from kfea.cli.main import main
from kfea.io import read_pattern

E, T, NU = 3e9, 0.2e-3, 0.3  # the sheet of the analytic runs: 3 GPa, 0.2 mm, ν (CLI default)


def kfea(argv, capsys) -> tuple[int, dict | None, str]:
    """``kfea ARGV`` through the real entry point: exit code, the JSON document, stderr."""
    code = main(["fold", *map(str, argv)])
    cap = capsys.readouterr()
    return code, (json.loads(cap.out) if "--json" in argv and cap.out else None), cap.err


@pytest.fixture(scope="module")
def generated(tmp_path_factory):
    """A 2 × 2 Miura sheet (10 mm sides, 60°) written by ``kfea pattern generate`` twice: as a
    native pattern (Kapton, 0.2 mm) and as a FOLD file."""
    d = tmp_path_factory.mktemp("gen")
    gen = ["pattern", "generate", "miura_ori", "--n", "2", "--m", "2", "--a", "10 mm"]
    gen += ["--b", "10 mm", "--gamma", "60 deg", "--thickness", "0.2 mm"]
    assert main([*gen, "--material", "kapton_hn", "-o", str(d / "miura.kfea.json")]) == 0
    assert main([*gen, "-o", str(d / "miura.fold")]) == 0
    return d


OUTLINE = [[0, 1], [1, 2], [2, 3], [3, 4], [4, 5], [5, 6], [6, 7], [7, 0]]


def strip_fold(path, letters=("V", "V"), faces_extra=()):
    """A FOLD file of three 10 mm squares in a row joined by the folds x = 10 and x = 20 mm."""
    data = {
        "file_spec": 1.1,
        "frame_unit": "mm",
        "vertices_coords": [
            [0, 0],
            [10, 0],
            [20, 0],
            [30, 0],
            [30, 10],
            [20, 10],
            [10, 10],
            [0, 10],
        ],
        "edges_vertices": [*OUTLINE, [1, 6], [2, 5]],
        "edges_assignment": ["B"] * 8 + list(letters),
        "faces_vertices": [[0, 1, 6, 7], [1, 2, 5, 6], [2, 3, 4, 5], *faces_extra],
    }
    path.write_text(json.dumps(data))
    return path


ANALYTIC = ["--hinges", "analytic", "--modulus", "3 GPa", "--json"]


def dihedral_fold_angles(frame_xyz, faces, edges, letters):
    """|ρ| of every M/V edge from the two written faces on it (normals' angle), signed by the
    written assignment: an independent evaluation of the fold angle from nodal coordinates."""
    out = []
    for (a, b), letter in zip(edges, letters, strict=True):
        if letter not in ("M", "V"):
            continue
        on = [f for f in faces if a in f and b in f]
        assert len(on) == 2
        n = [
            np.cross(frame_xyz[f[1]] - frame_xyz[f[0]], frame_xyz[f[2]] - frame_xyz[f[0]])
            for f in on
        ]
        cos = np.dot(n[0], n[1]) / np.linalg.norm(n[0]) / np.linalg.norm(n[1])
        out.append((1 if letter == "V" else -1) * math.acos(np.clip(cos, -1, 1)))
    return np.sort(out)


def test_issue_command_line_on_a_generated_pattern(generated, tmp_path, capsys):
    """``kfea fold PATTERN --to 90deg --steps 6 --hinges library --json --animate out.gif`` on
    the generated Kapton sheet (library tables per fold: its length, a 1 mm gap, 0.2 mm); the
    outputs agree with the JSON frame for frame."""
    gif, pvd, fold = tmp_path / "out.gif", tmp_path / "m.pvd", tmp_path / "m.fold"
    argv = [generated / "miura.kfea.json", "--to", "90deg", "--steps", "6", "--hinges", "library"]
    argv += ["--length-scale", "1 mm", "--json", "--animate", gif, "--vtu", pvd, "--fold-out", fold]
    code, doc, err = kfea(argv, capsys)
    assert code == 0 and doc["completed"] and doc["stop_reason"] is None, err
    assert doc["frames"] == 7 and len(doc["path"]) == 7
    names = {"Z0_1", "Z1_1", "S1_0", "S1_1"}
    assert set(doc["fold_angle_rad"]) == set(doc["actuation_moment_N_m"]) == names
    # mountain folds fold negative, valley folds positive (the generator's assignments)
    assignment = {h.id: h.assignment for h in read_pattern(generated / "miura.kfea.json").hinges}
    for name, rho in doc["fold_angle_rad"].items():
        assert np.sign(rho) == (1 if assignment[name] == "V" else -1) and abs(rho) > 1.0
        assert doc["rest_fold_angle_rad"][name] == pytest.approx(np.sign(rho) * math.pi / 2)
        assert np.sign(doc["actuation_moment_N_m"][name]) == np.sign(rho)
    assert all(doc["energy_J"][k] > 0 for k in ("stretching_J", "folding_J", "bending_J"))
    assert set(doc["reaction_N"]) and doc["max_abs_bar_strain"] > 0
    # the animation: a GIF with one picture per frame, and the sheet moves
    with Image.open(gif) as im:
        assert im.format == "GIF" and im.n_frames == doc["frames"]
        first = np.asarray(im.convert("RGB"))
        im.seek(im.n_frames - 1)
        assert np.abs(np.asarray(im.convert("RGB"), dtype=int) - first).sum() > 0
    # the VTU series: the .pvd lists one file per frame; meshio opens each
    files = [e.get("file") for e in ET.parse(pvd).getroot().iter("DataSet")]
    assert len(files) == doc["frames"]
    meshes = [meshio.read(tmp_path / f) for f in files]
    last = meshes[-1]
    assert np.abs(meshes[0].point_data["displacement_m"]).max() == 0
    strain = last.cell_data_dict["bar_green_strain"]["line"]
    assert np.abs(strain).max() == pytest.approx(doc["max_abs_bar_strain"], rel=1e-12)
    vtu_angles = np.sort(last.cell_data_dict["fold_angle_deg"]["line"])
    # the FOLD frames: json and kfea's FOLD reader read them; the angles are the JSON's
    data = json.loads(fold.read_text())
    assert len(data["file_frames"]) == doc["frames"] and data["frame_unit"] == "mm"
    xyz = np.array(data["file_frames"][-1]["vertices_coords"]) * 1e-3
    assert np.allclose(xyz, last.points, atol=1e-12)
    written = np.array(data["file_frames"][-1]["edges_foldAngle"])
    folds = np.array([a in ("M", "V") for a in data["edges_assignment"]])
    expect = np.sort(np.degrees(list(doc["fold_angle_rad"].values())))
    assert np.allclose(np.sort(written[folds]), expect, atol=1e-9)
    assert np.allclose(vtu_angles, np.sort(written), atol=1e-9)
    # seed eq. 5 against the normals of the written faces (N4B5: fold edges border 2 triangles)
    recomputed = dihedral_fold_angles(
        xyz, data["faces_vertices"], data["edges_vertices"], data["edges_assignment"]
    )
    assert np.allclose(recomputed, np.sort(np.radians(written[folds])), atol=1e-7)
    again = read_pattern(fold)  # kfea's reader: the triangles are the panels
    assert len(again.panels) == len(data["faces_vertices"])
    assert sum(h.assignment in ("M", "V") for h in again.hinges) == len(names)


def test_issue_command_line_on_a_generated_fold_file(generated, capsys):
    """The same sheet from its FOLD file (N5B8, Ogden bars, analytic hinges): a single fold of
    the analytic law ``K = E t³ W / (12 (1 − ν²) L*)`` with ``L* = 2 W`` (all folds 10 mm) is
    held at ``ρ₀ = 90°`` by the actuator moment ``K ρ₀`` on every fold (the rest-angle shift)."""
    argv = [generated / "miura.fold", "--to", "90deg", "--steps", "6", "--thickness", "0.2 mm"]
    argv += ["--triangulation", "N5B8", "--bar-law", "ogden", *ANALYTIC]
    code, doc, err = kfea(argv, capsys)
    assert code == 0 and doc["completed"], err
    assert doc["model"]["panels"] == 4 and doc["model"]["bend_elements"] == 16  # 4 per quad
    W = 10e-3
    K = E * T**3 * W / (12 * (1 - NU**2) * 2 * W)
    for name, m in doc["actuation_moment_N_m"].items():
        assert abs(m) == pytest.approx(K * math.pi / 2, rel=1e-9), name
        assert doc["actuation_moment_per_length_N"][name] == pytest.approx(m / W, rel=1e-9)
    # the folding energy of the linear law at the reached angles: Σ ½ K (ρ − ρ₀)²
    rho, rest = doc["fold_angle_rad"], doc["rest_fold_angle_rad"]
    folding = sum(0.5 * K * (rho[n] - rest[n]) ** 2 for n in rho)
    assert folding > 1e-7 and doc["energy_J"]["folding_J"] == pytest.approx(folding, rel=1e-9)


def test_sequence_file_folds_one_fold_after_the_other(tmp_path, capsys):
    """``--sequence FILE`` on a FOLD strip: H1 to 60° (3 steps), then H2 to 60° (2 steps)."""
    strip = strip_fold(tmp_path / "strip.fold")
    seq = tmp_path / "seq.json"
    seq.write_text(
        json.dumps(
            {"stages": [{"hinges": {"H1": "60 deg"}, "steps": 3}, {"hinges": {"H2": "60 deg"}}]}
        )
    )
    argv = [strip, "--sequence", seq, "--steps", "2", "--thickness", "0.2 mm", *ANALYTIC]
    code, doc, err = kfea(argv, capsys)
    assert code == 0 and doc["completed"] and doc["frames"] == 6, err
    mid, end = doc["path"][3]["fold_angle_rad"], doc["path"][-1]["fold_angle_rad"]
    assert mid["H1"] == pytest.approx(math.pi / 3, abs=1e-6) and abs(mid["H2"]) < 1e-6
    assert doc["rest_fold_angle_rad"] == pytest.approx({"H1": math.pi / 3, "H2": math.pi / 3})
    assert end["H1"] == pytest.approx(math.pi / 3, abs=1e-6)
    assert end["H2"] == pytest.approx(math.pi / 3, abs=1e-6)
    assert [p["stage"] for p in doc["path"]] == [0, 1, 1, 1, 2, 2]


def test_penetration_stops_at_the_last_valid_frame_and_exits_1(tmp_path, capsys):
    """Both end squares of the strip fold up by 170°: they touch above the middle one at 120°
    (isosceles-trapezoid closure), so the run stops at the last frame before (115°, step 23 of
    34), says why in the JSON and on stderr, and exits 1 (the fold did not reach its target)."""
    strip = strip_fold(tmp_path / "strip.fold")
    argv = [strip, "--to", "170deg", "--steps", "34", "--thickness", "0.2 mm", *ANALYTIC]
    argv += ["--fold-out", tmp_path / "s.fold"]
    code, doc, err = kfea(argv, capsys)
    assert code == 1
    assert not doc["completed"] and doc["stop_kind"] == "penetration"
    assert "P1" in doc["stop_reason"] and "P3" in doc["stop_reason"]
    assert "stopped at the last valid frame" in err and doc["stop_reason"] in err
    last = math.degrees(doc["fold_angle_rad"]["H1"])
    assert 115 - 1e-6 < last <= 120 + 1e-6
    assert math.degrees(doc["rest_fold_angle_rad"]["H1"]) == pytest.approx(last, abs=1e-6)
    written = json.loads((tmp_path / "s.fold").read_text())
    assert len(written["file_frames"]) == doc["frames"]  # the valid frames only


@pytest.mark.parametrize(
    ("case", "needle"),
    [
        ("unknown", "edge 9 has unknown assignment 'X'"),
        ("non-manifold", "face 3 is non-manifold"),
        ("no folds", "no fold lines"),
        ("missing hinge", "stage 1: names fold hinge 'NOPE'"),
    ],
)
def test_bad_input_is_one_line_naming_the_element_exit_2(case, needle, tmp_path, capsys):
    """Bad files of the issue's list: one ``kfea fold: error:`` line naming the file and the
    element, exit 2, nothing on stdout."""
    argv = ["--to", "90deg", "--thickness", "0.2 mm", *ANALYTIC]
    if case == "unknown":
        src = strip_fold(tmp_path / "bad.fold", letters=("V", "X"))
    elif case == "non-manifold":
        src = strip_fold(tmp_path / "bad.fold", faces_extra=([1, 6, 0],))
    elif case == "no folds":  # a generated rotating-squares sheet: bridges only
        src = tmp_path / "rs.kfea.json"
        assert (
            main(
                ["pattern", "generate", "rotating_squares", "--n", "2", "--m", "2", "-o", str(src)]
            )
            == 0
        )
        capsys.readouterr()
    else:
        src = strip_fold(tmp_path / "strip.fold")
        seq = tmp_path / "seq.json"
        seq.write_text(json.dumps({"stages": [{"hinges": {"NOPE": "30 deg"}}]}))
        argv = ["--sequence", seq, *argv[2:]]
    code = main(["fold", *map(str, [src, *argv])])
    cap = capsys.readouterr()
    lines = [ln for ln in cap.err.splitlines() if ln.startswith("kfea fold: error:")]
    assert code == 2 and cap.out == "" and len(lines) == 1
    named = "seq.json" if case == "missing hinge" else src.stem if case == "no folds" else src.name
    assert needle in lines[0] and named in lines[0]
    assert "Traceback" not in cap.err


def test_animation_and_option_errors_come_before_the_solve(tmp_path, capsys):
    """``--animate`` takes .gif (and .mp4 where ffmpeg is installed); another extension, or an
    MP4 without ffmpeg, is exit 2 before any solving (it used to be a Pillow traceback after
    the whole fold). ``--to`` together with ``--sequence`` is ambiguous: exit 2."""
    from matplotlib.animation import writers

    strip = strip_fold(tmp_path / "strip.fold")
    argv = [strip, "--to", "60deg", "--steps", "2", "--thickness", "0.2 mm", *ANALYTIC]
    code, _, err = kfea([*argv, "--animate", tmp_path / "out.avi"], capsys)
    assert code == 2 and "out.avi: an animation is a .gif or .mp4 file" in err
    assert "[1/2]" not in err and not (tmp_path / "out.avi").exists()  # no step was solved
    code, doc, err = kfea([*argv, "--animate", tmp_path / "out.mp4"], capsys)
    if writers.is_available("ffmpeg"):
        assert code == 0 and (tmp_path / "out.mp4").stat().st_size > 0
    else:
        assert code == 2 and "needs ffmpeg" in err and doc is None
    seq = tmp_path / "seq.json"
    seq.write_text(json.dumps({"stages": [{"hinges": {"H1": "30 deg"}}]}))
    code, _, err = kfea([*argv, "--sequence", seq], capsys)
    assert code == 2 and "not both" in err
    code, _, err = kfea([strip, *argv[3:]], capsys)  # neither: the FOLD file has no angles
    assert code == 2 and "strip.fold: no fold hinge has a target angle" in err
    assert "give --to ANGLE or --sequence FILE" in err


def test_a_fold_that_locks_stops_at_the_last_valid_frame_and_exits_1(generated, tmp_path, capsys):
    """A fold sequence drives only the zigzag folds Z0_1, Z1_1 of the generated 2 × 2 Miura
    sheet to −170°, with --hinge-table giving them 10⁴ times the stiffness of the straight
    folds. The straight folds follow the rigid Miura kinematics (Schenk & Guest:
    ρ_s = 2 atan(cos γ tan(ρ_z / 2)), γ = 60°) into their default angle limit θ₁ = 45°
    (ρ = 135°): the run stops there, 'locked', names the fold and exits 1."""
    stiff = {"angle_rad": [0, 1, 2, 3], "stiffness_N_m_per_rad": [1e-3] * 4, "width_m": 0.01}
    soft = {**stiff, "stiffness_N_m_per_rad": [1e-7] * 4}
    tables = tmp_path / "tables.json"
    tables.write_text(json.dumps({"Z0_1": stiff, "Z1_1": stiff, "default": soft}))
    seq = tmp_path / "zigzag.json"
    seq.write_text(
        json.dumps({"stages": [{"hinges": {"Z0_1": "-170 deg", "Z1_1": "-170 deg"}, "steps": 34}]})
    )
    argv = [generated / "miura.kfea.json", "--sequence", seq, "--hinges", "library"]
    argv += ["--hinge-table", tables, "--modulus", "3 GPa", "--json"]
    code, doc, err = kfea(argv, capsys)
    assert code == 1 and doc["stop_kind"] == "locked" and not doc["completed"]
    assert "angle limit" in doc["stop_reason"] and "fold hinge S1_" in doc["stop_reason"]
    assert doc["stop_reason"] in err
    rho = doc["fold_angle_rad"]
    assert max(abs(rho["S1_0"]), abs(rho["S1_1"])) <= math.radians(135)
    assert abs(rho["Z0_1"]) > math.radians(150)  # well into the fold when it locked
    straight = 2 * math.atan(math.cos(math.radians(60)) * math.tan(abs(rho["Z0_1"]) / 2))
    assert abs(rho["S1_0"]) == pytest.approx(straight, abs=math.radians(0.5))


def test_fold_angles_of_a_fold_file_are_its_targets(tmp_path, capsys):
    """edges_foldAngle of the FOLD file (degrees, + valley) are the targets: V 60°, M −45°
    reached on the rigid strip without --to; with --to they are kept, and stderr says so."""
    data = json.loads(strip_fold(tmp_path / "a.fold", letters=("V", "M")).read_text())
    data["edges_foldAngle"] = [0] * 8 + [60, -45]
    path = tmp_path / "a.fold"
    path.write_text(json.dumps(data))
    for extra in ([], ["--to", "90deg"]):
        argv = [path, *extra, "--steps", "4", "--thickness", "0.2 mm", *ANALYTIC]
        code, doc, err = kfea(argv, capsys)
        assert code == 0 and doc["completed"]
        got = {k: math.degrees(v) for k, v in doc["fold_angle_rad"].items()}
        assert got == pytest.approx({"H1": 60.0, "H2": -45.0}, abs=1e-6)
        assert ("keep the pattern's own fold angle" in err) == bool(extra)


@pytest.mark.parametrize(("width", "material"), [("5 mm", "kapton_hn"), ("15 mm", "mylar_pet")])
def test_library_hinge_law_per_fold_geometry_and_material(width, material, tmp_path, capsys):
    """A generated single valley fold (two rigid panels) held at 60° by the actuator: the
    moment is the shipped hinge library's M(60°) for that fold's length and material with a
    1 mm gap and 0.1 mm sheet (kfea.rules.query_hinge; the fold sits at its rest angle)."""
    from kfea.fold.hinges import TableHinge
    from kfea.rules import query_hinge, read_hinges

    src = tmp_path / "single.kfea.json"
    gen = ["pattern", "generate", "single_fold", "--width", width, "--length", "10 mm"]
    gen += ["--assignment", "V", "--thickness", "0.1 mm", "--material", material, "-o", src]
    assert main([str(a) for a in gen]) == 0
    capsys.readouterr()
    argv = [src, "--to", "60deg", "--steps", "3", "--hinges", "library", "--length-scale", "1 mm"]
    code, doc, err = kfea([*argv, "--json"], capsys)
    assert code == 0 and doc["completed"], err
    (name,) = doc["fold_angle_rad"]
    assert doc["fold_angle_rad"][name] == pytest.approx(math.pi / 3, abs=1e-9)
    w = float(width.split()[0]) * 1e-3
    found = query_hinge(read_hinges()[0], width=w, length=1e-3, thickness=1e-4, material=material)
    _, m, _ = TableHinge.from_json(found["table"]).response(np.array([math.pi / 3]), np.ones(1))
    assert doc["actuation_moment_N_m"][name] == pytest.approx(m[0], rel=1e-6)
