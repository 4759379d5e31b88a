r"""One parameter object for "a regular-polygon cell", shared by both routes.

A :class:`PolygonCell` holds what every question about the regular N-polygon of
Section 2C takes: the number of flagella :math:`N`, the seven flagellum constants of
eq:90a1, the hook stiffness :math:`\kappa`, the body drag and (optionally) the drive,
a rotation rate :math:`\omega_0` (Sections 2-5) or a motor torque :math:`M_0`
(Appendix B).  It is validated once, at construction, and each route is one method:

* first principles (:mod:`nflag.model`): :meth:`PolygonCell.cell`,
  :meth:`~PolygonCell.jacobian`, :meth:`~PolygonCell.modes`;
* the analytic polygon (:mod:`nflag.polygon`): :meth:`~PolygonCell.reduced_matrices`,
  :meth:`~PolygonCell.labelled_spectrum`, :meth:`~PolygonCell.growth_rates`,
  :meth:`~PolygonCell.critical_rates`, :meth:`~PolygonCell.onset_rates`,
  :meth:`~PolygonCell.first_onset`.

The functions of those modules that broadcast over grids keep their signatures
``(N, flagellum, kappa, omega0, body)``; the methods call them, so the two spellings
give the same numbers (the tests check it).  The questions that are asked of one cell
at a time take a :class:`PolygonCell` itself: the chirality expansion
(:func:`nflag.polygon.perturbation.first_order`) and the dense check of the torque
onset (:func:`nflag.polygon.torque.critical_torque`).  The routes are imported on
first use: this module depends only on :mod:`nflag.constants` and
:mod:`nflag.validation`, as the routes do.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any, Literal

import numpy as np

from nflag.constants import BodyDrag, FlagellumConstants, TorqueModel, require_torque_model
from nflag.validation import (
    ParameterError,
    require_body,
    require_flagellum,
    require_integer,
    require_positive_scalar,
    require_real_scalar,
)

if TYPE_CHECKING:
    from nflag.model.cell import Cell
    from nflag.model.modes import Mode
    from nflag.polygon.onset import Onset

__all__ = ["PolygonCell"]


@dataclass(frozen=True)
class PolygonCell:
    r"""The regular-polygon cell of Section 2C: identical flagella normal to a sphere.

    Parameters
    ----------
    N : int
        Number of flagella, :math:`N \ge 2`.
    flagellum : FlagellumConstants or mapping of str to float
        The seven constants :math:`k_C, K_C, k_T, K_T, k_D, k_F, K_F` of eq:90a1
        (nondimensional, :math:`R = \mu = 1`), shared by every flagellum.
    kappa : float
        Hook stiffness :math:`\kappa > 0`, the same for every hook.
    omega0 : float or None, optional
        Signed flagellar rotation rate :math:`\omega_0` (a rotation drive).
    M0 : float or None, optional
        Signed motor torque :math:`M_0` (a torque drive, Appendix B).  At most one of
        ``omega0`` and ``M0``; neither is a cell without a drive, enough for the
        critical rates and onsets (which find the drive).
    body : BodyDrag or None, optional
        Body drag :math:`C_D, C_R`; ``None`` (default) is the Stokes sphere of unit
        radius, :math:`C_D = -6\pi`, :math:`C_R = -8\pi`.
    torque_model : {"axis", "normal"}, optional
        Direction of the motor torque for ``M0`` (models (i) and (ii) of Appendix B).

    Raises
    ------
    ParameterError
        Naming the parameter and its allowed range, for any value out of range, or
        when both drives are given.

    Examples
    --------
    >>> from nflag import FlagellumConstants
    >>> f = FlagellumConstants(k_C=-27.5, K_C=-19.5, k_T=-119.7, K_T=-1.08,
    ...                        k_D=0.54, k_F=-694.9, K_F=-1.04)
    >>> cell = PolygonCell(5, f, kappa=5.0, omega0=3.4)
    >>> len(cell.labelled_spectrum()) == 2 * cell.N
    True
    """

    N: int
    flagellum: FlagellumConstants
    kappa: float
    omega0: float | None = None
    M0: float | None = None
    body: BodyDrag = field(default_factory=BodyDrag)
    torque_model: TorqueModel = "axis"

    def __post_init__(self) -> None:
        values: dict[str, Any] = {
            "N": require_integer("N", self.N, 2),
            "flagellum": require_flagellum(self.flagellum),
            "kappa": float(require_positive_scalar("kappa", self.kappa)),
            "body": require_body(self.body),
        }
        if self.omega0 is not None and self.M0 is not None:
            raise ParameterError("give at most one of omega0 (rotation drive) and M0 "
                                 "(torque drive), got both")
        for name in ("omega0", "M0"):
            if getattr(self, name) is not None:
                values[name] = require_real_scalar(name, getattr(self, name))
        require_torque_model(self.torque_model, "torque model (torque_model)")
        for name, value in values.items():
            object.__setattr__(self, name, value)

    # ----------------------------------------------------------------------------------
    # the drive

    def with_drive(self, *, omega0: float | None = None, M0: float | None = None) -> PolygonCell:
        r"""The same cell with another drive (exactly one of ``omega0``, ``M0``).

        Parameters
        ----------
        omega0 : float or None, optional
            A rotation drive: the signed flagellar rotation rate :math:`\omega_0`
            relative to the body (nondimensional).
        M0 : float or None, optional
            A torque drive: the signed motor torque :math:`M_0` (Appendix B; its
            direction is this cell's ``torque_model``).

        Returns
        -------
        PolygonCell
            A new cell with the other parameters unchanged and the old drive dropped,
            validated again (:func:`dataclasses.replace`).

        Raises
        ------
        ParameterError
            Unless exactly one of ``omega0`` and ``M0`` is given, or if it is not one
            finite real number.
        """
        if (omega0 is None) == (M0 is None):
            raise ParameterError("give exactly one of omega0 (rotation drive) or M0 "
                                 "(torque drive)")
        return replace(self, omega0=omega0, M0=M0)

    def rotation_rate(self, what: str) -> float:
        r"""The rotation drive :math:`\omega_0`, for a question that needs one.

        Parameters
        ----------
        what : str
            What needs the rate, for the message (e.g. ``"the growth rates"``).

        Returns
        -------
        float
            The signed rotation rate :math:`\omega_0`.

        Raises
        ------
        ParameterError
            If the cell has no rotation drive (none, or a torque drive ``M0``).
        """
        if self.omega0 is None:
            raise ParameterError(f"{what} needs a rotation drive: give omega0 (a real rate)"
                                 + (", not M0" if self.M0 is not None else ""))
        return self.omega0

    # ----------------------------------------------------------------------------------
    # first principles (nflag.model)

    def cell(self) -> Cell:
        """The first-principles :class:`~nflag.model.cell.Cell` at rest
        (:meth:`~nflag.model.cell.Cell.polygon`); needs a drive.

        Returns
        -------
        Cell
            The cell of Section 2C at its rest configuration: ``N`` identical flagella
            normal to the unit sphere at the vertices of the regular polygon, with this
            cell's constants, hooks, body drag and drive (``omega0``, or ``M0`` with
            ``torque_model``).

        Raises
        ------
        ParameterError
            If the cell has no drive.
        """
        from nflag.model.cell import Cell

        if self.omega0 is None and self.M0 is None:
            raise ParameterError("the cell needs a drive: give omega0 (rotation) or M0 "
                                 "(torque)")
        return Cell.polygon(self.N, self.flagellum, self.kappa, omega0=self.omega0,
                            M0=self.M0, torque_model=self.torque_model, body=self.body)

    def jacobian(self) -> np.ndarray:
        r"""The dense :math:`2N\times 2N` Jacobian (:func:`nflag.model.linear.jacobian`).

        Returns
        -------
        numpy.ndarray, shape (2N, 2N)
            :math:`J = \partial(\dot\theta, \dot\phi)/\partial(\theta, \phi)` at rest,
            rows and columns ordered :math:`(\theta_1..\theta_N, \phi_1..\phi_N)` as in
            eq:90c; its eigenvalues are the growth rates (nondimensional, inverse time
            in the unit of the drive).  Rotation or torque drive alike.

        Raises
        ------
        ParameterError
            If the cell has no drive, or its rest configuration is not an equilibrium.
        """
        from nflag.model.linear import jacobian

        return jacobian(self.cell())

    def modes(self) -> list[Mode]:
        r"""Every eigenmode of the dense linearisation (:mod:`nflag.model.modes`), sorted by
        decreasing real part; a rotation drive's modes carry the paper's branch names
        (:meth:`labelled_spectrum`), a torque drive's do not.

        Returns
        -------
        list of Mode
            :math:`2N` :class:`~nflag.model.modes.Mode`, by decreasing real part of the
            eigenvalue (then imaginary part), each with its angle pattern, the
            body-frame :math:`U, \Omega` it drives, ``kind`` and ``axis``; ``label`` is
            the branch name (``"A_T"``, ..., ``"kappa/k_F"``) for a rotation drive and
            ``None`` for a torque drive (:func:`~nflag.model.modes.cell_modes`).

        Raises
        ------
        ParameterError
            If the cell has no drive.
        """
        from nflag.model import linear, modes

        if self.M0 is not None:
            return modes.cell_modes(self.cell())
        return modes.modes(linear.linear_system(self.cell()), labels=self.labelled_spectrum())

    # ----------------------------------------------------------------------------------
    # the analytic polygon (nflag.polygon)

    def reduced_matrices(self, *, couplings: bool = True) -> dict[str, np.ndarray]:
        r"""The three 2x2 axis blocks (:func:`nflag.polygon.symmetry.reduced_matrices`).

        Parameters
        ----------
        couplings : bool, optional
            Keep the translation-rotation couplings :math:`C_{C1}, C_{C2}, C_{C3}`
            (default); ``False`` drops them, as eq:75 does.

        Returns
        -------
        dict of str to numpy.ndarray
            For each axis ``"x"``, ``"y"``, ``"z"`` the matrix :math:`J_j`, shape
            (2, 2), of :math:`d(\tilde\theta_j, \tilde\phi_j)/dt = J_j(\tilde\theta_j,
            \tilde\phi_j)` (rates in the inverse time unit of :math:`\kappa` and
            :math:`\omega_0`).

        Raises
        ------
        ParameterError
            Without a rotation drive ``omega0``.
        """
        from nflag.polygon.symmetry import reduced_matrices

        return reduced_matrices(self.N, self.flagellum, self.kappa,
                                self.rotation_rate("the reduced matrices"), self.body,
                                couplings=couplings)

    def labelled_spectrum(self) -> list[tuple[complex, str, str | None]]:
        r"""The O(N) spectrum with branch names
        (:func:`nflag.polygon.symmetry.labelled_spectrum`).

        Returns
        -------
        list of tuple of (complex, str, str or None)
            The :math:`2N` eigenvalues as ``(eigenvalue, name, axis)``, by decreasing
            real part (then imaginary part): six (four for N = 2) from the axis blocks
            of :meth:`reduced_matrices`, named ``A_T``, ``A_R3``, ``A_T3`` or ``A_R``
            with their axis ``"x"``, ``"y"`` or ``"z"``, the others
            :math:`\kappa/k_F`, named ``"kappa/k_F"`` with axis ``None``.

        Raises
        ------
        ParameterError
            Without a rotation drive ``omega0``.
        """
        from nflag.polygon.symmetry import labelled_spectrum

        return labelled_spectrum(self.N, self.flagellum, self.kappa,
                                 self.rotation_rate("the structured spectrum"), self.body)

    def growth_rates(self) -> dict[str, np.ndarray]:
        r"""The paper's growth rates (:func:`nflag.polygon.closed_form.growth_rates`).

        Returns
        -------
        dict of str to numpy.float64
            The closed forms at this cell's :math:`\omega_0` (no :math:`C_{Cj}`, no
            :math:`k_D`): the rates ``A_T``, ``A_R3``, ``A_T3``, ``A_R``, the couplings
            ``A_TR3`` and ``A_RT3``, and the determinants ``Delta_T``, ``Delta_R3``,
            ``Delta_T3``, ``Delta_R``; scalars, rates in the inverse time unit of
            :math:`\kappa` and :math:`\omega_0`.

        Raises
        ------
        ParameterError
            Without a rotation drive ``omega0``.
        """
        from nflag.polygon.closed_form import growth_rates

        return growth_rates(self.N, self.flagellum, self.kappa,
                            self.rotation_rate("the growth rates"), self.body)

    def critical_rates(self, *, model: Literal["paper", "exact"] = "paper") -> dict[str, Any]:
        r"""The four critical rotation rates (:func:`nflag.polygon.closed_form.critical_rates`);
        the drive, if any, is not used.

        Parameters
        ----------
        model : {"paper", "exact"}, optional
            The paper's closed forms eq:153a, eq:153b (default) or the crossings of the
            first-principles blocks.

        Returns
        -------
        dict of str to numpy scalar or 0-d numpy.ndarray
            ``omega0T``, ``omega0T3``, ``omega0R``, ``omega0R3``: the signed critical
            :math:`\omega_0` of each branch (nondimensional, the time unit of
            :math:`\kappa`); real for ``"paper"``, possibly complex for ``"exact"``.

        Raises
        ------
        ParameterError
            If ``model`` is unknown or a result is not finite.
        """
        from nflag.polygon.closed_form import critical_rates

        return critical_rates(self.N, self.flagellum, self.kappa, self.body, model=model)

    def onset_rates(self) -> dict[str, np.ndarray]:
        r"""Each axis block's onset (:func:`nflag.polygon.closed_form.onset_rates`).

        Returns
        -------
        dict of str to numpy scalar or 0-d numpy.ndarray
            ``in_plane`` and ``normal``: the signed rate :math:`\omega_0` at which that
            block of the first-principles model first loses stability (``inf`` if it
            never does, 0 if it is unstable without a drive); ``in_plane_oscillatory``
            and ``normal_oscillatory``: booleans, whether through a complex pair.  The
            drive, if any, is not used.
        """
        from nflag.polygon.closed_form import onset_rates

        return onset_rates(self.N, self.flagellum, self.kappa, self.body)

    def first_onset(self) -> Onset:
        r"""The first onset for omega0 > 0 (:func:`nflag.polygon.onset.first_onset`).

        Returns
        -------
        Onset
            The smallest :math:`\omega_0 > 0` at which an eigenvalue of the
            first-principles linearisation enters :math:`\operatorname{Re}\lambda > 0`
            (``None`` if there is none), with its kind (``"real"`` or
            ``"oscillatory"``), frequency, block and branch
            (:class:`~nflag.polygon.onset.Onset`).  The drive, if any, is not used.
        """
        from nflag.polygon.onset import first_onset

        return first_onset(self.N, self.flagellum, self.kappa, self.body)
