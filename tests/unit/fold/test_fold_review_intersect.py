"""Non-finite coordinates in the self-intersection check (kfea.fold.intersect): a clear
InputError naming the triangle, not scipy's k-d tree error ('data must be finite') — from a
fresh check and from one whose kept candidate list an affine bound would have decided."""

import math

import numpy as np
import pytest

from kfea.errors import InputError
from kfea.fold import from_pattern
from kfea.fold.intersect import IntersectionCheck, intersecting_pairs
from kfea.pattern.generators.miura import miura_ori


def _sheet():
    model = from_pattern(miura_ori(3, 3, a=1.0, b=1.0, gamma=math.radians(60)))
    return model.nodes.copy(), model.triangles


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_corner_is_an_input_error_naming_the_triangle(bad):
    x, tri = _sheet()
    node = int(tri[4, 1])
    x[node, 2] = bad
    first = int(np.flatnonzero((tri == node).any(axis=1))[0])
    with pytest.raises(InputError, match=f"triangle {first} has NaN or infinite"):
        intersecting_pairs(x, tri)
    check = IntersectionCheck(tri)
    assert check.drift(x) is None  # nothing built yet
    assert len(check(_sheet()[0])) == 0 and check.rebuilds == 1
    assert check.drift(x) == (0.0, np.inf)  # no affine bound: a rebuild, which reports
    with pytest.raises(InputError, match=f"triangle {first} has NaN or infinite"):
        check(x)


def test_finite_sheet_still_checks_after_the_error():
    """The error leaves the kept list usable: the next finite state is checked as before."""
    x0, tri = _sheet()
    check = IntersectionCheck(tri)
    check(x0)
    x = x0.copy()
    x[0] = np.nan
    with pytest.raises(InputError):
        check(x)
    assert check(x0 + np.array([0.1, 0.0, 0.0])).tolist() == []
    assert check.rebuilds == 1  # a translation of the state it was built at: the list kept
