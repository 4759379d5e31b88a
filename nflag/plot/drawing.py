r"""Schematic drawings of the model cell and of its eigenmodes (matplotlib only).

The drawings are orthographic projections of the three-dimensional model of Section 2
onto an ordinary 2-D :class:`matplotlib.axes.Axes` (equal aspect, no axes frame).  They
use the engine's own geometry -- the attachment points and flagellum frames of
:mod:`nflag.model.frames` -- so a drawn flagellum *is* the flagellum of the computation: its
axis is the third column of :func:`nflag.model.frames.polygon_frames` at the drawn angles.
Everything is deterministic (no random jitter); hidden lines are found exactly (a point
is hidden when the opaque unit sphere lies between it and the viewer), not by z-order.

Conventions
-----------
Body frame as in the paper: the flagella lie in the :math:`x`-:math:`y` plane at
:math:`\Theta_i = 2\pi(i-1)/N`; :math:`\theta_i` turns flagellum :math:`i` in that plane
(about :math:`e_x^{(i)} = e_z`), :math:`\phi_i` tilts it out of the plane (about its own
:math:`e_y^{(i)}`), so that at first order its axis is
:math:`e^{(i)} \simeq e_r(\Theta_i) + \theta_i e_\Theta + \phi_i e_z` (eq. (26) (label eq:90a0)).
An angle pattern is a vector ``q`` of length :math:`2N` ordered
:math:`(\theta_1..\theta_N, \phi_1..\phi_N)`, as in eq. (29) (label eq:90c) and
:func:`nflag.model.linear.jacobian`, so an eigenvector of the Jacobian can be drawn as it is.
Lengths are in cell radii (:math:`R = 1`).

API
---
Views (:class:`View`): ``View(elevation, azimuth)`` in degrees puts the camera in the
direction :math:`(\cos e\cos a, \cos e\sin a, \sin e)`; :meth:`View.project` maps
points ``(..., 3)`` to the screen ``(..., 2)`` and :meth:`View.depth` gives their distance
towards the viewer.  Ready-made: :data:`TOP` (looking down :math:`-z`: :math:`x` right,
:math:`y` up), :data:`SIDE` (looking along :math:`+y`: :math:`x` right, :math:`z` up),
:data:`FRONT` (looking along :math:`-x`: :math:`y` right, :math:`z` up) and
:data:`OBLIQUE`.

Geometry (no drawing):

* :func:`polygon_geometry` ``(N, theta, phi)`` -> :class:`CellGeometry` (attachments,
  frames, axes) of the regular polygon at the given angles;
* :func:`flagellum_points` -- the centreline of one flagellum (straight rod, or a helix
  about its axis) in body coordinates;
* :func:`mode_angles` -- an eigenvector ``q`` (complex allowed) scaled to a visible
  amplitude, split into ``(theta, phi)``;
* :func:`segment` -- a straight segment as many points (hidden parts are cut per point).

Primitives (all take ``ax`` and a :class:`View`, draw above the body, and return
nothing unless stated):

* :func:`draw_body` -- the unit sphere (shaded disc, front half of the equator);
* :func:`draw_curve` -- a 3-D polyline with its hidden part omitted or dotted;
* :func:`draw_vector` -- a 3-D arrow (shaft and a filled head in data coordinates,
  so that autoscaling sees it);
* :func:`draw_rotation` -- an angular velocity: its axis (dash-dot) and a curved arrow
  turning about it in the right-handed sense;
* :func:`draw_triad` -- a frame's three axes, labelled;
* :func:`angle_arc` -- the arc between two directions about a point, labelled (for
  :math:`\Theta_i`, :math:`\theta_i`, :math:`\phi_i`);
* :func:`label` -- text at a 3-D point.

Composites:

* :func:`draw_cell` ``(ax, N, theta=0, phi=0, view=..., shape="rod" | "helix", rest=...)``
  -- the body and its :math:`N` flagella (optionally the rest positions dashed); returns
  the :class:`CellGeometry` drawn, for further annotation;
* :func:`annotate_polygon` -- the :math:`\Theta_i` arcs and flagellum numbers;
* :func:`draw_motion` ``(ax, U, Omega, view)`` -- the body's translation (thick arrow
  from the centre) and rotation (:func:`draw_rotation`), scaled together;
* :func:`draw_mode` ``(ax, N, q, U, Omega, view=OBLIQUE)`` -- a mode: rest flagella
  dashed, displaced flagella solid (pattern ``q`` scaled by :func:`mode_angles`), and
  the rigid-body motion ``(U, Omega)`` it drives; returns a :class:`ModeDrawing`;
* :func:`figure` -- ``plt.subplots`` without a layout engine (drawings need none, and it
  would lay out every label again for each file written);
* :func:`finish` -- equal aspect, axes off, limits with a margin.

Typical use, with :mod:`nflag.model.modes`::

    fig, ax = figure()
    m = modes(linear_system(cell))[0]
    draw_mode(ax, cell.N, m.vector, m.U, m.Omega, view=OBLIQUE)
    finish(ax)
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from nflag._docs import shared_parameters
from nflag.model.frames import polygon_angles, polygon_frames
from nflag.validation import ParameterError, require_integer, require_positive

__all__ = [
    "FRONT",
    "OBLIQUE",
    "SIDE",
    "TOP",
    "CellGeometry",
    "ModeDrawing",
    "View",
    "angle_arc",
    "annotate_polygon",
    "draw_body",
    "draw_cell",
    "draw_curve",
    "draw_mode",
    "draw_motion",
    "draw_rotation",
    "draw_triad",
    "draw_vector",
    "figure",
    "finish",
    "flagellum_points",
    "label",
    "mode_angles",
    "polygon_geometry",
    "segment",
]

#: Colours (Okabe-Ito, as nflag.plot.figures.PALETTE) used by default.
_FLAGELLUM = "#0072B2"
_REST = "0.55"
_TRANSLATION = "#D55E00"
_ROTATION = "#009E73"
_BODY_FILL = "0.9"
_BODY_EDGE = "0.35"
# Layers: the body disc, then everything drawn on it.
_Z_BODY = 2.0
_Z_LINES = 3.0
_Z_MOTION = 5.0
_Z_TEXT = 6.0


# ---- views ----------------------------------------------------------------------------


@dataclass(frozen=True)
class View:
    r"""An orthographic camera.

    Parameters
    ----------
    elevation, azimuth : float
        Degrees.  The camera sits in the direction
        :math:`c = (\cos e\cos a, \cos e\sin a, \sin e)` from the origin and looks
        back at it; the screen's horizontal axis is :math:`r = (-\sin a, \cos a, 0)` and
        its vertical axis :math:`u = c\times r` (so :math:`r\times u = c`: a right-handed
        screen).
    """

    elevation: float
    azimuth: float

    @property
    def camera(self) -> np.ndarray:
        """Unit vector from the origin towards the viewer."""
        e, a = math.radians(self.elevation), math.radians(self.azimuth)
        c = np.array([math.cos(e) * math.cos(a), math.cos(e) * math.sin(a), math.sin(e)])
        # Round the exact views (TOP, SIDE, ...) to exact axes: cos(90 deg) is 6e-17.
        return np.where(np.abs(c) < 1e-12, 0.0, c)

    @property
    def right(self) -> np.ndarray:
        """Unit vector of the screen's horizontal axis."""
        a = math.radians(self.azimuth)
        r = np.array([-math.sin(a), math.cos(a), 0.0])
        return np.where(np.abs(r) < 1e-12, 0.0, r)

    @property
    def up(self) -> np.ndarray:
        """Unit vector of the screen's vertical axis."""
        return np.cross(self.camera, self.right)

    def project(self, points: Any) -> np.ndarray:
        r"""Screen coordinates ``(..., 2)`` of body-frame points ``(..., 3)``.

        Parameters
        ----------
        points : array_like, shape (..., 3)
            Points in the body frame (cell radii).

        Returns
        -------
        numpy.ndarray, shape (..., 2)
            :math:`(p\cdot r, p\cdot u)`, data coordinates of the drawing.
        """
        p = np.asarray(points, dtype=float)
        return np.stack([p @ self.right, p @ self.up], axis=-1)

    def depth(self, points: Any) -> np.ndarray:
        r"""Distance towards the viewer (larger is nearer) of points ``(..., 3)``.

        Parameters
        ----------
        points : array_like, shape (..., 3)
            Points in the body frame.

        Returns
        -------
        numpy.ndarray, shape (...)
            :math:`p\cdot c`, with :math:`c` the :attr:`camera` direction.
        """
        return np.asarray(points, dtype=float) @ self.camera


