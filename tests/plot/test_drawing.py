"""nflag.plot.drawing: the drawn geometry is the engine's, and drawings are deterministic."""

from __future__ import annotations

import io
import math

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

from nflag.model.frames import polygon_angles, polygon_frames
from nflag.plot import drawing as dr
from nflag.validation import ParameterError


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


@pytest.mark.parametrize(
    "view, expected",
    [(dr.TOP, (0, 1)), (dr.SIDE, (0, 2)), (dr.FRONT, (1, 2))],
)
def test_named_views_project_onto_coordinate_planes(view, expected):
    p = np.array([[0.3, -1.2, 2.5], [1.0, 2.0, 3.0]])
    np.testing.assert_allclose(view.project(p), p[:, list(expected)], atol=1e-15)


@pytest.mark.parametrize("view", [dr.TOP, dr.SIDE, dr.FRONT, dr.OBLIQUE, dr.View(-40.0, 123.0)])
def test_screen_is_right_handed_and_orthonormal(view):
    M = np.stack([view.right, view.up, view.camera])
    np.testing.assert_allclose(M @ M.T, np.eye(3), atol=1e-14)
    np.testing.assert_allclose(np.cross(view.right, view.up), view.camera, atol=1e-14)


def test_drawn_angles_are_the_papers_angles():
    """eq:90a0 at first order: e^(i) = e_r + theta_i e_Theta + phi_i e_z."""
    N, eps = 5, 1e-6
    rng_theta = np.linspace(-1.0, 1.0, N) * eps
    rng_phi = np.linspace(0.5, -0.7, N) * eps
    g = dr.polygon_geometry(N, rng_theta, rng_phi)
    Th = polygon_angles(N)
    e_r = np.stack([np.cos(Th), np.sin(Th), 0 * Th], 1)
    e_Th = np.stack([-np.sin(Th), np.cos(Th), 0 * Th], 1)
    e_z = np.array([0.0, 0.0, 1.0])
    first_order = e_r + rng_theta[:, None] * e_Th + rng_phi[:, None] * e_z
    np.testing.assert_allclose(g.axes, first_order, atol=1e-11)
    np.testing.assert_allclose(g.rest_axes, polygon_frames(N)[:, :, 2], atol=1e-15)
    np.testing.assert_allclose(np.linalg.norm(g.attachments, axis=1), 1.0)


def test_flagellum_points():
    g = dr.polygon_geometry(3, 0.2, -0.1)
    rod = dr.flagellum_points(g.attachments[1], g.frames[1], 2.0, n=11)
    np.testing.assert_allclose(rod[-1], g.attachments[1] + 2.0 * g.axes[1], atol=1e-14)
    for hand in (-1, 1):
        h = dr.flagellum_points(g.attachments[1], g.frames[1], 2.0, shape="helix",
                                helix_radius=0.3, pitch=0.5, handedness=hand, n=400)
        rel = h - g.attachments[1]
        axial = rel @ g.axes[1]
        radial = rel - axial[:, None] * g.axes[1]
        assert axial.min() == pytest.approx(0.0, abs=1e-14)
        assert axial.max() == pytest.approx(2.0)
        assert np.linalg.norm(radial, axis=1).max() == pytest.approx(0.3, rel=1e-12)
        # Winding sense about the axis: right-handed turns advance along +axis for hand = +1.
        x, y = radial @ g.frames[1][:, 0], radial @ g.frames[1][:, 1]
        turn = np.unwrap(np.arctan2(y, x)[200:])
        assert np.sign(turn[-1] - turn[0]) == hand
    with pytest.raises(ParameterError, match="shape"):
        dr.flagellum_points(g.attachments[0], g.frames[0], 1.0, shape="spring")  # type: ignore[arg-type]


def test_hidden_points_are_behind_the_sphere():
    pts = np.array([[0, 0, -2.0], [0, 0, 2.0], [2.0, 0, -2.0],
                    [0.5, 0, -0.9], [0.5, 0, 0.9], [0.5, 0, 0.3]])  # the last is inside the body
    np.testing.assert_array_equal(dr._hidden(pts, dr.TOP), [True, False, False, True, False, True])


def test_mode_angles():
    q = np.array([1, -2, 0.5, 0, 0, 0, 4, 0]) * np.exp(0.7j)
    theta, phi = dr.mode_angles(q, 4, amplitude=0.3)
    np.testing.assert_allclose(np.r_[theta, phi], np.array([1, -2, 0.5, 0, 0, 0, 4, 0]) * 0.3 / 4)
    with pytest.raises(ParameterError, match="2N"):
        dr.mode_angles(np.ones(5), 2)


