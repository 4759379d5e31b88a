r"""The first onset of instability of the regular polygon as the rotation rate grows.

The critical rates of eq:153a-eq:153b are the rates at which an eigenvalue crosses
zero.  In the first-principles model (the translation-rotation couplings
:math:`C_{Cj}` and the chirality :math:`k_D` kept) a block can instead lose stability
through a complex pair crossing the imaginary axis, an oscillatory (Hopf) onset, at a
smaller rate than any zero crossing, or with no real crossing at all.  This module finds
the first onset for :math:`\omega_0 > 0` whatever its kind.

Method.  Each axis block of :mod:`nflag.polygon.symmetry` reduces to a :math:`2\times2` system
:math:`d(\tilde\theta_j, \tilde\phi_j)/dt = J_j(\omega_0)(\tilde\theta_j, \tilde\phi_j)`
whose matrix is affine in the drive, :math:`J_j = \kappa J_{j\kappa} + \omega_0 J_{j\omega}`
(only the right-hand side of eq:151a-eq:152b depends on :math:`\kappa` and
:math:`\omega_0`, both linearly).  Hence

* :math:`J(\kappa, \omega_0) = \kappa\,J(1, \omega_0/\kappa)`: the onset rate is
  :math:`\kappa` times the onset rate at :math:`\kappa = 1`, and the eigenvalues there are
  :math:`\kappa` times those at :math:`\kappa = 1`.  Everything is computed at
  :math:`\kappa = 1` and scaled, which keeps tiny and huge :math:`\kappa` exact;
* :math:`\det J_j(\omega_0)` is a quadratic and :math:`\operatorname{tr} J_j(\omega_0)` a
  linear function of :math:`\omega_0`, with coefficients in closed form.  A
  :math:`2\times2` block is stable exactly when :math:`\operatorname{tr} < 0` and
  :math:`\det > 0`; it can only lose stability at a root of the determinant (a real
  eigenvalue through zero: the ``exact`` critical rates of
  :func:`nflag.polygon.closed_form.critical_rates`) or at the root of the trace while the
  determinant is positive (a complex pair :math:`\pm i\sqrt{\det}` on the imaginary
  axis).  The roots are found exactly, so the search covers every :math:`\omega_0 > 0`
  with no upper bound; between consecutive roots the signs are constant and are
  evaluated at the midpoints, where neither polynomial vanishes.

The other :math:`2N - 6` eigenvalues equal :math:`\kappa/k_F < 0` (Theorems 4.1 and 5.1)
and never go unstable; for :math:`N \ge 3` the x and y blocks are identical.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from nflag.constants import BodyDrag, FlagellumConstants
from nflag.polygon.affine import affine_onset, scale_onset
from nflag.polygon.closed_form import critical_rates
from nflag.polygon.symmetry import eig2, reduced_matrices
from nflag.validation import ParameterError, require_body, require_integer, require_positive

__all__ = ["BLOCK_RATES", "Onset", "first_onset"]

#: The two critical rates of each block (eq:153a-eq:153b), named as in
#: :data:`nflag.polygon.closed_form.RATE_NAMES`, in the order of
#: :data:`nflag.polygon.symmetry.BRANCHES`.
BLOCK_RATES = {"in-plane": ("omega0T", "omega0R3"), "normal": ("omega0R", "omega0T3")}
_AXIS = {"in-plane": "y", "normal": "z"}

#: How the search is bounded, stated in every result.
SEARCH = ("every omega0 > 0: each 2x2 block is affine in omega0, so the roots of its "
          "determinant and trace are found exactly (no upper bound)")


@dataclass(frozen=True)
class Onset:
    r"""The first loss of stability for :math:`\omega_0 > 0`.

    Attributes
    ----------
    omega0 : float or None
        The smallest :math:`\omega_0 > 0` at which an eigenvalue enters
        :math:`\operatorname{Re}\lambda > 0` (same units as :math:`\kappa`'s rate:
        rad per time unit); ``None`` when the polygon is stable for every
        :math:`\omega_0 > 0` (:data:`SEARCH`).
    kind : {"real", "oscillatory"} or None
        A real eigenvalue through zero, or a complex pair through the imaginary axis.
    frequency : float or None
        :math:`|\operatorname{Im}\lambda|` at the onset (0 for a real onset), rad per
        time unit.
    block : {"in-plane", "normal"} or None
        The block that goes unstable: rigid-body motion in the plane of the flagella
        (x, y) or about the normal (z).
    branch : str or None
        For a real onset, the critical rate it is (``"omega0T"``, ``"omega0R3"``,
        ``"omega0R"`` or ``"omega0T3"``); for an oscillatory onset the block's two rates
        joined by ``"/"``, since the complex pair belongs to both branches.
    eigenvalue_branch : str or None
        The paper's name of the eigenvalue that crosses for a real onset (``A_T``,
        ``A_R3``, ``A_R``, ``A_T3``), else ``None``.
    """

    omega0: float | None
    kind: Literal["real", "oscillatory"] | None
    frequency: float | None
    block: Literal["in-plane", "normal"] | None
    branch: str | None
    eigenvalue_branch: str | None
    search: str = SEARCH

    @classmethod
    def real_crossing(cls, rate_name: str, omega0: float, search: str = SEARCH) -> Onset:
        """The onset that is the real critical rate ``rate_name`` (e.g. ``"omega0T3"``)."""
        block = next(b for b, names in BLOCK_RATES.items() if rate_name in names)
        return cls(omega0, "real", 0.0, block, rate_name,
                   "A_" + rate_name.removeprefix("omega0"), search)

    @classmethod
    def none(cls, search: str = SEARCH) -> Onset:
        """No onset for any omega0 > 0."""
        return cls(None, None, None, None, None, None, search)

    def as_dict(self) -> dict[str, Any]:
        """The JSON fields of ``nflag critical``: ``onset_omega0``, ``onset_kind``, ..."""
        return {"onset_omega0": self.omega0, "onset_kind": self.kind,
                "onset_frequency": self.frequency, "onset_block": self.block,
                "onset_branch": self.branch, "onset_search": self.search}


def first_onset(
    N: int,
    flagellum: FlagellumConstants | Mapping[str, Any],
    kappa: float,
    body: BodyDrag | None = None,
) -> Onset:
    r"""The first onset of instability of the regular N-polygon for :math:`\omega_0 > 0`.

    Parameters
    ----------
    N : int
        Number of flagella, :math:`N \ge 2`.
    flagellum : FlagellumConstants or mapping
        The constants of eq:90a1 (validated as :class:`FlagellumConstants`).
    kappa : float
        Hook stiffness, :math:`\kappa > 0`.
    body : BodyDrag, optional
        Body drag (default: the unit sphere, :math:`C_D = -6\pi`, :math:`C_R = -8\pi`).

    Returns
    -------
    Onset
        The smallest :math:`\omega_0 > 0` at which an eigenvalue of the first-principles
        linearisation enters :math:`\operatorname{Re}\lambda > 0`, its kind (real or
        oscillatory), the imaginary part there and the block and branch (module
        docstring for the method).

    Raises
    ------
    ParameterError
        For invalid input, or when the onset rate or frequency is not representable as
        a float for this ``kappa`` (overflow).
    """
    N = require_integer("N", N, 2)
    if not isinstance(flagellum, FlagellumConstants):
        try:
            flagellum = FlagellumConstants(**dict(flagellum))
        except TypeError as exc:
            raise ParameterError(f"flagellum must name the seven constants of eq:90a1 "
                                 f"(k_C, K_C, k_T, K_T, k_D, k_F, K_F): {exc}") from None
    kappa = float(require_positive("kappa", kappa))
    body = require_body(body)
    # Blocks at kappa = 1 (the exact scaling of the module docstring).
    J0 = reduced_matrices(N, flagellum, 1.0, 0.0, body)
    J1 = {axis: m - J0[axis] for axis, m in reduced_matrices(N, flagellum, 1.0, 1.0, body).items()}
    best: tuple[float, str, float, str] | None = None
    for block, axis in _AXIS.items():
        found = affine_onset(J0[axis], J1[axis])
        if bool(found.undriven):
            # With K_F = 0 the validation admits any K_T (the spin is prescribed), but the
            # couplings C_Cj = sum K_T cos^2 Theta of the first-principles matrix then
            # make the passive cell's resistance indefinite.
            rate = float(np.linalg.eigvals(J0[axis]).real.max())
            hint = (f"with K_F = 0 the translation-rotation couplings C_Cj of the axial "
                    f"propulsion K_T = {flagellum.K_T:g} (kept in the first-principles "
                    "matrix) are not dissipated; reduce |K_T|, give K_F < 0 "
                    "with K_T^2 < K_C K_F, or use the paper's model (--model paper), "
                    "which drops them"
                    if flagellum.K_F == 0.0 else
                    "the resistance constants are not dissipative (check their signs)")
            raise ParameterError(
                f"no onset for omega0 > 0: the {block} block is already unstable at "
                f"omega0 = 0 (growth rate {kappa * rate:.6g} > 0); {hint}")
        w = float(found.drive)
        if math.isfinite(w) and (best is None or w < best[0]):
            kind = "oscillatory" if bool(found.oscillatory) else "real"
            best = (w, kind, float(found.frequency), block)
    if best is None:
        return Onset.none()
    w1, kind, freq1, block = best
    omega0 = float(scale_onset(kappa, w1, "the onset rate"))
    frequency = float(scale_onset(kappa, freq1, "the onset frequency"))
    names = BLOCK_RATES[block]
    if kind == "oscillatory":
        return Onset(omega0, kind, frequency, block, "/".join(names), None)
    # Name it by the exact critical rate (a root of the same determinant, found
    # independently as an eigenvalue of kappa G'^-1 M L^-1) that it equals.  That route
    # inverts the hook-row coupling L, singular when k_T (k_T + k_F) + k_D^2 = 0; the
    # determinant used here is not, and then the zero eigenvalue of the block at the
    # onset is named in eig2 order instead (nflag.polygon.symmetry.BRANCHES).
    try:
        rates = critical_rates(N, flagellum, 1.0, body, model="exact")
    except ParameterError:
        axis = _AXIS[block]
        values = np.array(eig2((J0[axis] + w1 * J1[axis])[None]), dtype=complex)[:, 0]
        name = names[int(np.argmin(np.abs(values)))]
    else:
        name = min(names, key=lambda n: abs(complex(np.asarray(rates[n])) - w1))
    return Onset.real_crossing(name, omega0)