TOP = View(90.0, -90.0)
"""Looking down the :math:`z` axis: :math:`x` right, :math:`y` up (the plane of the flagella)."""
SIDE = View(0.0, -90.0)
"""Looking along :math:`+y`: :math:`x` to the right, :math:`z` up."""
FRONT = View(0.0, 0.0)
"""Looking along :math:`-x`: :math:`y` to the right, :math:`z` up."""
OBLIQUE = View(24.0, -58.0)
"""Slightly above the plane of the flagella, so that in-plane and normal motions both show."""


# ---- geometry -------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class CellGeometry:
    """Attachment points, frames and axes of N flagella (body frame, R = 1).

    ``frames[i]`` has columns :math:`e_x^{(i)}, e_y^{(i)}, e^{(i)}`; ``axes[i]`` is the
    third column; ``rest_axes[i]`` the axis at zero angles.  ``Theta`` are the polygon
    angles.
    """

    attachments: np.ndarray
    frames: np.ndarray
    Theta: np.ndarray
    theta: np.ndarray
    phi: np.ndarray

    @property
    def N(self) -> int:
        """Number of flagella."""
        return int(self.attachments.shape[0])

    @property
    def axes(self) -> np.ndarray:
        """Current flagellum axes :math:`e^{(i)}`, shape (N, 3)."""
        return self.frames[:, :, 2]

    @property
    def rest_axes(self) -> np.ndarray:
        r"""Axes at zero angles, :math:`(\cos\Theta_i, \sin\Theta_i, 0)`."""
        return polygon_frames(self.N)[:, :, 2]

    def tips(self, length: float) -> np.ndarray:
        """Ends of straight flagella of ``length``, shape (N, 3).

        Parameters
        ----------
        length : float
            Flagellum length, cell radii.

        Returns
        -------
        numpy.ndarray, shape (N, 3)
            :math:`x^{(i)} + L e^{(i)}`.
        """
        return self.attachments + length * self.axes


def _angles(N: int, value: Any, name: str) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    try:
        return np.broadcast_to(arr, (N,)).astype(float)
    except ValueError:
        raise ParameterError(
            f"{name} must be a scalar or {N} angles, got shape {arr.shape}"
        ) from None


def polygon_geometry(N: int, theta: Any = 0.0, phi: Any = 0.0) -> CellGeometry:
    r"""The regular-polygon cell of Section 2C at in-plane angles ``theta`` and out-of-plane
    angles ``phi`` (radians, scalars or N values).

    The frames are :func:`nflag.model.frames.polygon_frames` (finite angles, not the
    linearisation), the attachment points :math:`(\cos\Theta_i, \sin\Theta_i, 0)`.

    Parameters
    ----------
    N : int
        Number of flagella, :math:`N \ge 2`.
    theta : float or array_like of shape (N,), optional
        In-plane angles :math:`\theta_i`, radians (default 0).
    phi : float or array_like of shape (N,), optional
        Out-of-plane angles :math:`\phi_i`, radians (default 0).

    Returns
    -------
    CellGeometry
        Attachments, frames, :math:`\Theta_i` and the angles (body frame, :math:`R = 1`).

    Raises
    ------
    ParameterError
        If ``N < 2`` or an angle array does not broadcast to (N,).
    """
    N = require_integer("N", N, 2)
    theta, phi = _angles(N, theta, "theta"), _angles(N, phi, "phi")
    Theta = polygon_angles(N)
    x = np.stack([np.cos(Theta), np.sin(Theta), np.zeros(N)], axis=1)
    return CellGeometry(x, polygon_frames(N, theta, phi), Theta, theta, phi)


