"""The immutable pattern model (kfea.pattern.model)."""

import json
import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kfea.errors import PatternError
from kfea.pattern import Bond, Cut, Hinge, Panel, Pattern, signed_area
from kfea.pattern.points import ccw_polygon

SQ = [[0, 0], [1, 0], [1, 1], [0, 1]]


def two_panels(**kw):
    a = Panel("A", SQ)
    b = Panel("B", [[1, 0], [2, 0], [2, 1], [1, 1]])
    h = Hinge("H", ("A", "B"), "fold", [[1, 0], [1, 1]], "V")
    return Pattern(panels=(a, b), hinges=(h,), **kw)


def test_polygons_are_stored_ccw_without_closing_point():
    p = Panel("A", [[0, 0], [0, 1], [1, 1], [1, 0], [0, 0]])
    assert p.polygon.shape == (4, 2)
    assert signed_area(p.polygon) == pytest.approx(1.0)
    assert not p.polygon.flags.writeable


def test_centroid_and_area():
    p = Panel("T", [[0, 0], [3, 0], [0, 3]])
    assert p.area == pytest.approx(4.5)
    np.testing.assert_allclose(p.centroid, [1.0, 1.0])


def test_round_trip_through_json_keeps_everything():
    bridge = Hinge(
        "HB",
        ("A", "B"),
        "bridge",
        [[1, 0.4], [1, 0.6]],
        region=[[0.9, 0.4], [1.1, 0.4], [1.1, 0.6], [0.9, 0.6]],
        width=0.2,
        length=0.2,
        material="ecoflex_00_30",
        thickness=1e-3,
    )
    pat = Pattern(
        panels=(
            Panel("A", SQ),
            Panel("B", [[1.1, 0], [2, 0], [2, 1], [1.1, 1]], material="bristol_board"),
        ),
        hinges=(bridge,),
        cuts=(Cut("C", [[0.2, 0.5], [0.8, 0.5]], kind="slit"),),
        bonds=(Bond("B1", [[0, 0], [2, 0], [2, 0.1], [0, 0.1]], "silicone_rubber_paper", 2e-4),),
        units="mm",
        name="demo",
        thickness=3e-4,
        metadata={"generator": "test"},
    )
    back = Pattern.from_dict(json.loads(json.dumps(pat.to_dict())))
    assert back.to_dict() == pat.to_dict()
    assert back.hinges[0].wl_ratio == pytest.approx(1.0)


@pytest.mark.parametrize(
    "build",
    [
        lambda: Panel("A", [[0, 0], [1, 0]]),
        lambda: Panel("A", [[0, 0], [1, float("nan")], [1, 1]]),
        lambda: Panel("A", [[0, 0, 0], [1, 0, 0], [1, 1, 0]]),
        lambda: Hinge("H", ("A", "A"), "fold", [[0, 0], [1, 0]]),
        lambda: Hinge("H", ("A", "B"), "fold", [[0, 0], [0, 0]]),
        lambda: Hinge("H", ("A", "B"), "fold", [[0, 0], [1, 0]], assignment="X"),
        lambda: Hinge("H", ("A", "B"), "bridge", [[0, 0], [1, 0]]),
        lambda: Hinge("H", ("A", "B"), "hinge", [[0, 0], [1, 0]]),
    ],
)
def test_malformed_elements_raise_pattern_error(build):
    with pytest.raises(PatternError):
        build()


def test_hinge_to_unknown_panel_is_named():
    with pytest.raises(PatternError, match="hinge H"):
        Pattern(
            panels=(Panel("A", SQ),), hinges=(Hinge("H", ("A", "Z"), "fold", [[1, 0], [1, 1]]),)
        )


def test_duplicate_ids_are_rejected():
    with pytest.raises(PatternError, match="duplicate panel id"):
        Pattern(panels=(Panel("A", SQ), Panel("A", SQ)))


