"""A model cell: spherical body, N rigid flagella on torque-spring hooks, and a drive.

Everything is written in the body frame (the body is a sphere, or a spheroid whose
axes are the body axes, so its drag does not depend on its orientation in space).
Lengths are in cell radii and the viscosity is one (Section 2A).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from nflag.constants import BodyDrag, FlagellumConstants, TorqueModel, require_torque_model
from nflag.model.frames import polygon_angles, polygon_frames
from nflag.validation import (
    ParameterError,
    require_body,
    require_finite,
    require_positive,
    require_real,
)

#: How far an attachment point may lie off the unit sphere (lengths in cell radii).
SPHERE_TOL = 1e-9

__all__ = ["Cell", "RotationDrive", "TorqueDrive"]


@dataclass(frozen=True, eq=False)
class RotationDrive:
    r"""Motors that prescribe each flagellum's spin rate relative to the body.

    ``rates[i]`` is :math:`\tilde\omega_t^{(i)}` of Section 2B: the angular velocity
    about the flagellum's own axis.  The axial torque needed to keep it is whatever the
    balance requires; only the bending part of the flagellum torque balance is imposed
    (eq. (11) (label eq:21a)).  Positive rates with ``K_T < 0`` push (pushers, Section 3).
    """

    rates: np.ndarray

    def __post_init__(self) -> None:
        rates = np.atleast_1d(np.asarray(require_finite("omega0", self.rates), dtype=float))
        if rates.ndim != 1:
            raise ParameterError(
                f"omega0 must be a scalar or one rate per flagellum, got {rates.shape}")
        object.__setattr__(self, "rates", rates)


@dataclass(frozen=True, eq=False)
class TorqueDrive:
    """Motors that prescribe a torque (Appendix B).

    ``model="axis"`` is model (i), :math:`M_{motor} = M_0 e^{(i)}` along the current
    flagellum axis; ``model="normal"`` is model (ii), :math:`M_{motor} = M_0 n^{(i)}`
    along the body normal at the attachment point.  The full three-component torque
    balance of each flagellum is imposed (eq. (94) (label eq:T01)) and the spin rate is solved for.
    """

    torques: np.ndarray
    model: TorqueModel = "axis"

    def __post_init__(self) -> None:
        torques = np.atleast_1d(np.asarray(require_finite("M0", self.torques), dtype=float))
        if torques.ndim != 1:
            raise ParameterError(
                f"M0 must be a scalar or one torque per flagellum, got {torques.shape}")
        require_torque_model(self.model)
        object.__setattr__(self, "torques", torques)


Drive = RotationDrive | TorqueDrive


@dataclass(frozen=True, eq=False)
class Cell:
    r"""A cell body with ``N`` flagella.

    Parameters
    ----------
    attachments : (N, 3) array
        Attachment points :math:`x^{(i)}` on the body surface (body frame): the unit
        sphere, :math:`|x^{(i)}| = 1` within ``SPHERE_TOL`` (lengths in cell radii).
    rest_frames : (N, 3, 3) array
        Rest frames of the flagella (columns :math:`e_x, e_y, e`); the hooks are
        unbent when a flagellum's axis is the third column.
    flagella : sequence of FlagellumConstants
        One set of constants per flagellum (identical flagella are the common case).
    kappa : float or (N,) array
        Hook spring constants :math:`\kappa^{(i)} > 0`.
    drive : RotationDrive or TorqueDrive
    body : BodyDrag
    """

    attachments: np.ndarray
    rest_frames: np.ndarray
    flagella: tuple[FlagellumConstants, ...]
    kappa: np.ndarray
    drive: Drive
    body: BodyDrag = field(default_factory=BodyDrag)

    def __post_init__(self) -> None:
        x = np.asarray(require_finite("attachments", self.attachments), dtype=float)
        if x.ndim != 2 or x.shape[1] != 3 or x.shape[0] < 1:
            raise ParameterError(f"attachments must have shape (N, 3) with N >= 1, got {x.shape}")
        N = x.shape[0]
        radius = np.linalg.norm(x, axis=1)
        off = np.abs(radius - 1.0) > SPHERE_TOL
        if np.any(off):
            i = int(np.argmax(off))
            raise ParameterError(
                f"attachments[{i}] must lie on the unit sphere (|x| = 1 within {SPHERE_TOL:g}, "
                f"lengths in cell radii), got |x| = {float(radius[i])!r}"
            )
        frames = np.asarray(require_finite("rest_frames", self.rest_frames), dtype=float)
        if frames.shape != (N, 3, 3):
            raise ParameterError(f"rest_frames must have shape ({N}, 3, 3), got {frames.shape}")
        check_rotations("rest_frames", frames)
        flagella = tuple(self.flagella)
        if len(flagella) != N or not all(isinstance(f, FlagellumConstants) for f in flagella):
            raise ParameterError(f"flagella must be {N} FlagellumConstants, got {len(flagella)}")
        kappa = np.asarray(require_positive("kappa", self.kappa), dtype=float)
        if kappa.shape not in ((), (1,), (N,)):
            raise ParameterError(
                f"kappa must be a scalar or have shape ({N},), got shape {kappa.shape}"
            )
        kappa = np.broadcast_to(kappa, (N,))
        if not isinstance(self.body, BodyDrag):
            require_body(None if self.body is None else self.body)  # names a wrong type
            raise ParameterError("body must be a BodyDrag (use BodyDrag() for the unit sphere), "
                                 "got None")
        if not isinstance(self.drive, RotationDrive | TorqueDrive):
            raise ParameterError(
                f"drive must be a RotationDrive or TorqueDrive, got {self.drive!r}")
        values = self.drive.rates if isinstance(self.drive, RotationDrive) else self.drive.torques
        if values.shape not in ((1,), (N,)):
            raise ParameterError(f"the drive needs 1 or {N} values, got {values.shape[0]}")
        if isinstance(self.drive, TorqueDrive) and any(f.K_F == 0 for f in flagella):
            raise ParameterError(
                "a torque drive needs K_F < 0 (the spin rate is M0 / |K_F|, eq:T09); "
                "K_F = 0 is the rotation-driven active-rod idealisation"
            )
        object.__setattr__(self, "attachments", x)
        object.__setattr__(self, "rest_frames", frames)
        object.__setattr__(self, "flagella", flagella)
        object.__setattr__(self, "kappa", np.array(kappa))

    @property
    def N(self) -> int:
        """Number of flagella."""
        return self.attachments.shape[0]

    @property
    def normals(self) -> np.ndarray:
        """Outward unit normals at the attachment points (sphere centred at the origin)."""
        return self.attachments / np.linalg.norm(self.attachments, axis=1, keepdims=True)

    def stacked(self, name: str) -> np.ndarray:
        """One flagellum-frame tensor (``"K_C0"``, ``"K_TF0"``, ``"K_FF0"``) per flagellum.

        Parameters
        ----------
        name : str
            Attribute of :class:`~nflag.constants.FlagellumConstants` to stack.

        Returns
        -------
        numpy.ndarray, shape (N, 3, 3)
            ``getattr(flagella[i], name)`` for each flagellum.
        """
        return np.stack([getattr(f, name) for f in self.flagella])

    @property
    def drive_values(self) -> np.ndarray:
        """Spin rates (rotation drive) or motor torques (torque drive), one per flagellum."""
        values = self.drive.rates if isinstance(self.drive, RotationDrive) else self.drive.torques
        return np.broadcast_to(values, (self.N,)).copy()

    @classmethod
    def polygon(
        cls,
        N: int,
        flagellum: FlagellumConstants,
        kappa: float,
        *,
        omega0: float | None = None,
        M0: float | None = None,
        torque_model: TorqueModel = "axis",
        body: BodyDrag | None = None,
    ) -> Cell:
        r"""The regular-polygon cell of Section 2C: identical flagella normal to a unit sphere.

        Flagellum ``i`` is attached at :math:`(\cos\Theta_i, \sin\Theta_i, 0)`,
        :math:`\Theta_i = 2\pi(i-1)/N`, with rest frame
        :func:`~nflag.model.frames.polygon_frames` ``(N)`` (axis along the outward normal).
        Give exactly one of ``omega0`` (rotation drive, Sections 2-5) or ``M0`` (torque
        drive, Appendix B).

        Parameters
        ----------
        N : int
            Number of flagella, :math:`N \ge 2`.
        flagellum : FlagellumConstants
            The constants shared by every flagellum (nondimensional, :math:`R = \mu = 1`).
        kappa : float
            Hook stiffness :math:`\kappa > 0`, the same for every hook.
        omega0 : float or None, optional
            Signed spin rate :math:`\omega_0` of every flagellum (a :class:`RotationDrive`).
        M0 : float or None, optional
            Signed motor torque :math:`M_0` of every flagellum (a :class:`TorqueDrive`).
        torque_model : {"axis", "normal"}, optional
            Direction of the motor torque for ``M0`` (:class:`TorqueDrive`; default
            ``"axis"``).
        body : BodyDrag or None, optional
            Body drag; ``None`` is the unit Stokes sphere.

        Returns
        -------
        Cell
            The cell at its rest configuration.

        Raises
        ------
        ParameterError
            If both or neither of ``omega0`` and ``M0`` are given, or an argument is out of
            range.
        """
        from nflag.polygon_cell import PolygonCell

        if (omega0 is None) == (M0 is None):
            raise ParameterError("give exactly one of omega0 (rotation drive) or M0 (torque drive)")
        p = PolygonCell(N, flagellum, kappa, omega0=omega0, M0=M0, body=body,
                        torque_model=torque_model)
        N, flagellum, kappa, omega0, M0 = p.N, p.flagellum, p.kappa, p.omega0, p.M0
        Theta = polygon_angles(N)
        x = np.stack([np.cos(Theta), np.sin(Theta), np.zeros(N)], axis=1)
        drive: Drive
        if omega0 is not None:
            drive = RotationDrive(np.array([omega0], dtype=float))
        else:
            drive = TorqueDrive(np.array([M0], dtype=float), torque_model)
        return cls(
            attachments=x,
            rest_frames=polygon_frames(N),
            flagella=(flagellum,) * N,
            kappa=np.full(N, float(kappa)),
            drive=drive,
            body=p.body,
        )


def check_rotations(name: str, frames: np.ndarray, tol: float = 1e-9) -> None:
    """Raise unless every ``frames[i]`` is a proper rotation matrix (finite, real).

    Parameters
    ----------
    name : str
        Name of the argument, for the error message.
    frames : array_like, shape (..., 3, 3)
        The matrices to check.
    tol : float, optional
        Largest allowed entry of :math:`|R^T R - 1|` (default 1e-9).

    Returns
    -------
    None

    Raises
    ------
    ParameterError
        If ``frames`` is not real and finite, not of shape (..., 3, 3), not orthogonal
        within ``tol``, or has a negative determinant.
    """
    frames = require_real(name, frames)
    if frames.ndim < 2 or frames.shape[-2:] != (3, 3):
        raise ParameterError(f"{name} must have shape (..., 3, 3), got shape {frames.shape}")
    err = np.abs(np.swapaxes(frames, -1, -2) @ frames - np.eye(3)).max(initial=0.0)
    if err > tol or np.any(np.linalg.det(frames) < 0):
        raise ParameterError(f"{name} must be proper rotation matrices (R^T R = 1, det R = +1)")