def flagellum_points(
    base: Any,
    frame: Any,
    length: float,
    *,
    shape: Literal["rod", "helix"] = "rod",
    helix_radius: float = 0.18,
    pitch: float = 0.8,
    handedness: int = -1,
    n: int = 160,
) -> np.ndarray:
    r"""Centreline of one flagellum in body coordinates, shape ``(n, 3)``.

    A rod runs from ``base`` along the frame's third column for ``length``.  A helix of
    axial extent ``length`` winds about that axis with ``helix_radius`` and ``pitch``
    (``handedness`` -1: left-handed, the normal *E. coli* form); its radius grows over
    the first quarter pitch so that it leaves the body on the axis.  Schematic sizes:
    the defaults are chosen to be legible, not to scale.

    Parameters
    ----------
    base : array_like, shape (3,)
        Attachment point (body frame, cell radii).
    frame : array_like, shape (3, 3)
        The flagellum's frame; its third column is the axis.
    length : float
        Axial length, cell radii (> 0).
    shape : {"rod", "helix"}, optional
        Draw each flagellum as a straight rod (default) or a helix about its axis
        (:func:`flagellum_points`).
    helix_radius : float, optional
        Helix radius, cell radii (default 0.18).
    pitch : float, optional
        Helix pitch, cell radii (> 0; default 0.8).
    handedness : {-1, 1}, optional
        -1 left-handed (default), +1 right-handed.
    n : int, optional
        Number of points (:math:`\ge 2`; default 160).

    Returns
    -------
    numpy.ndarray, shape (n, 3)
        The points, body frame.

    Raises
    ------
    ParameterError
        If a shape, size or ``handedness`` is invalid.
    """
    require_positive("length", length)
    base = np.asarray(base, dtype=float)
    frame = np.asarray(frame, dtype=float)
    if base.shape != (3,) or frame.shape != (3, 3):
        raise ParameterError("base must be a 3-vector and frame a 3x3 matrix")
    z = np.linspace(0.0, length, require_integer("n", n, 2))
    if shape == "rod":
        local = np.stack([0 * z, 0 * z, z], axis=1)
    elif shape == "helix":
        require_positive("pitch", pitch)
        if handedness not in (-1, 1):
            raise ParameterError(f"handedness must be -1 or +1, got {handedness!r}")
        a = helix_radius * np.clip(z / (0.25 * pitch), 0.0, 1.0)
        k = 2.0 * math.pi * handedness / pitch
        local = np.stack([a * np.cos(k * z), a * np.sin(k * z), z], axis=1)
    else:
        raise ParameterError(f"shape must be 'rod' or 'helix', got {shape!r}")
    return base + local @ frame.T


def mode_angles(
    q: Any, N: int, amplitude: float = math.radians(25.0)
) -> tuple[np.ndarray, np.ndarray]:
    r"""Split an angle pattern ``q = (theta_1..theta_N, phi_1..phi_N)`` scaled for drawing.

    A complex eigenvector is first rotated so that its largest entry is real (as
    :func:`nflag.model.modes.modes` does) and its real part is kept; the pattern is then
    scaled so that its largest angle is ``amplitude``.  A zero pattern stays zero.

    Parameters
    ----------
    q : array_like, shape (2N,)
        The pattern, ordered as eq. (29) (label eq:90c); real or complex.
    N : int
        Number of flagella, :math:`N \ge 2`.
    amplitude : float, optional
        Largest drawn angle, radians (default 25 degrees).

    Returns
    -------
    theta, phi : numpy.ndarray, shape (N,)
        The scaled in-plane and out-of-plane angles, radians.

    Raises
    ------
    ParameterError
        If ``q`` does not have 2N entries.
    """
    N = require_integer("N", N, 2)
    q = np.asarray(q)
    if q.shape != (2 * N,):
        raise ParameterError(f"the angle pattern must have 2N = {2 * N} entries, got {q.shape}")
    if np.iscomplexobj(q):
        q = (q * np.exp(-1j * np.angle(q[np.argmax(np.abs(q))]))).real
    q = np.asarray(q, dtype=float)
    big = float(np.abs(q).max())
    if big > 0:
        q = q * (amplitude / big)
    return q[:N].copy(), q[N:].copy()


# ---- primitives -----------------------------------------------------------------------


def _hidden(points: np.ndarray, view: View, radius: float = 1.0, tol: float = 1e-9) -> np.ndarray:
    """True where the opaque sphere (centre 0, ``radius``) hides a point from the viewer."""
    uv = view.project(points)
    rho2 = np.sum(uv**2, axis=-1)
    front = np.sqrt(np.clip(radius**2 - rho2, 0.0, None))
    return (rho2 < radius**2 * (1 - tol)) & (view.depth(points) < front - tol)


@shared_parameters("ax:drawn")
def label(ax: Any, point: Any, text: str, view: View, **kw: Any) -> None:
    """Text centred at a 3-D point.

    Parameters
    ----------
    %(ax:drawn)s
    point : array_like, shape (3,)
        Where, body frame.
    text : str
        The label (mathtext allowed).
    view : View
        The camera (:data:`TOP`, :data:`SIDE`, :data:`FRONT`, :data:`OBLIQUE` or any).
    **kw
        Passed to :meth:`matplotlib.axes.Axes.text` (defaults: centred, above the
        drawing, the style's ``font.size``).

    Returns
    -------
    None
        Adds one :class:`matplotlib.text.Text` to ``ax`` at the projected point, and
        adds that point (not the text's extent) to the axes' data limits, so that
        :func:`finish` keeps it in view.
    """
    _text_at(ax, view.project(point), text, **kw)


def _text_at(ax: Any, xy: Any, text: str, **kw: Any) -> None:
    """The one way a drawing writes text: centred at the projected point ``xy``, above
    the drawing, and counted in the data limits so that :func:`finish` keeps it on the
    axes.  With no ``fontsize`` (or ``None``) the text takes the style's ``font.size``,
    which the book's style keeps legible on screen (:data:`nflag.plot.figures.MIN_TEXT_PT`).
    """
    x, y = float(xy[0]), float(xy[1])
    ax.update_datalim([(x, y)])
    kw.setdefault("ha", "center")
    kw.setdefault("va", "center")
    kw.setdefault("zorder", _Z_TEXT)
    if kw.get("fontsize") is None:
        kw.pop("fontsize", None)
    ax.text(x, y, text, **kw)


def segment(a: Any, b: Any, n: int = 64) -> np.ndarray:
    """A straight segment as ``n`` points (so its hidden part can be cut exactly).

    Parameters
    ----------
    a, b : array_like, shape (3,)
        End points.
    n : int, optional
        Number of points, ends included (default 64).

    Returns
    -------
    numpy.ndarray, shape (n, 3)
        Equally spaced points from ``a`` to ``b``.
    """
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    t = np.linspace(0.0, 1.0, n)[:, None]
    return (1.0 - t) * a + t * b


@shared_parameters("ax:drawn")
def draw_body(
    ax: Any,
    view: View,
    *,
    radius: float = 1.0,
    color: str = _BODY_FILL,
    edgecolor: str = _BODY_EDGE,
    equator: bool = True,
) -> None:
    """The spherical cell body: a shaded disc and the visible half of its equator.

    Parameters
    ----------
    %(ax:drawn)s
    view : View
        The camera (:data:`TOP`, :data:`SIDE`, :data:`FRONT`, :data:`OBLIQUE` or any).
    radius : float, optional
        Sphere radius, cell radii (default 1).
    color : str, optional
        Fill colour (default light grey).
    edgecolor : str, optional
        Outline and equator colour (default dark grey).
    equator : bool, optional
        Draw the front half of the equator :math:`z = 0` (default ``True``).

    Returns
    -------
    None
        Adds to ``ax`` the outlined disc of ``radius`` about the origin and two white,
        translucent discs towards its upper left (the highlight), and with ``equator``
        the visible part of the equator (:func:`draw_curve`, hidden part omitted); the
        square :math:`[-r, r]^2` is added to the data limits.
    """
    from matplotlib.patches import Circle

    ax.add_patch(Circle((0.0, 0.0), radius, facecolor=color, edgecolor=edgecolor, lw=0.8,
                        zorder=_Z_BODY))
    # A soft highlight towards the upper left suggests a sphere without any randomness.
    for f, a in ((0.62, 0.35), (0.36, 0.5)):
        ax.add_patch(Circle((-0.28 * radius, 0.3 * radius), f * radius, facecolor="white",
                            edgecolor="none", alpha=a, zorder=_Z_BODY))
    if equator:
        t = np.linspace(0.0, 2.0 * math.pi, 361)
        ring = radius * np.stack([np.cos(t), np.sin(t), 0 * t], axis=1)
        draw_curve(ax, ring, view, color=edgecolor, lw=0.5, hidden="omit",
                   radius=radius * (1 - 1e-6))
    ax.update_datalim([(-radius, -radius), (radius, radius)])