def test_transformed_scales_geometry_and_summary():
    pat = two_panels()
    big = pat.transformed(2 * np.eye(2), (1.0, 0.0))
    assert big.summary()["panel_area_m2"] == pytest.approx(4 * pat.summary()["panel_area_m2"])
    assert big.bounds() == pytest.approx((1.0, 0.0, 5.0, 2.0))
    assert big.hinges[0].axis_length == pytest.approx(2.0)


def test_from_dict_rejects_foreign_json():
    with pytest.raises(PatternError, match="not a kfea pattern"):
        Pattern.from_dict({"vertices_coords": []})
    with pytest.raises(PatternError, match="malformed"):
        Pattern.from_dict({"format": "kfea-pattern", "panels": [{"polygon": SQ}]})


_COORD = st.one_of(
    st.floats(-1e3, 1e3, allow_nan=False),
    st.sampled_from([0.0, 1e-9, -1e-9, 1e-300, 1e300, float("nan"), float("inf")]),
)


@st.composite
def _polygon_values(draw):
    """Corner lists as readers pass them: short, closed (exactly or within ``np.allclose``),
    collinear or clockwise, with the odd bad coordinate, wrong width or non-number."""
    pts = draw(st.lists(st.tuples(_COORD, _COORD), min_size=0, max_size=6))
    if pts and draw(st.booleans()):  # a repeated closing point, maybe off by rounding
        x, y = pts[0]
        pts.append((x * (1 + draw(st.sampled_from([0.0, 1e-7, 1e-4]))), y))
    if len(pts) >= 2 and draw(st.booleans()):  # collinear: zero area, the sign is rounding
        (x0, y0), (x1, y1) = pts[0], pts[1]
        pts = [(x0 + t * (x1 - x0), y0 + t * (y1 - y0)) for t in (0.0, 1.0, 0.3, 2.5)]
    bad = draw(st.sampled_from([None, None, None, "width", "text"]))
    if bad == "width" and pts:
        pts[0] = (*pts[0], 0.0)
    if bad == "text" and pts:
        pts[-1] = ("x", pts[-1][1])
    return pts


@settings(max_examples=400, deadline=None)
@given(_polygon_values())
def test_panel_polygon_check_is_ccw_polygon_bit_for_bit(value):
    """Panel's plain-Python check (kfea.pattern.model._ccw_polygon) against the numpy
    ccw_polygon it replaces: the same read-only corners to the bit, or the same PatternError."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # overflow in the 1e300 products, as numpy's
        try:
            expected = ccw_polygon(value, "panel X")
        except PatternError as exc:
            with pytest.raises(PatternError) as got:
                Panel("X", value)
            assert str(got.value) == str(exc)
            return
        polygon = Panel("X", value).polygon
    assert polygon.shape == expected.shape and polygon.dtype == expected.dtype
    assert np.array_equal(polygon, expected) and not polygon.flags.writeable


@pytest.mark.parametrize("length", [0.0, 5e-16, 1e-15, 1.0000000000000002e-15, 2e-15, 1e-3])
def test_zero_length_hinge_axis_is_decided_by_the_norm(length):
    """A hinge axis is refused exactly when ``|line[1] − line[0]| ≤ 1e-15`` (numpy's norm)."""
    line = np.array([[0.3, 0.0], [0.3 + length, 0.0]])
    if float(np.linalg.norm(line[1] - line[0])) <= 1e-15:
        with pytest.raises(PatternError, match="zero length"):
            Hinge("H", ("A", "B"), "fold", line)
    else:
        assert Hinge("H", ("A", "B"), "fold", line).axis_length > 1e-15


@pytest.mark.parametrize("corner", [[10**400, 0], [float("nan"), 0], ["a", 0]])
def test_corners_that_are_not_finite_numbers_are_a_pattern_error(corner):
    """An integer too large for a float (an OverflowError in numpy), NaN or text: one
    PatternError naming the panel, not a raw traceback."""
    from kfea.errors import PatternError

    with pytest.raises(PatternError, match="panel X"):
        Panel("X", [[0, 0], corner, [0, 1]])
