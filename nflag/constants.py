r"""The flagellum-frame resistance constants of eq:90a1 and the body drag.

For an axisymmetric (or rotation-averaged) flagellum the three flagellum-frame
tensors of the paper take the form (eq:90a1)

.. math::

    K_C^{(0)} = \operatorname{diag}(k_C, k_C, K_C),\quad
    K_{TF}^{(0)} = \begin{pmatrix} k_D & k_T & 0\\ -k_T & k_D & 0\\ 0 & 0 &
    K_T\end{pmatrix},\quad K_{FF}^{(0)} = \operatorname{diag}(k_F, k_F, K_F),

with :math:`K_C^{(0)} = \int C\,ds`, :math:`K_{TF}^{(0)} = \int C\cdot\tilde A\,ds`,
:math:`K_{FF}^{(0)} = \int \tilde A^T\cdot C\cdot\tilde A\,ds` (eq:m04, eq:20), the
flagellum axis along :math:`e_z` and the base at the origin.  Nondimensional units:
cell radius :math:`R = 1` and viscosity :math:`\mu = 1`, so that the body drag is
:math:`C_D = -6\pi`, :math:`C_R = -8\pi`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import Literal, get_args

import numpy as np

from nflag.validation import (
    ParameterError,
    require_finite,
    require_negative,
    require_nonpositive,
)

__all__ = ["TORQUE_MODELS", "BodyDrag", "FlagellumConstants", "TorqueModel",
           "require_torque_model"]

#: The two motor models of Appendix B: (i) the torque along the flagellum axis,
#: (ii) along the body normal at the attachment.
TorqueModel = Literal["axis", "normal"]
TORQUE_MODELS: tuple[TorqueModel, ...] = get_args(TorqueModel)


def require_torque_model(model: object, name: str = "torque model") -> TorqueModel:
    """``model`` if it is one of :data:`TORQUE_MODELS`, else a :class:`ParameterError`."""
    if model not in TORQUE_MODELS:
        allowed = " or ".join(repr(m) for m in TORQUE_MODELS)
        raise ParameterError(f"{name} must be {allowed}, got {model!r}")
    return model  # type: ignore[return-value]


@dataclass(frozen=True)
class BodyDrag:
    r"""Translational and rotational drag of the cell body.

    ``C_D`` multiplies the body velocity (force :math:`C_D U`) and ``C_R`` the body
    angular velocity (torque :math:`C_R \Omega`).  The default is the Stokes sphere of
    unit radius in unit viscosity: :math:`C_D = -6\pi`, :math:`C_R = -8\pi`.
    A spheroid aligned with the lab axes is described by per-axis values
    (``C_D = (C_D1, C_D2, C_D3)``).

    ``C_C`` is an optional translation-rotation coupling, the 3x3 matrix :math:`B` of

    .. math:: F = C_D U + B\,\Omega,\qquad T = B^T U + C_R\,\Omega,

    so that the body's 6x6 resistance (:attr:`resistance`) stays symmetric (the
    reciprocal theorem).  A sphere in the bulk has none (``None``, the default, is
    :math:`B = 0`); a sphere near a wall has one (:func:`nflag.physical.wall.wall_body`).
    With a coupling the 6x6 resistance must be negative definite.
    """

    C_D: float | tuple[float, float, float] = -6.0 * math.pi
    C_R: float | tuple[float, float, float] = -8.0 * math.pi
    C_C: tuple[tuple[float, float, float], ...] | None = None

    def __post_init__(self) -> None:
        require_negative("C_D", self.C_D)
        require_negative("C_R", self.C_R)
        for name in ("C_D", "C_R"):
            arr = np.asarray(getattr(self, name), dtype=float)
            if arr.shape not in ((), (3,)):
                raise ParameterError(
                    f"{name} must be a scalar or a 3-vector, got shape {arr.shape}")
        if self.C_C is not None:
            B = np.asarray(self.C_C, dtype=float)
            if B.shape != (3, 3) or not np.all(np.isfinite(B)):
                raise ParameterError(
                    f"C_C must be None or a finite 3x3 matrix, got {self.C_C!r}")
            # Stored as nested tuples so that the frozen dataclass stays hashable.
            object.__setattr__(self, "C_C", tuple(tuple(float(v) for v in r) for r in B))
            res = self.resistance
            worst = float(np.linalg.eigvalsh(res).max())
            # Scaled to the resistance's own size: a semidefinite body is no body.
            if not worst < -1e-12 * float(np.abs(res).max()):
                raise ParameterError(
                    "the body's 6x6 resistance [[C_D, C_C], [C_C^T, C_R]] must be negative "
                    f"definite (largest eigenvalue {worst:.6g} must be < 0): the coupling "
                    "C_C is too strong for the diagonal drag")

    def per_axis(self) -> tuple[np.ndarray, np.ndarray]:
        """``(C_D, C_R)`` as one value per body axis x, y, z: two arrays of shape (3,)."""
        return (np.broadcast_to(np.asarray(self.C_D, dtype=float), (3,)),
                np.broadcast_to(np.asarray(self.C_R, dtype=float), (3,)))

    @property
    def translation(self) -> np.ndarray:
        """The 3x3 translational resistance tensor (diagonal)."""
        return np.diag(self.per_axis()[0])

    @property
    def rotation(self) -> np.ndarray:
        """The 3x3 rotational resistance tensor (diagonal)."""
        return np.diag(self.per_axis()[1])

    @property
    def coupling(self) -> np.ndarray:
        """The 3x3 translation-rotation coupling :math:`B` (zero unless ``C_C`` is given)."""
        return np.zeros((3, 3)) if self.C_C is None else np.array(self.C_C, dtype=float)

    @property
    def coupled(self) -> bool:
        """Whether the body couples translation and rotation (a nonzero ``C_C``)."""
        return bool(np.any(self.coupling != 0.0))

    @property
    def resistance(self) -> np.ndarray:
        """The symmetric 6x6 body resistance, (force, torque) per (U, Omega)."""
        B = self.coupling
        return np.block([[self.translation, B], [B.T, self.rotation]])


@dataclass(frozen=True)
class FlagellumConstants:
    r"""The seven flagellum-frame constants of eq:90a1.

    Parameters
    ----------
    k_C, K_C : float
        Transverse and axial translational resistance, :math:`\int C\,ds` (< 0).
    k_T, K_T : float
        Off-diagonal transverse coupling and axial propulsion coefficient of
        :math:`K_{TF}^{(0)}`.  ``K_T`` is the force along the axis per unit rotation
        rate; the paper takes ``K_T < 0`` so that a positive rotation rate pushes the
        flagellum towards the body (pusher), but either sign is accepted.
    k_D : float
        Diagonal (chiral) part of :math:`K_{TF}^{(0)}`; zero for a rod (Section 5).
    k_F, K_F : float
        Transverse and axial rotational resistance about the base,
        :math:`\int \tilde A^T C \tilde A\,ds`.  ``k_F < 0``; ``K_F <= 0``, where
        ``K_F = 0`` is the active-rod idealisation (no drag for spinning about the axis).

    Raises
    ------
    ParameterError
        If a value is not finite, has the wrong sign, or if the flagellum's 6x6
        resistance in its own frame,
        :math:`\begin{pmatrix}K_C^{(0)} & K_{TF}^{(0)}\\ K_{TF}^{(0)T} &
        K_{FF}^{(0)}\end{pmatrix}`, is not negative definite.  With ``K_F = 0`` the spin is
        prescribed rather than resisted and the check applies to the 5x5 block without the spin.
    """

    k_C: float
    K_C: float
    k_T: float
    K_T: float
    k_D: float
    k_F: float
    K_F: float

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            require_finite(f.name, value)
            object.__setattr__(self, f.name, float(value))
        require_negative("k_C", self.k_C)
        require_negative("K_C", self.K_C)
        require_negative("k_F", self.k_F)
        require_nonpositive("K_F", self.K_F)
        res = self.resistance
        keep = [0, 1, 2, 3, 4, 5] if self.K_F < 0 else [0, 1, 2, 3, 4]
        sub = res[np.ix_(keep, keep)]
        worst = float(np.linalg.eigvalsh(sub).max())
        if not worst < 0:
            raise ParameterError(
                "the flagellum's resistance matrix [[K_C, K_TF], [K_TF^T, K_FF]] must be "
                f"negative definite (largest eigenvalue {worst:.6g} must be < 0); check "
                "k_T^2 + k_D^2 < k_C*k_F"
                + (" and K_T^2 < K_C*K_F" if self.K_F < 0 else "")
                + f": got {self}"
            )

    @property
    def K_C0(self) -> np.ndarray:
        """:math:`K_C^{(0)}` (eq:90a1)."""
        return np.diag([self.k_C, self.k_C, self.K_C])

    @property
    def K_TF0(self) -> np.ndarray:
        """:math:`K_{TF}^{(0)}` (eq:90a1)."""
        return np.array(
            [[self.k_D, self.k_T, 0.0], [-self.k_T, self.k_D, 0.0], [0.0, 0.0, self.K_T]]
        )

    @property
    def K_FF0(self) -> np.ndarray:
        """:math:`K_{FF}^{(0)}` (eq:90a1)."""
        return np.diag([self.k_F, self.k_F, self.K_F])

    @property
    def resistance(self) -> np.ndarray:
        """The symmetric 6x6 flagellum-frame resistance (force, torque about base)."""
        top = np.hstack([self.K_C0, self.K_TF0])
        bottom = np.hstack([self.K_TF0.T, self.K_FF0])
        return np.vstack([top, bottom])

    @classmethod
    def from_tensors(
        cls, K_C0: np.ndarray, K_TF0: np.ndarray, K_FF0: np.ndarray, *, atol: float = 1e-9
    ) -> FlagellumConstants:
        """Read the constants off axisymmetric flagellum-frame tensors.

        The tensors must already have the form of eq:52a-eq:52b (use
        :func:`nflag.model.rft.rotation_average` first for a helix); entries that would
        violate it by more than ``atol`` relative to the tensor's norm raise.
        """
        K_C0, K_TF0, K_FF0 = (np.asarray(t, dtype=float) for t in (K_C0, K_TF0, K_FF0))
        for name, t, skew_allowed in (("K_C", K_C0, False), ("K_TF", K_TF0, True),
                                      ("K_FF", K_FF0, False)):
            scale = max(float(np.abs(t).max()), 1e-300)
            ideal = np.zeros((3, 3))
            ideal[0, 0] = ideal[1, 1] = 0.5 * (t[0, 0] + t[1, 1])
            if skew_allowed:
                ideal[0, 1] = 0.5 * (t[0, 1] - t[1, 0])
                ideal[1, 0] = -ideal[0, 1]
            ideal[2, 2] = t[2, 2]
            if np.abs(t - ideal).max() > atol * scale:
                raise ParameterError(
                    f"{name} is not axisymmetric about the flagellum axis (eq:52a-b); "
                    "average it over the rotation phase first"
                )
        return cls(
            k_C=K_C0[0, 0],
            K_C=K_C0[2, 2],
            k_T=0.5 * (K_TF0[0, 1] - K_TF0[1, 0]),
            K_T=K_TF0[2, 2],
            k_D=0.5 * (K_TF0[0, 0] + K_TF0[1, 1]),
            k_F=K_FF0[0, 0],
            K_F=K_FF0[2, 2],
        )

    def replace(self, **changes: float) -> FlagellumConstants:
        """A copy with some constants changed (validated again)."""
        values = {f.name: getattr(self, f.name) for f in fields(self)}
        unknown = set(changes) - set(values)
        if unknown:
            raise ParameterError(f"unknown constant(s) {sorted(unknown)}; allowed {sorted(values)}")
        values.update(changes)
        return FlagellumConstants(**values)

    def as_dict(self) -> dict[str, float]:
        """The seven constants by name."""
        return {f.name: getattr(self, f.name) for f in fields(self)}