@shared_parameters("ax:drawn", "zorder:drawn")
def draw_curve(
    ax: Any,
    points: Any,
    view: View,
    *,
    hidden: Literal["omit", "dotted", "show"] = "omit",
    radius: float = 1.0,
    zorder: float = _Z_LINES,
    **kw: Any,
) -> None:
    """A 3-D polyline; the part behind the body (sphere of ``radius``) is omitted,
    dotted, or shown (``hidden``).

    Visibility is decided vertex by vertex, so sample straight segments finely (a
    two-point segment half behind the body would vanish).

    Parameters
    ----------
    %(ax:drawn)s
    points : array_like, shape (n, 3)
        The vertices, body frame.
    view : View
        The camera (:data:`TOP`, :data:`SIDE`, :data:`FRONT`, :data:`OBLIQUE` or any).
    hidden : {"omit", "dotted", "show"}, optional
        What to do with hidden vertices (default ``"omit"``).
    radius : float, optional
        Radius of the opaque sphere (default 1).
    %(zorder:drawn)s
    **kw
        Passed to :meth:`matplotlib.axes.Axes.plot`.

    Returns
    -------
    None
        Adds to ``ax`` one line: the whole polyline (``"show"``) or its visible
        vertices, with gaps where vertices are hidden; with ``"dotted"`` and a hidden
        vertex, a second, dotted and fainter line (0.6 of the alpha) through the hidden
        vertices and one neighbour on each side.  The data limits include every
        vertex, hidden ones too.
    """
    p = np.asarray(points, dtype=float)
    uv = view.project(p)
    if hidden == "show":
        ax.plot(uv[:, 0], uv[:, 1], zorder=zorder, **kw)
        return
    hid = _hidden(p, view, radius)
    vis_uv = np.where(hid[:, None], np.nan, uv)
    ax.plot(vis_uv[:, 0], vis_uv[:, 1], zorder=zorder, **kw)
    if hidden == "dotted" and hid.any():
        # Keep one neighbouring point on each side so the dotted part joins the solid one.
        near = hid | np.r_[hid[1:], False] | np.r_[False, hid[:-1]]
        hid_uv = np.where(near[:, None], uv, np.nan)
        dotted = {**kw, "ls": ":", "alpha": 0.6 * kw.get("alpha", 1.0)}
        ax.plot(hid_uv[:, 0], hid_uv[:, 1], zorder=zorder, **dotted)
    ax.update_datalim(uv)


def _head(
    ax: Any, tip: np.ndarray, direction: np.ndarray, size: float, color: str, zorder: float
) -> None:
    """A filled triangular arrowhead in data coordinates (so autoscaling includes it)."""
    n = float(np.hypot(*direction))
    if n == 0.0:
        return
    d = direction / n
    perp = np.array([-d[1], d[0]])
    base = tip - size * d
    tri = np.array([tip, base + 0.42 * size * perp, base - 0.42 * size * perp])
    ax.fill(tri[:, 0], tri[:, 1], color=color, lw=0, zorder=zorder)


@shared_parameters("ax:drawn", "zorder:drawn", "fontsize:label")
def draw_vector(
    ax: Any,
    origin: Any,
    vector: Any,
    view: View,
    *,
    color: str = _TRANSLATION,
    lw: float = 2.0,
    head: float = 0.22,
    text: str | None = None,
    text_offset: float = 0.25,
    zorder: float = _Z_MOTION,
    fontsize: float | None = None,
) -> None:
    """A 3-D arrow from ``origin`` to ``origin + vector``, drawn on top of everything.

    A vector seen end-on is drawn as a dot with a ring (pointing at the viewer) or a
    cross (pointing away).

    Parameters
    ----------
    %(ax:drawn)s
    origin, vector : array_like, shape (3,)
        Start and displacement, body frame.
    view : View
        The camera (:data:`TOP`, :data:`SIDE`, :data:`FRONT`, :data:`OBLIQUE` or any).
    color : str, optional
        Colour (default orange, the translation colour).
    lw : float, optional
        Shaft width, points.
    head : float, optional
        Head length in data units (shortened to 0.45 of a short arrow; default 0.22).
    text : str or None, optional
        Label beyond the tip.
    text_offset : float, optional
        Distance of the label from the tip, data units (default 0.25).
    %(zorder:drawn)s
    %(fontsize:label)s

    Returns
    -------
    None
        Adds to ``ax`` the shaft (a line) and the head (a filled triangle), or, for a
        vector seen end-on, the ring and dot or the cross (markers); with ``text``, the
        label ``text_offset`` beyond the tip (:func:`label`).  Both ends are added to
        the data limits.
    """
    o, v = np.asarray(origin, dtype=float), np.asarray(vector, dtype=float)
    a, b = view.project(o), view.project(o + v)
    d = b - a
    n = float(np.hypot(*d))
    if n < 1e-9 * max(1.0, float(np.linalg.norm(v))):
        toward = float(view.depth(v)) > 0
        ax.plot([a[0]], [a[1]], marker="o" if toward else "x", ms=6,
                mfc="none" if toward else color, color=color, mew=1.5, zorder=zorder)
        if toward:
            ax.plot([a[0]], [a[1]], marker=".", color=color, ms=4, zorder=zorder)
        end = a
    else:
        h = min(head, 0.45 * n)
        stop = b - 0.8 * h * d / n
        ax.plot([a[0], stop[0]], [a[1], stop[1]], color=color, lw=lw, solid_capstyle="butt",
                zorder=zorder)
        _head(ax, b, d, h, color, zorder)
        end = b
    ax.update_datalim([a, b])
    if text:
        unit = d / n if n > 0 else np.array([0.0, 1.0])
        _text_at(ax, end + text_offset * unit, text, color=color, fontsize=fontsize)