def _signed_area(xy):
    x, y = xy[:, 0], xy[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def test_rotation_arrow_turns_right_handed():
    """Seen from above, a rotation about +z turns counter-clockwise, about -z clockwise."""
    for sign in (1.0, -1.0):
        _, ax = plt.subplots()
        dr.draw_rotation(ax, np.zeros(3), [0, 0, sign * 2.0], dr.TOP, axis_line=False)
        ring = ax.lines[0].get_xydata()
        assert np.sign(_signed_area(ring)) == sign


def test_angle_arc_joins_the_two_directions():
    _, ax = plt.subplots()
    u, v = np.array([1.0, 0, 0]), np.array([0.0, 1.0, 1.0])
    dr.angle_arc(ax, np.zeros(3), u, v, dr.FRONT, radius=0.5, arrow=False)
    arc = ax.lines[-1].get_xydata()
    np.testing.assert_allclose(arc[0], dr.FRONT.project(0.5 * u), atol=1e-14)
    np.testing.assert_allclose(arc[-1], dr.FRONT.project(0.5 * v / np.linalg.norm(v)), atol=1e-14)


@pytest.mark.parametrize(("start", "end", "message"), [
    ([0, 0, 0], [0, 1, 0], "start must be a finite nonzero 3-vector"),
    ([1, 0, 0], [0, np.nan, 0], "end must be"),
    ([1, 0], [0, 1], "start must be"),
])
def test_angle_arc_refuses_a_direction_that_is_none(start, end, message):
    """A zero or non-finite direction is a clear error, not a line of NaN points."""
    _, ax = plt.subplots()
    with pytest.raises(ParameterError, match=message):
        dr.angle_arc(ax, np.zeros(3), start, end, dr.FRONT)
    assert not ax.lines
    dr.angle_arc(ax, np.zeros(3), [1, 0, 0], [3, 0, 0], dr.FRONT)  # parallel: nothing drawn
    assert not ax.lines


def test_a_half_turn_runs_counter_clockwise_whatever_the_round_off():
    """Theta = pi of a polygon (cos, sin rounded: the rest axis is (-1, +-1e-16, 0)) and an
    exactly opposite pair all draw the same semicircle, through +y, without a warning;
    annotate_polygon marks the angle of N = 2's second flagellum with it."""
    arcs = []
    for end in ([-1.0, 1.2e-16, 0.0], [-1.0, -1.2e-16, 0.0], [-2.0, 0.0, 0.0]):
        _, ax = plt.subplots()
        dr.angle_arc(ax, np.zeros(3), [1, 0, 0], end, dr.TOP, radius=1.0, arrow=False)
        arcs.append(ax.lines[-1].get_xydata())
    for arc in arcs:
        np.testing.assert_allclose(arc, arcs[0], atol=1e-12)
    assert np.all(np.isfinite(arcs[0])) and arcs[0][30, 1] > 0.99
    _, ax = plt.subplots()
    dr.annotate_polygon(ax, dr.polygon_geometry(2), dr.TOP)  # which=[1]: Theta = pi


def test_draw_mode_shows_the_motion_it_is_given():
    """A mirror-symmetric tilt out of the plane with U along z (the U_z translation mode of
    Section 3) is drawn tilted and with a translation arrow but no rotation; a pure
    rotation pattern gets no translation arrow; the sign convention flips both together."""
    _, ax = plt.subplots()
    q = np.array([0.0, 0.0, -1.0, -1.0])  # phi_+ < 0 ...
    d = dr.draw_mode(ax, 2, q, [0, 0, -3.0], [0, 0, 0], view=dr.SIDE)  # ... with U_z < 0
    assert np.all(d.phi > 0) and d.U[2] > 0  # oriented: U_z > 0, flagella tilted up
    assert d.lengths[0] > 0 and d.lengths[1] == 0
    assert np.all(d.geometry.axes[:, 2] > 0)
    _, ax = plt.subplots()
    d = dr.draw_mode(ax, 2, [1.0, 1.0, 0, 0], [1e-15, 0, 0], [0, 0, 2.0], view=dr.TOP)
    assert d.lengths[0] == 0 and d.lengths[1] > 0


def test_motion_lengths_share_one_scale():
    U, O = np.array([0.0, 3.0, 0.0]), np.array([0.0, 1.0, 0.0])
    assert dr._motion_lengths(U, O, "shared", 2.0, 0.1, 1e-6) == pytest.approx((2.0, 2.0 / 3.0))
    assert dr._motion_lengths(U, O, "shared", 2.0, 0.5, 1e-6) == pytest.approx((2.0, 1.0))
    assert dr._motion_lengths(U, O, "separate", 2.0, 0.5, 1e-6) == pytest.approx((2.0, 2.0))
    assert dr._motion_lengths(U, 1e-9 * O, "shared", 2.0, 0.5, 1e-6) == (2.0, 0.0)


def _svg(draw):
    fig, ax = plt.subplots(figsize=(3, 3))
    draw(ax)
    dr.finish(ax)
    buf = io.BytesIO()
    with matplotlib.rc_context({"svg.hashsalt": "nflag"}):
        fig.savefig(buf, format="svg", metadata={"Date": None})
    plt.close(fig)
    return buf.getvalue()


def test_drawings_are_deterministic():
    def draw(ax):
        g = dr.draw_cell(ax, 6, 0.1, -0.2, view=dr.OBLIQUE, shape="helix", rest=True)
        dr.annotate_polygon(ax, g, dr.OBLIQUE, which=[1, 2])
        dr.draw_motion(ax, [0.2, 0, 1.0], [0, 0.4, 0.3], dr.OBLIQUE)
        dr.draw_triad(ax, [-2.5, -2.5, 0], np.eye(3), dr.OBLIQUE)
        dr.angle_arc(ax, np.zeros(3), [1, 0, 0], [0, 1, 0], dr.OBLIQUE, text=r"$\Theta$")

    assert _svg(draw) == _svg(draw)


def test_finish_includes_every_drawn_point():
    _, ax = plt.subplots()
    dr.draw_cell(ax, 2, view=dr.TOP, length=3.0, arrows=False)
    dr.finish(ax, margin=0.0)
    x0, x1 = ax.get_xlim()
    assert x0 <= -4.0 + 1e-9 and x1 >= 4.0 - 1e-9
    assert math.isclose(abs(ax.get_aspect()), 1.0) or ax.get_aspect() == "equal"
