"""Scene and downward ray casts for landing detection (thesis 3.6.3)."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import jumplab as jl
from jumplab.scene import Box, Scene

coord = st.floats(-5, 5)


@given(x=coord, y=st.floats(0, 10), z=coord)
def test_flat_ground_is_hit_straight_below(x, y, z):
    hits = Scene.flat().raycast_down([x, y, z])
    assert hits.hit and hits.surface == -1
    np.testing.assert_allclose(hits.point, [x, 0, z])
    assert hits.distance == pytest.approx(y)


def test_box_top_is_the_first_hit_and_highest_wins():
    low = Box.on_ground(0, 1.0, 0.5)
    high = Box((0, 0.75, 1.0), (0.4, 0.5, 0.4))  # top at 1.0, over part of the low box
    scene = Scene((low, high))
    o = np.array([[0, 2, 1.0], [0.3, 2, 1.0], [0, 2, 3.0], [0, 0.3, 1.0]])
    h = scene.raycast_down(o)
    np.testing.assert_allclose(h.point[:, 1], [1.0, 0.5, 0.0, 0.3])
    assert h.surface.tolist() == [1, 0, -1, 0]
    assert h.distance[3] == 0  # started inside the low box: already in contact


def test_length_limits_the_ray_and_below_ground_misses():
    h = Scene.flat().raycast_down([[0, 1.0, 0], [0, -0.1, 0]], length=0.5)
    assert h.hit.tolist() == [False, False]
    assert np.isnan(h.point).all() and np.isinf(h.distance).all()


def test_contains_and_vectorized_shapes():
    scene = Scene((Box.on_ground(0, 1, 0.5),))
    pts = np.array([[[0, 0.25, 1.0], [0, 0.75, 1.0]], [[0, -0.1, 5.0], [2, 0.1, 1.0]]])
    assert scene.contains(pts).tolist() == [[True, False], [True, False]]
    assert scene.raycast_down(pts).point.shape == (2, 2, 3)


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: Box((0, 0, 0), (1, -1, 1)), "size"),
        (lambda: Box((0, 0, 0), (1, 0, 1)), "size"),
        (lambda: Box((0, np.nan, 0), (1, 1, 1)), "center"),
        (lambda: Scene(boxes=("box",)), "boxes"),
        (lambda: Scene(ground_height=np.inf), "ground_height"),
        (lambda: Scene.flat().raycast_down([0, 1, 0], length=-1), "length"),
    ],
)
def test_bad_input(call, name):
    with pytest.raises(jl.JumpError) as info:
        call()
    assert str(info.value).startswith(name)
