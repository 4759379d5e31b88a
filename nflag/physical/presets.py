"""Named dimensional parameter sets for *E. coli*, each value with its source.

A :class:`Preset` holds SI values (:class:`Value`), each tagged with where it comes
from and with a status:

* ``"measured"``: an experimental value from the cited work;
* ``"estimate"``: a literature or order-of-magnitude estimate (not a direct measurement
  of this quantity), e.g. the paper's choices in its Discussion;
* ``"derived"``: computed here from other values of the preset by the stated formula;
* ``"assumption"``: a modelling choice that nobody measured (e.g. :math:`K_F = 0`).

:meth:`Preset.nondimensional` converts to the engine's units (:mod:`nflag.physical.units`,
:math:`R = \\mu = 1`, time unit 1 s) and returns the number of flagella, the validated
:class:`~nflag.constants.FlagellumConstants`, the :class:`~nflag.constants.BodyDrag` and
:math:`\\kappa`.

Presets
-------
``ecoli-paper``
    The Discussion's estimate (search "Using typical parameter values for"):
    :math:`R = 1\\,\\mu m`, :math:`L = 10\\,\\mu m`, :math:`N = 4`, :math:`\\mu = 10^{-3}` Pa s,
    :math:`\\kappa = 5\\times10^{-21}` N m, :math:`|K_T| = 7.0\\times10^{-16}` N s, rod-like
    RFT of Section 3A with :math:`C_n' = -4\\pi\\mu c'`, :math:`c' = 0.13`:
    :math:`k_C = C_n'L`, :math:`k_T = C_n'L^2/2`, :math:`k_F = C_n'L^3/3`.  The printed
    frequencies :math:`\\nu_{0T} \\approx 0.36`, :math:`\\nu_{0T3} \\approx 0.29`,
    :math:`\\nu_{0R} \\approx 1.33`, :math:`\\nu_{0R3} \\approx 1.34` Hz (eq:153a, eq:153b)
    are reproduced only with no axial drag, :math:`K_C = 0`, which the paper does not
    state: :math:`K_C` enters :math:`C_{D1} = C_D + (N/2)(K_C + k_C)` (eq:96b), and
    :math:`K_C = \\gamma k_C` with :math:`\\gamma = 0.7` gives :math:`\\nu_{0T} = 0.52` Hz.
``ecoli-complete``
    The same cell with the physics the estimate leaves out: :math:`K_C = \\gamma C_n' L`
    (:math:`\\gamma = 0.7`), :math:`K_F` from RFT of the normal *E. coli* helix, and the
    chiral constant :math:`k_D = -K_T/2`, which RFT imposes exactly (see
    :func:`rft_trace_identity`).
``ecoli-rft``
    Every flagellum constant, :math:`K_T` included, from RFT of the helix with
    Lighthill's coefficients: no measured propulsion enters.

Representing :math:`K_C = 0`
----------------------------
:class:`~nflag.constants.FlagellumConstants` requires a strictly negative definite
resistance, hence :math:`K_C < 0`.  ``ecoli-paper`` stores the paper's idealisation
:math:`K_C = 0` in its SI values unchanged; :meth:`Preset.nondimensional` passes the
engine :math:`K_C = -\\epsilon|k_C|` with :data:`K_C_REGULARISATION` :math:`\\epsilon =
10^{-12}` and says so in :attr:`Nondimensional.regularised`.  :math:`K_C` enters the
regular-polygon problem only through :math:`C_{D1}, C_{D2}` (eq:96b) next to the body's
:math:`C_D`, so every critical rate and eigenvalue moves by a relative amount below
:math:`\\epsilon (N/2)|k_C|/|C_{D1}| < \\epsilon`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from functools import cache
from typing import Any, Literal

import numpy as np

from nflag.constants import BodyDrag, FlagellumConstants
from nflag.model.rft import DragCoefficients, flagellum_constants, helix
from nflag.physical.units import (
    DIMENSIONLESS,
    QUANTITIES,
    Scales,
    body_from_si,
    frequency_from_rate,
    parse_unit,
    stokes_sphere_si,
    to_nondimensional,
    to_si,
)
from nflag.polygon import closed_form
from nflag.validation import ParameterError, require_integer

__all__ = [
    "FLAGELLUM_SYMBOLS",
    "K_C_REGULARISATION",
    "PRINTED_FREQUENCIES",
    "Nondimensional",
    "Preset",
    "Value",
    "get",
    "names",
    "rft_trace_identity",
]

Status = Literal["measured", "estimate", "derived", "assumption"]
STATUSES: tuple[Status, ...] = ("measured", "estimate", "derived", "assumption")

#: Relative size of the axial drag passed to the engine for the idealisation K_C = 0.
K_C_REGULARISATION = 1e-12

FLAGELLUM_SYMBOLS = ("k_C", "K_C", "k_T", "K_T", "k_D", "k_F", "K_F")

#: The frequencies printed in the Discussion (Hz), for N = 4.
PRINTED_FREQUENCIES: Mapping[str, float] = {
    "nu0T": 0.36, "nu0T3": 0.29, "nu0R": 1.33, "nu0R3": 1.34,
}

# Which quantity of nflag.physical.units each preset symbol is (for its unit check); symbols not
# listed are dimensionless.
_KIND = {
    "R": "length", "L": "length", "pitch": "length", "helix_radius": "length",
    "filament_radius": "length", "mu": "viscosity", "C_n": "C_n", "C_t": "C_t",
    "C_D": "C_D", "C_R": "C_R", "kappa": "kappa",
    **{s: s for s in FLAGELLUM_SYMBOLS},
}

# Short citations, used in the sources below.
RILEY = "Riley, Das & Lauga, Sci. Rep. (2018)"
SON = "Son, Guasto & Stocker, Nat. Phys. (2013)"
LAUGA_POWERS = "Lauga & Powers, Rep. Prog. Phys. (2009)"
CHATTOPADHYAY = "Chattopadhyay, Moldovan, Yeung & Wu, PNAS (2006)"
SPAGNOLIE = "Spagnolie & Lauga, Phys. Fluids (2011)"
TURNER = "Turner, Ryu & Berg, J. Bacteriol. (2000)"
DARNTON = "Darnton, Turner, Rojevsky & Berg, J. Bacteriol. (2007)"
LIGHTHILL = "Lighthill, SIAM Rev. (1976)"
PAPER = "Ishimoto & Lauga, The N-flagella problem"


@dataclass(frozen=True)
class Value:
    """One dimensional value of a preset.

    Parameters
    ----------
    symbol : str
        Name (``"kappa"``, ``"k_T"``, ``"R"``, ...).
    value : float
        The value in the SI unit ``unit``.
    unit : str
        SI unit (``"1"`` if dimensionless); checked against the quantity's dimension.
    status : {"measured", "estimate", "derived", "assumption"}
    source : str
        Citation, or the formula it is derived by.
    """

    symbol: str
    value: float
    unit: str
    status: Status
    source: str

    def __post_init__(self) -> None:
        if not math.isfinite(self.value):
            raise ParameterError(f"preset value {self.symbol} must be finite, got {self.value!r}")
        if self.status not in STATUSES:
            raise ParameterError(f"status of {self.symbol} must be one of {STATUSES}")
        factor, dim = parse_unit(self.unit)
        kind = _KIND.get(self.symbol)
        expected = DIMENSIONLESS if kind is None else QUANTITIES[kind].dimension
        if dim != expected or factor != 1.0:
            raise ParameterError(
                f"preset value {self.symbol} must be given in SI with dimension {expected}, "
                f"got unit {self.unit!r}"
            )
        object.__setattr__(self, "value", float(self.value))


@dataclass(frozen=True)
class Nondimensional:
    """A preset in the engine's units (:math:`R = \\mu = 1`, time unit 1 s).

    ``regularised`` names the constants that were idealised to zero in the preset but
    passed to the engine as a vanishing negative value (module docstring).
    """

    N: int
    flagellum: FlagellumConstants
    body: BodyDrag
    kappa: float
    scales: Scales
    regularised: tuple[str, ...] = ()


@dataclass(frozen=True)
class Preset:
    """A named, sourced set of dimensional parameters (module docstring).

    ``values`` must contain ``R``, ``mu``, ``kappa``, ``C_D``, ``C_R`` and the seven
    constants of eq:90a1; other entries document how those were obtained.
    ``printed`` holds the frequencies the paper prints for this parameter set, if any.
    """

    name: str
    description: str
    N: int
    values: tuple[Value, ...]
    assumptions: tuple[str, ...]
    printed: Mapping[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        require_integer("N", self.N, 2)
        symbols = [v.symbol for v in self.values]
        duplicated = sorted({s for s in symbols if symbols.count(s) > 1})
        if duplicated:
            raise ParameterError(f"preset {self.name}: duplicated values {duplicated}")
        missing = [s for s in ("R", "mu", "kappa", "C_D", "C_R", *FLAGELLUM_SYMBOLS)
                   if s not in symbols]
        if missing:
            raise ParameterError(f"preset {self.name}: missing values {missing}")

    def value(self, symbol: str) -> float:
        """The SI value of ``symbol``."""
        return self.entry(symbol).value

    def entry(self, symbol: str) -> Value:
        """The :class:`Value` record (value, unit, status, source) of ``symbol``."""
        for v in self.values:
            if v.symbol == symbol:
                return v
        raise ParameterError(
            f"preset {self.name} has no value {symbol!r}; it has "
            f"{', '.join(v.symbol for v in self.values)}"
        )

    @property
    def scales(self) -> Scales:
        """Length :math:`R`, viscosity :math:`\\mu`, time 1 s."""
        return Scales(length=self.value("R"), viscosity=self.value("mu"))

    def nondimensional(self) -> Nondimensional:
        """N, the nondimensional flagellum constants, body drag and :math:`\\kappa`.

        A zero axial drag :math:`K_C` (an idealisation the engine's validation does not
        admit) is passed as :math:`-\\epsilon|k_C|`, :math:`\\epsilon` =
        :data:`K_C_REGULARISATION`, and reported in ``regularised``.
        """
        s = self.scales
        nd = {n: to_nondimensional(n, self.value(n), s) for n in FLAGELLUM_SYMBOLS}
        regularised: tuple[str, ...] = ()
        if nd["K_C"] == 0.0:
            nd["K_C"] = -K_C_REGULARISATION * abs(nd["k_C"])
            regularised = ("K_C",)
        return Nondimensional(
            N=self.N,
            flagellum=FlagellumConstants(**nd),
            body=body_from_si(self.value("C_D"), self.value("C_R"), s),
            kappa=to_nondimensional("kappa", self.value("kappa"), s),
            scales=s,
            regularised=regularised,
        )

    def critical_frequencies(
        self, model: Literal["paper", "exact"] = "paper", N: int | None = None
    ) -> dict[str, float]:
        """Critical rotation frequencies :math:`\\nu_0 = \\omega_0/2\\pi` in Hz (eq:153a, eq:153b).

        Keys ``nu0T, nu0T3, nu0R, nu0R3``.  Raises if a rate is complex (``model="exact"``
        with no real crossing) rather than returning NaN.
        """
        p = self.nondimensional()
        rates = closed_form.critical_rates(p.N if N is None else N, p.flagellum, p.kappa,
                                           p.body, model=model)
        out = {}
        for name, rate in rates.items():
            value = complex(np.asarray(rate))
            if value.imag != 0.0 or not math.isfinite(value.real):
                raise ParameterError(
                    f"preset {self.name}: {name} has no real value ({value}) in model {model!r}"
                )
            out["nu" + name.removeprefix("omega")] = frequency_from_rate(value.real, p.scales)
        return out

    def as_dict(self) -> dict[str, Any]:
        """A JSON-ready description: values with units, status and sources, assumptions."""
        p = self.nondimensional()
        return {
            "name": self.name,
            "description": self.description,
            "N": self.N,
            "values": [
                {"symbol": v.symbol, "value": v.value, "unit": v.unit, "status": v.status,
                 "source": v.source}
                for v in self.values
            ],
            "assumptions": list(self.assumptions),
            "nondimensional": {
                **p.flagellum.as_dict(),
                "C_D": float(np.asarray(p.body.C_D)),
                "C_R": float(np.asarray(p.body.C_R)),
                "kappa": p.kappa,
            },
            "regularised": list(p.regularised),
            "printed_frequencies_Hz": dict(self.printed),
        }


# --------------------------------------------------------------------------------------
# The E. coli presets.

_R, _MU, _N = 1e-6, 1e-3, 4
_L = 10e-6
_KAPPA = 5e-21
_K_T_RILEY = -7.0e-16
_C_PRIME = 0.13
_GAMMA = 0.7
_PITCH, _HELIX_RADIUS, _FILAMENT_RADIUS = 2.22e-6, 0.2e-6, 10e-9

_KAPPA_SOURCE = (
    f"{PAPER}, Discussion: chosen in the range 2.9-8.7e-21 N m estimated from the measured "
    f"hook bending stiffness and length ({SON}; {RILEY})"
)
_K_T_SOURCE = (
    f"{PAPER}, Discussion: |K_T| ~ 7.0e-16 N s from the propulsive force used by {RILEY}; "
    "the sign is the paper's convention K_T k_T > 0, so that omega0 > 0 pushes"
)
_NONDIM_NOTE = "time unit 1 s, so nondimensional rates are rad/s"


def _common() -> list[Value]:
    """R, mu, L, kappa, body drag and the rod-like transverse constants of Section 3A."""
    C_D, C_R = stokes_sphere_si(Scales(_R, _MU))
    C_n = -4.0 * math.pi * _MU * _C_PRIME
    return [
        Value("R", _R, "m", "estimate",
              f"{PAPER}, Discussion: typical E. coli body size ({LAUGA_POWERS}); "
              "the body is modelled as a sphere"),
        Value("mu", _MU, "Pa s", "measured", "viscosity of water near room temperature"),
        Value("L", _L, "m", "estimate",
              f"{PAPER}, Discussion and Section 3A: typical filament length ({LAUGA_POWERS})"),
        Value("kappa", _KAPPA, "N m", "estimate", _KAPPA_SOURCE),
        Value("C_D", C_D, "N s/m", "derived", "Stokes drag of the sphere, -6 pi mu R"),
        Value("C_R", C_R, "N m s", "derived", "Stokes rotational drag of the sphere, -8 pi mu R^3"),
        Value("c_prime", _C_PRIME, "1", "estimate",
              f"{PAPER}, Sections 3A and Discussion: c' ~ 0.13, the helix-averaged (eq:82b) "
              "slender-rod prefactor c = 1/(ln(2L/d) + 1/2) with d ~ 0.02 R"),
        Value("C_n", C_n, "Pa s", "derived", "C_n' = -4 pi mu c' (Section 3A)"),
        Value("k_C", C_n * _L, "N s/m", "derived", "k_C = C_n' L (rod RFT, Section 3A)"),
        Value("k_T", C_n * _L**2 / 2.0, "N s", "derived",
              "k_T = C_n' L^2 / 2 (rod RFT, Section 3A)"),
        Value("k_F", C_n * _L**3 / 3.0, "N m s", "derived",
              "k_F = C_n' L^3 / 3 (rod RFT, Section 3A)"),
    ]


def rft_trace_identity(flagellum: FlagellumConstants) -> float:
    """:math:`2k_D + K_T`, which vanishes for every RFT filament.

    :math:`K_{TF}^{(0)} = \\int C\\cdot\\tilde A\\,ds` (eq:20) with :math:`C` symmetric
    (eq:m01) and :math:`\\tilde A` antisymmetric (eq:m05), so the integrand is traceless
    pointwise; the rotation average keeps the trace, and the trace of the form eq:90a1
    is :math:`2k_D + K_T`.  Hence :math:`k_D = -K_T/2` within RFT.
    """
    return 2.0 * flagellum.k_D + flagellum.K_T


def _helix_angle() -> float:
    return math.atan(2.0 * math.pi * _HELIX_RADIUS / _PITCH)


def _geometry() -> list[Value]:
    return [
        Value("pitch", _PITCH, "m", "measured",
              f"normal E. coli filament: pitch ~ 2.22 um ({TURNER}; {DARNTON})"),
        Value("helix_radius", _HELIX_RADIUS, "m", "measured",
              f"normal E. coli filament: helix diameter ~ 0.4 um ({TURNER}; {DARNTON})"),
        Value("helix_angle", _helix_angle(), "1", "derived",
              "Psi = arctan(2 pi a / pitch) in radians (~29.5 deg; the paper uses ~30 deg, "
              f"{SPAGNOLIE})"),
    ]


@cache
def _ecoli_paper() -> Preset:
    values = _common()
    values += [
        Value("K_C", 0.0, "N s/m", "assumption",
              "K_C = 0: no axial (tangential) drag. Not stated in the paper, but its printed "
              "nu0T ~ 0.36 Hz needs it: C_D1 = C_D + (N/2)(K_C + k_C) (eq:96b)"),
        Value("K_T", _K_T_RILEY, "N s", "estimate", _K_T_SOURCE),
        Value("k_D", 0.0, "N s", "assumption",
              "k_D = 0: achiral (rod-like) flagellum, Sections 3-4"),
        Value("K_F", 0.0, "N m s", "assumption",
              f"K_F = 0: active rod with no axial rotational drag (Section 3A, {RILEY})"),
    ]
    return Preset(
        name="ecoli-paper",
        description=(
            "The paper's Discussion estimate for E. coli with N = 4 rod-like active flagella; "
            "reproduces the printed critical frequencies 0.36, 0.29, 1.33, 1.34 Hz"
        ),
        N=_N,
        values=tuple(values),
        assumptions=(
            "spherical body of radius R with Stokes drag C_D = -6 pi mu R, C_R = -8 pi mu R^3",
            "rod-like RFT of Section 3A for the transverse constants, with the helix-averaged "
            "c' = 0.13 of eq:82b in place of c",
            "K_C = 0 (no axial drag): unstated in the paper, required by its numbers; the "
            f"engine receives K_C = -{K_C_REGULARISATION:g} |k_C| (relative effect < 1e-12)",
            "K_F = 0 and k_D = 0 (active rod, no chirality), as in Sections 3-4",
            "critical rates from the paper's closed forms eq:153a, eq:153b (model='paper')",
            _NONDIM_NOTE,
        ),
        printed=dict(PRINTED_FREQUENCIES),
    )


def _paper_filament_drag() -> DragCoefficients:
    """Filament coefficients whose helix-averaged normal drag is the paper's c' (eq:82b).

    :math:`C_n = C_n'/[1 - \\tfrac12(1-\\gamma)\\sin^2\\Psi]`, :math:`C_t = \\gamma C_n`, in
    nondimensional units (:math:`\\mu = 1`).
    """
    Cn_prime = -4.0 * math.pi * _C_PRIME
    Cn = Cn_prime / (1.0 - 0.5 * (1.0 - _GAMMA) * math.sin(_helix_angle()) ** 2)
    return DragCoefficients(C_n=Cn, C_t=_GAMMA * Cn, source="paper c'=0.13, gamma=0.7 (eq:82b)")


@cache
def _ecoli_complete() -> Preset:
    scales = Scales(_R, _MU)
    values = _common()
    k_C = next(v.value for v in values if v.symbol == "k_C")
    drag = _paper_filament_drag()
    line = helix(_L / _R, _PITCH / _R, _HELIX_RADIUS / _R, handedness=-1)
    rft = flagellum_constants(line, drag)
    values += _geometry()
    values += [
        Value("gamma", _GAMMA, "1", "estimate",
              f"C_t/C_n ~ 0.7 ({CHATTOPADHYAY}, as cited in Section 3A)"),
        Value("K_C", _GAMMA * k_C, "N s/m", "derived",
              "K_C = gamma C_n' L: rod RFT tangential drag C_t L with C_t = gamma C_n'"),
        Value("K_T", _K_T_RILEY, "N s", "estimate", _K_T_SOURCE),
        Value("k_D", -0.5 * _K_T_RILEY, "N s", "derived",
              "k_D = -K_T/2: RFT makes K_TF traceless, 2 k_D + K_T = 0 (rft_trace_identity)"),
        Value("K_F", to_si("K_F", rft.K_F, scales), "N m s", "derived",
              "K_F from RFT of a left-handed helix of arc length L, pitch and helix radius "
              "above (nflag.model.rft.helix, rotation-averaged), with filament coefficients "
              "C_n = C_n'/[1 - (1-gamma) sin^2(Psi)/2], C_t = gamma C_n (eq:82b inverted)"),
    ]
    return Preset(
        name="ecoli-complete",
        description=(
            "The ecoli-paper cell with the physics complete: axial drag K_C = gamma C_n' L, "
            "helix axial rotational drag K_F from RFT, chirality k_D = -K_T/2 from RFT"
        ),
        N=_N,
        values=tuple(values),
        assumptions=(
            "spherical body of radius R with Stokes drag C_D = -6 pi mu R, C_R = -8 pi mu R^3",
            "rod-like RFT of Section 3A for k_C, k_T, k_F with c' = 0.13, as in ecoli-paper "
            "(a helix of arc length L has axial extent L cos(Psi), which this neglects)",
            "K_C = gamma C_n' L with gamma = 0.7 (rod RFT; a helix's own axial drag, "
            "L (C_t cos^2 Psi + C_n sin^2 Psi), is about 15% larger)",
            "K_T = -7.0e-16 N s kept from the paper (Riley et al.), not from RFT",
            "k_D = -K_T/2, an exact identity of RFT (trace of K_TF vanishes)",
            "K_F from RFT of the normal (left-handed) E. coli helix, averaged over the spin "
            "phase (Section 2B); the helix starts one helix radius off its axis (the radial "
            "link to the motor is not modelled)",
            _NONDIM_NOTE,
        ),
    )


@cache
def _ecoli_rft() -> Preset:
    scales = Scales(_R, _MU)
    C_D, C_R = stokes_sphere_si(scales)
    drag = DragCoefficients.lighthill(_PITCH / _R, _FILAMENT_RADIUS / _R, _helix_angle())
    line = helix(_L / _R, _PITCH / _R, _HELIX_RADIUS / _R, handedness=-1)
    rft = flagellum_constants(line, drag)
    how = ("RFT of a left-handed helix (nflag.model.rft.helix, rotation-averaged, eq:m04, eq:20) "
           "with Lighthill's coefficients")
    values = [
        Value("R", _R, "m", "estimate",
              f"{PAPER}, Discussion: typical E. coli body size ({LAUGA_POWERS})"),
        Value("mu", _MU, "Pa s", "measured", "viscosity of water near room temperature"),
        Value("L", _L, "m", "estimate",
              f"{PAPER}, Discussion: typical filament length ({LAUGA_POWERS}); arc length"),
        Value("kappa", _KAPPA, "N m", "estimate", _KAPPA_SOURCE),
        Value("C_D", C_D, "N s/m", "derived", "Stokes drag of the sphere, -6 pi mu R"),
        Value("C_R", C_R, "N m s", "derived", "Stokes rotational drag of the sphere, -8 pi mu R^3"),
        *_geometry(),
        Value("filament_radius", _FILAMENT_RADIUS, "m", "estimate",
              "commonly quoted filament radius ~ 10 nm (diameter ~ 20 nm); the paper's "
              "d ~ 0.02 R of Section 3A is twice this"),
        Value("C_n", to_si("C_n", drag.C_n, scales), "Pa s", "derived",
              f"C_n = -4 pi mu / [ln(2q/a) + 1/2], q = 0.09 pitch / cos(Psi) ({LIGHTHILL})"),
        Value("C_t", to_si("C_t", drag.C_t, scales), "Pa s", "derived",
              f"C_t = -2 pi mu / ln(2q/a) ({LIGHTHILL})"),
        *(Value(n, to_si(n, getattr(rft, n), scales),
                {"k_C": "N s/m", "K_C": "N s/m", "k_T": "N s", "K_T": "N s", "k_D": "N s",
                 "k_F": "N m s", "K_F": "N m s"}[n], "derived", f"{n}: {how}")
          for n in FLAGELLUM_SYMBOLS),
    ]
    return Preset(
        name="ecoli-rft",
        description=(
            "Every flagellum constant, K_T included, from RFT of the normal E. coli helix "
            "with Lighthill's coefficients; no measured propulsion enters"
        ),
        N=_N,
        values=tuple(values),
        assumptions=(
            "spherical body of radius R with Stokes drag C_D = -6 pi mu R, C_R = -8 pi mu R^3",
            "a rigid left-handed helix (normal form) of arc length 10 um, pitch 2.22 um, "
            "helix radius 0.2 um, filament radius 10 nm; local RFT with Lighthill's "
            "coefficients (no hydrodynamic interactions between flagella or with the body)",
            "tensors averaged over the spin phase (Section 2B); the helix starts one helix "
            "radius off its axis (the radial link to the motor is not modelled)",
            "K_T from RFT (about 1.5 times the 7.0e-16 N s the paper takes from Riley et al.)",
            _NONDIM_NOTE,
        ),
    )


_REGISTRY: Mapping[str, Callable[[], Preset]] = {
    "ecoli-paper": _ecoli_paper,
    "ecoli-complete": _ecoli_complete,
    "ecoli-rft": _ecoli_rft,
}


def names() -> tuple[str, ...]:
    """The preset names, in the order they are listed."""
    return tuple(_REGISTRY)


def get(name: str) -> Preset:
    """The preset called ``name``; raises :class:`ParameterError` naming the choices."""
    try:
        return _REGISTRY[name]()
    except KeyError:
        raise ParameterError(
            f"unknown preset {name!r}; choose one of {', '.join(_REGISTRY)}"
        ) from None