def _perpendicular_basis(axis: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit vectors (p, q) with (p, q, axis) right-handed; deterministic."""
    a = axis / np.linalg.norm(axis)
    trial = np.array([0.0, 0.0, 1.0]) if abs(a[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    p = np.cross(trial, a)
    p /= np.linalg.norm(p)
    return p, np.cross(a, p)


@shared_parameters("ax:drawn", "zorder:drawn", "fontsize:label")
def draw_rotation(
    ax: Any,
    center: Any,
    omega: Any,
    view: View,
    *,
    reach: float = 1.45,
    ring: float = 0.32,
    color: str = _ROTATION,
    lw: float = 1.6,
    text: str | None = None,
    axis_line: bool = True,
    zorder: float = _Z_MOTION,
    fontsize: float | None = None,
) -> None:
    r"""An angular velocity ``omega`` about ``center``.

    Its axis is drawn dash-dot from ``center`` out to beyond ``reach`` along
    :math:`\hat\Omega`, and a curved arrow of radius ``ring`` circles the axis at
    ``reach``, turning in the right-handed sense about ``omega`` (so the picture shows the
    sense of rotation in any view).  :func:`draw_motion` sets ``ring`` by the magnitude.
    Nothing is drawn for ``omega = 0`` or ``ring <= 0``.

    Parameters
    ----------
    %(ax:drawn)s
    center, omega : array_like, shape (3,)
        Centre and angular velocity (only its direction is used), body frame.
    view : View
        The camera (:data:`TOP`, :data:`SIDE`, :data:`FRONT`, :data:`OBLIQUE` or any).
    reach : float, optional
        Distance of the ring from ``center`` along the axis (default 1.45).
    ring : float, optional
        Ring radius, data units (default 0.32).
    color : str, optional
        Colour (default green, the rotation colour).
    lw : float, optional
        Line width of the ring.
    text : str or None, optional
        Label beyond the ring.
    axis_line : bool, optional
        Draw the axis (default ``True``).
    %(zorder:drawn)s
    %(fontsize:label)s

    Returns
    -------
    None
        Adds to ``ax`` (unless ``omega = 0`` or ``ring <= 0``) the axis line with
        ``axis_line``, the ring's arc (0.8 of a turn) and its filled head, and the label
        with ``text``; the arc's points are added to the data limits.
    """
    c, w = np.asarray(center, dtype=float), np.asarray(omega, dtype=float)
    n = float(np.linalg.norm(w))
    if n == 0.0 or ring <= 0.0:
        return
    a = w / n
    p, q = _perpendicular_basis(a)
    # End the arc (where the head is) on the side facing the viewer, so the head is
    # drawn over the axis line rather than hidden behind it.
    cam = view.camera
    facing = math.atan2(q @ cam, p @ cam)
    hub = c + reach * a
    if axis_line:
        seg = np.stack([c, hub + (ring + 0.15) * a])
        uv = view.project(seg)
        ax.plot(uv[:, 0], uv[:, 1], color=color, lw=0.9, ls="-.", zorder=zorder)
    sweep = 1.6 * math.pi
    t = facing - sweep + np.linspace(0.0, sweep, 91)
    pts = hub + ring * (np.cos(t)[:, None] * p + np.sin(t)[:, None] * q)
    uv = view.project(pts)
    ax.plot(uv[:-4, 0], uv[:-4, 1], color=color, lw=lw, zorder=zorder)
    _head(ax, uv[-1], uv[-1] - uv[-5], min(0.2, 0.9 * ring), color, zorder)
    ax.update_datalim(uv)
    if text:
        label(ax, hub + (ring + 0.4) * a, text, view, color=color, fontsize=fontsize)


@shared_parameters("ax:drawn", "fontsize:label")
def draw_triad(
    ax: Any,
    origin: Any,
    frame: Any,
    view: View,
    *,
    length: float = 0.8,
    labels: Sequence[str] = ("x", "y", "z"),
    colors: Sequence[str] = ("#CC79A7", "#E69F00", "#56B4E9"),
    lw: float = 1.2,
    fontsize: float | None = None,
    text_offset: float = 0.16,
) -> None:
    """The three axes (columns of ``frame``) at ``origin``, each labelled (mathtext ok).

    Parameters
    ----------
    %(ax:drawn)s
    origin : array_like, shape (3,)
        Where the axes start, body frame.
    frame : array_like, shape (3, 3)
        Columns are the three directions.
    view : View
        The camera (:data:`TOP`, :data:`SIDE`, :data:`FRONT`, :data:`OBLIQUE` or any).
    length : float, optional
        Arrow length, data units (default 0.8).
    labels : sequence of 3 str, optional
        Labels of the columns (default ``x, y, z``).
    colors : sequence of 3 str, optional
        Colours of the columns.
    lw : float, optional
        Line width.
    %(fontsize:label)s
    text_offset : float, optional
        How far beyond each tip its label's centre sits, data units (default 0.16); a
        label with a superscript wants more, to clear the arrowhead.

    Returns
    -------
    None
        Adds to ``ax`` three labelled arrows (:func:`draw_vector`), one per column of
        ``frame``, each ``length`` long.
    """
    frame = np.asarray(frame, dtype=float)
    for k in range(3):
        draw_vector(ax, origin, length * frame[:, k], view, color=colors[k], lw=lw, head=0.14,
                    text=labels[k], text_offset=text_offset, zorder=_Z_MOTION - 0.5,
                    fontsize=fontsize)


@shared_parameters("ax:drawn", "fontsize:label")
def angle_arc(
    ax: Any,
    center: Any,
    start: Any,
    end: Any,
    view: View,
    *,
    radius: float = 0.6,
    text: str | None = None,
    text_radius: float | None = None,
    color: str = "0.15",
    lw: float = 0.9,
    arrow: bool = True,
    fontsize: float | None = None,
) -> None:
    r"""The arc of ``radius`` about ``center`` from direction ``start`` to ``end``.

    The arc lies in the plane of the two directions and is the shorter one; nothing is
    drawn if they are parallel.  Opposite directions (within 1e-9) span no plane: their
    half-turn is drawn counter-clockwise about :math:`z` (about :math:`x` if they lie
    along :math:`z`), so an angle :math:`\Theta = \pi` of the polygon runs as the others do.

    Parameters
    ----------
    %(ax:drawn)s
    center : array_like, shape (3,)
        Vertex of the angle, body frame.
    start, end : array_like, shape (3,)
        The two directions (need not be unit vectors).
    view : View
        The camera (:data:`TOP`, :data:`SIDE`, :data:`FRONT`, :data:`OBLIQUE` or any).
    radius : float, optional
        Arc radius, data units (default 0.6).
    text : str or None, optional
        Label at the arc's midpoint.
    text_radius : float or None, optional
        Distance of the label from ``center`` (default ``radius + 0.22``).
    color : str, optional
        Colour.
    lw : float, optional
        Line width.
    arrow : bool, optional
        An arrowhead at ``end`` showing the sense of the angle (default ``True``).
    %(fontsize:label)s

    Returns
    -------
    None
        Adds to ``ax`` the arc (a line), with ``arrow`` its filled head, and with
        ``text`` the label (:func:`label`) at ``text_radius`` on the bisector; the arc's
        points are added to the data limits.  Nothing is added for parallel directions.

    Raises
    ------
    ParameterError
        If ``start`` or ``end`` is not a finite nonzero 3-vector.
    """
    c = np.asarray(center, dtype=float)
    u = np.asarray(start, dtype=float)
    v = np.asarray(end, dtype=float)
    for name, d in (("start", u), ("end", v)):
        if d.shape != (3,) or not np.all(np.isfinite(d)) or not np.any(d):
            raise ParameterError(f"angle_arc: {name} must be a finite nonzero 3-vector, got {d!r}")
    u, v = u / np.linalg.norm(u), v / np.linalg.norm(v)
    ang = math.acos(float(np.clip(u @ v, -1.0, 1.0)))
    if ang < 1e-9:
        return
    w = v - (u @ v) * u
    if np.linalg.norm(w) < 1e-9:
        # Opposite directions span no plane, and the round-off left in w would pick one
        # at random: take the half-turn about z (counter-clockwise seen from +z, as the
        # polygon's angles run), about x if the directions lie along z.
        w = np.cross([0.0, 0.0, 1.0], u)
        if np.linalg.norm(w) < 1e-9:
            w = np.cross([1.0, 0.0, 0.0], u)
    w /= np.linalg.norm(w)
    t = np.linspace(0.0, ang, 60)
    pts = c + radius * (np.cos(t)[:, None] * u + np.sin(t)[:, None] * w)
    uv = view.project(pts)
    ax.plot(uv[:, 0], uv[:, 1], color=color, lw=lw, zorder=_Z_TEXT - 0.5)
    if arrow:
        _head(ax, uv[-1], uv[-1] - uv[-5], min(0.12, 0.5 * radius * ang), color, _Z_TEXT - 0.5)
    ax.update_datalim(uv)
    if text:
        r = text_radius if text_radius is not None else radius + 0.22
        mid = c + r * (math.cos(0.5 * ang) * u + math.sin(0.5 * ang) * w)
        label(ax, mid, text, view, color=color, fontsize=fontsize)


# ---- composites -----------------------------------------------------------------------


def _colours(N: int, colors: str | Sequence[str] | None) -> list[str]:
    if colors is None:
        return [_FLAGELLUM] * N
    if isinstance(colors, str):
        return [colors] * N
    colors = list(colors)
    if len(colors) != N:
        raise ParameterError(f"colors must be one colour or {N} colours, got {len(colors)}")
    return colors


@shared_parameters("view", "length:drawn", "shape:drawn", "colors:drawn", "ax:drawn")
def draw_cell(
    ax: Any,
    N: int,
    theta: Any = 0.0,
    phi: Any = 0.0,
    *,
    view: View = OBLIQUE,
    length: float = 2.2,
    shape: Literal["rod", "helix"] = "rod",
    colors: str | Sequence[str] | None = None,
    lw: float = 1.6,
    rest: bool = False,
    body: bool = True,
    arrows: bool = True,
    hidden: Literal["omit", "dotted", "show"] = "dotted",
    helix_radius: float = 0.18,
    pitch: float = 0.8,
) -> CellGeometry:
    r"""The body and its N flagella at angles ``(theta, phi)`` (radians).

    Parameters
    ----------
    %(ax:drawn)s
    N : int
        Number of flagella, :math:`N \ge 2`.
    theta : float or array_like of shape (N,), optional
        In-plane angles :math:`\theta_i`, radians (default 0).
    phi : float or array_like of shape (N,), optional
        Out-of-plane angles :math:`\phi_i`, radians (default 0).
    %(view)s
    %(length:drawn)s
    %(shape:drawn)s
    %(colors:drawn)s
    lw : float, optional
        Line width of the flagella.
    rest : bool, optional
        Add the rest axes as thin dashed lines (default ``False``).
    body : bool, optional
        Draw the body (default ``True``).
    arrows : bool, optional
        An arrowhead at the end of each visible axis, the direction :math:`e^{(i)}`
        (default ``True``).
    hidden : {"omit", "dotted", "show"}, optional
        Parts of flagella behind the body (default ``"dotted"``).
    helix_radius, pitch : float, optional
        Helix size for ``shape="helix"``, cell radii.

    Returns
    -------
    CellGeometry
        The geometry drawn (:func:`polygon_geometry`), for further annotation.
    """
    g = polygon_geometry(N, theta, phi)
    cols = _colours(g.N, colors)
    if body:
        draw_body(ax, view)
    if rest:
        for i in range(g.N):
            seg = segment(g.attachments[i], g.attachments[i] + length * g.rest_axes[i])
            draw_curve(ax, seg, view, color=_REST, lw=0.8, ls="--", hidden="omit")
    for i in range(g.N):
        pts = flagellum_points(g.attachments[i], g.frames[i], length, shape=shape,
                               helix_radius=helix_radius, pitch=pitch)
        draw_curve(ax, pts, view, color=cols[i], lw=lw, hidden=hidden, solid_capstyle="round")
        if arrows:
            tip = g.attachments[i] + length * g.axes[i]
            if not _hidden(tip[None], view)[0]:
                extra = 0.28 if shape == "helix" else 0.0
                end = tip + extra * g.axes[i]
                a, b = view.project(tip - 0.1 * g.axes[i]), view.project(end)
                if shape == "helix":
                    draw_curve(ax, segment(tip - 0.05 * g.axes[i], end, 8), view,
                               color=cols[i], lw=0.8)
                _head(ax, b, b - a, 0.2, cols[i], _Z_LINES)
    return g


@shared_parameters("ax:drawn", "fontsize:label")
def annotate_polygon(
    ax: Any,
    g: CellGeometry,
    view: View,
    *,
    which: Sequence[int] | None = None,
    numbers: bool = True,
    length: float = 2.2,
    radius: float = 1.45,
    step: float = 0.3,
    fontsize: float | None = None,
) -> None:
    r"""Label the flagella ``1..N`` near their tips and draw the arcs :math:`\Theta_i`.

    The arcs are measured from :math:`+x` (drawn dotted) for the (0-based) flagella in
    ``which``, the k-th of them at ``radius + k * step`` from the centre (outside the
    body, so that they are not drawn over it).

    Parameters
    ----------
    %(ax:drawn)s
    g : CellGeometry
        The geometry drawn (e.g. returned by :func:`draw_cell`).
    view : View
        The camera (:data:`TOP`, :data:`SIDE`, :data:`FRONT`, :data:`OBLIQUE` or any).
    which : sequence of int or None, optional
        Flagella whose :math:`\Theta_i` is drawn; ``None``: the second (none if N = 1).
    numbers : bool, optional
        Number the flagella ``1..N`` beyond their tips (default ``True``).
    length : float, optional
        Flagellum length drawn, cell radii (default 2.2).
    radius : float, optional
        Radius of the first arc (default 1.45).
    step : float, optional
        Radial step between arcs (default 0.3).
    %(fontsize:label)s

    Returns
    -------
    None
        Adds to ``ax``, when ``which`` is not empty, the dotted reference line along
        :math:`+x` and an arc labelled :math:`\Theta_i` (:func:`angle_arc`) for each
        flagellum of ``which`` except one at :math:`\Theta_i = 0`; with ``numbers``, the
        number of each flagellum at distance ``length + 0.42`` along its axis.
    """
    if which is None:
        which = [1] if g.N > 1 else []
    ex = np.array([1.0, 0.0, 0.0])
    if len(which):  # the reference direction +x, only when an angle is measured from it
        reach = max(1.0 + 0.45 * length, radius + step * len(which) + 0.2)
        draw_curve(ax, segment(np.zeros(3), reach * ex, 2), view, color="0.3",
                   lw=0.6, ls=":", hidden="show", zorder=_Z_TEXT - 0.6)
    for k, i in enumerate(which):
        if g.Theta[i] == 0.0:
            continue
        angle_arc(ax, np.zeros(3), ex, g.rest_axes[i], view, radius=radius + step * k,
                  text=rf"$\Theta_{{{i + 1}}}$", fontsize=fontsize)
    if numbers:
        for i in range(g.N):
            label(ax, g.attachments[i] + (length + 0.42) * g.axes[i], str(i + 1), view,
                  fontsize=fontsize, color="0.2")


def _motion_lengths(U: np.ndarray, Omega: np.ndarray, scale: float | Literal["shared", "separate"],
                    motion_length: float, min_fraction: float, tol: float) -> tuple[float, float]:
    u, o = float(np.linalg.norm(U)), float(np.linalg.norm(Omega))
    big = max(u, o)
    if big == 0.0:
        return 0.0, 0.0
    lu = 0.0 if u <= tol * big else None
    lo = 0.0 if o <= tol * big else None
    if scale == "separate":
        return (motion_length if lu is None else 0.0), (motion_length if lo is None else 0.0)
    if scale == "shared":
        ref = big
    else:
        ref = float(require_positive("motion scale", scale))
    fu = 0.0 if lu == 0.0 else max(min(u / ref, 1.0), min_fraction)
    fo = 0.0 if lo == 0.0 else max(min(o / ref, 1.0), min_fraction)
    return motion_length * fu, motion_length * fo


@shared_parameters("ax:drawn")
def draw_motion(
    ax: Any,
    U: Any,
    Omega: Any,
    view: View,
    *,
    scale: float | Literal["shared", "separate"] = "shared",
    motion_length: float = 1.7,
    min_fraction: float = 0.35,
    tol: float = 1e-6,
    reach: float = 1.45,
    ring: float = 0.42,
    texts: tuple[str, str] = ("$U$", r"$\Omega$"),
) -> tuple[float, float]:
    r"""The rigid-body motion: translation ``U`` as a thick arrow from the centre, rotation
    ``Omega`` as :func:`draw_rotation` about the centre (its ring at ``reach`` along the
    axis, of radius ``ring`` times the drawn fraction).

    Lengths: ``scale="shared"`` compares :math:`|U|` with :math:`|\Omega| R` (R = 1, the
    surface speed), the larger drawn ``motion_length`` long and the smaller in proportion
    but at least ``min_fraction`` of it (so that a small but nonzero part stays
    visible); a float is the magnitude drawn ``motion_length`` long; ``"separate"`` draws
    both ``motion_length`` long.  A part below ``tol`` times the larger is treated as
    absent and not drawn (e.g. the translation of a pure-rotation mode).

    Parameters
    ----------
    %(ax:drawn)s
    U, Omega : array_like, shape (3,)
        Body velocity and angular velocity, body frame (the real part is drawn).
    view : View
        The camera (:data:`TOP`, :data:`SIDE`, :data:`FRONT`, :data:`OBLIQUE` or any).
    scale : float or {"shared", "separate"}, optional
        How the motion arrows are scaled (:func:`draw_motion`; default ``"shared"``).
    motion_length : float, optional
        Length of the longer motion arrow, cell radii (default 1.7).
    min_fraction : float, optional
        Shortest drawn fraction of ``motion_length`` for a nonzero part (default 0.35).
    tol : float, optional
        A part below ``tol`` times the larger is not drawn (default 1e-6).
    reach : float, optional
        Distance of the rotation ring along the axis (default 1.45).
    ring : float, optional
        Ring radius at the full drawn length (default 0.42).
    texts : tuple of (str, str), optional
        Labels of the two arrows.

    Returns
    -------
    tuple of (float, float)
        The drawn lengths of the translation and rotation arrows (0 when not drawn).
    """
    U = np.real(np.asarray(U, dtype=complex))
    Omega = np.real(np.asarray(Omega, dtype=complex))
    lu, lo = _motion_lengths(U, Omega, scale, motion_length, min_fraction, tol)
    if lu > 0:
        draw_vector(ax, np.zeros(3), lu * U / np.linalg.norm(U), view, color=_TRANSLATION, lw=2.4,
                    head=0.3, text=texts[0])
    if lo > 0:
        draw_rotation(ax, np.zeros(3), Omega, view, reach=reach,
                      ring=ring * lo / motion_length, text=texts[1])
    return lu, lo


@dataclass(frozen=True, eq=False)
class ModeDrawing:
    """What :func:`draw_mode` drew: the displaced geometry, the angles (radians, after
    scaling and orientation), the motion (after orientation) and the arrow lengths."""

    geometry: CellGeometry
    theta: np.ndarray
    phi: np.ndarray
    U: np.ndarray
    Omega: np.ndarray
    lengths: tuple[float, float]


def _real_oriented(q, U, Omega, orient: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A mode's pattern and motion made real (one phase for both: they are one linear
    image) and, with ``orient``, signed so that the largest motion component is positive."""
    q = np.asarray(q)
    U = np.asarray(U)
    Omega = np.asarray(Omega)
    if np.iscomplexobj(q) or np.iscomplexobj(U) or np.iscomplexobj(Omega):
        qc = q.astype(complex)
        phase = np.exp(-1j * np.angle(qc[np.argmax(np.abs(qc))]))
        q, U, Omega = (np.real(x * phase) for x in (qc, U.astype(complex), Omega.astype(complex)))
    q, U, Omega = (np.asarray(x, dtype=float) for x in (q, U, Omega))
    if orient:
        motion = U if np.linalg.norm(U) >= np.linalg.norm(Omega) else Omega
        if np.linalg.norm(motion) > 0:
            k = int(np.argmax(np.abs(motion)))
            if motion[k] < 0:
                q, U, Omega = -q, -U, -Omega
    return q, U, Omega


@shared_parameters("view", "length:drawn", "shape:drawn", "colors:drawn", "ax:drawn")
def draw_mode(
    ax: Any,
    N: int,
    q: Any,
    U: Any,
    Omega: Any,
    *,
    view: View = OBLIQUE,
    amplitude: float = math.radians(25.0),
    orient: bool = True,
    length: float = 2.2,
    shape: Literal["rod", "helix"] = "rod",
    colors: str | Sequence[str] | None = None,
    scale: float | Literal["shared", "separate"] = "shared",
    motion_length: float = 1.7,
    min_fraction: float = 0.35,
    tol: float = 1e-6,
    numbers: bool = False,
) -> ModeDrawing:
    r"""A mode of the linearised problem: the pattern of hook angles ``q`` and the
    rigid-body motion ``(U, Omega)`` it drives.

    The rest flagella are dashed grey, the displaced ones solid; the angles are scaled
    so the largest is ``amplitude`` (:func:`mode_angles`: the picture exaggerates the
    infinitesimal mode).  A complex pattern and its motion are turned by one phase, so
    that the largest entry of ``q`` is real.  An eigenvector's sign is arbitrary; with
    ``orient`` the pattern and the motion are flipped together so that the largest
    Cartesian component of the dominant motion (:math:`U` or :math:`\Omega R`) is
    positive, which makes the picture independent of the eigen-solver.

    Parameters
    ----------
    %(ax:drawn)s
    N : int
        Number of flagella, :math:`N \ge 2`.
    q : array_like, shape (2N,)
        The pattern :math:`(\theta_1..\theta_N, \phi_1..\phi_N)`, ordered as eq. (29)
        (label eq:90c); real or complex (e.g. :attr:`nflag.model.modes.Mode.vector`).
    U, Omega : array_like, shape (3,)
        The motion of the *given* ``q`` (e.g. :attr:`nflag.model.modes.Mode.U`), body
        frame.
    %(view)s
    amplitude : float, optional
        Largest drawn angle, radians (default 25 degrees).
    orient : bool, optional
        Fix the sign as above (default ``True``).
    %(length:drawn)s
    %(shape:drawn)s
    %(colors:drawn)s
    scale, motion_length, min_fraction, tol : optional
        How the motion arrows are scaled and when a part is not drawn: passed to
        :func:`draw_motion` (same defaults).
    numbers : bool, optional
        Number the flagella (default ``False``).

    Returns
    -------
    ModeDrawing
        The displaced geometry, the drawn angles, the motion after orientation and the
        two arrow lengths.
    """
    N = require_integer("N", N, 2)
    q, U, Omega = _real_oriented(q, U, Omega, orient)
    theta, phi = mode_angles(q, N, amplitude)
    draw_body(ax, view)
    rest = polygon_geometry(N)
    for i in range(N):
        seg = segment(rest.attachments[i], rest.attachments[i] + length * rest.axes[i])
        draw_curve(ax, seg, view, color=_REST, lw=0.9, ls="--", hidden="omit")
    g = draw_cell(ax, N, theta, phi, view=view, length=length, shape=shape, colors=colors,
                  body=False, hidden="dotted")
    if numbers:
        for i in range(N):
            label(ax, g.attachments[i] + (length + 0.4) * g.axes[i], str(i + 1), view, color="0.2")
    lengths = draw_motion(ax, U, Omega, view, scale=scale, motion_length=motion_length,
                          min_fraction=min_fraction, tol=tol)
    return ModeDrawing(g, theta, phi, U, Omega, lengths)


def figure(nrows: int = 1, ncols: int = 1, *, figsize: tuple[float, float] | None = None,
           **kw: Any) -> tuple[Any, Any]:
    """``plt.subplots`` for drawings: no layout engine, and none comes back.

    Drawings (axes off, equal aspect) need no layout engine, and one would lay out every
    label again for each file :func:`nflag.plot.figures.save` writes.  ``layout="none"`` is
    not enough: after its first ``savefig`` matplotlib restores the engine to ``None``,
    which means "from rcParams" (constrained, in the book's style).  A placeholder
    engine keeps it off.  Place the axes with ``fig.subplots_adjust`` or
    ``fig.add_axes``.

    Parameters
    ----------
    nrows, ncols : int, optional
        Grid of axes (default 1 x 1); if either is 0 no axes are made.
    figsize : tuple of (float, float) or None, optional
        Figure size in inches (``None``: from rcParams).
    **kw
        Passed to :meth:`matplotlib.figure.Figure.subplots`.

    Returns
    -------
    fig : matplotlib.figure.Figure
        The figure, with a placeholder layout engine.
    axes : matplotlib.axes.Axes or numpy.ndarray or None
        As :meth:`~matplotlib.figure.Figure.subplots` returns them (``None`` with no axes).
    """
    import matplotlib.pyplot as plt
    from matplotlib.layout_engine import PlaceHolderLayoutEngine

    fig = plt.figure(figsize=figsize)
    fig.set_layout_engine(PlaceHolderLayoutEngine(adjust_compatible=True,
                                                  colorbar_gridspec=True))
    axes = fig.subplots(nrows, ncols, **kw) if nrows * ncols > 0 else None
    return fig, axes


@shared_parameters("ax:drawn")
def finish(
    ax: Any, *, margin: float = 0.15, limits: tuple[float, float, float, float] | None = None
) -> None:
    """Equal aspect, no frame; limits are ``limits`` or the drawn data plus ``margin``.

    Parameters
    ----------
    %(ax:drawn)s
    margin : float, optional
        Added on each side of the autoscaled limits, data units (default 0.15).
    limits : tuple of 4 float or None, optional
        Explicit ``(x0, x1, y0, y1)``; ``None`` (default) autoscales.

    Returns
    -------
    None
        ``ax`` is changed in place: equal aspect, axes off, and its x and y limits set
        to ``limits`` or to the autoscaled ones (the data limits, which the drawing
        functions extend, with matplotlib's own axes margins) widened by ``margin`` on
        each side.
    """
    ax.set_aspect("equal")
    ax.set_axis_off()
    if limits is not None:
        ax.set_xlim(limits[0], limits[1])
        ax.set_ylim(limits[2], limits[3])
        return
    ax.autoscale_view()
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    ax.set_xlim(x0 - margin, x1 + margin)
    ax.set_ylim(y0 - margin, y1 + margin)
