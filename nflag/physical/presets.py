r"""Named dimensional parameter sets for *E. coli*, each value with its source.

The presets are data, in ``nflag/physical/data/presets.toml`` (:data:`DATA`): each value
typed once with its unit, status and source, or named by the rule that derives it from
the values before it (Stokes drag, rod RFT, RFT of the helix; ``_DERIVATIONS``).  A
:class:`Preset` holds SI values (:class:`Value`), each tagged with where it comes from
and with a status:

``"measured"``, ``"estimate"``, ``"derived"`` (here: from other values of the preset, by
the stated formula) or ``"assumption"`` (:mod:`nflag.physical.provenance`).

:meth:`Preset.nondimensional` converts to the engine's units (:mod:`nflag.physical.units`,
:math:`R = \mu = 1`, time unit 1 s) and returns the number of flagella, the validated
:class:`~nflag.constants.FlagellumConstants`, the :class:`~nflag.constants.BodyDrag` and
:math:`\kappa`.

Presets
-------
``ecoli-paper``
    The Discussion's estimate (search "Using typical parameter values for"):
    :math:`R = 1\,\mu m`, :math:`L = 10\,\mu m`, :math:`N = 4`, :math:`\mu = 10^{-3}` Pa s,
    :math:`\kappa = 5\times10^{-21}` N m, :math:`|K_T| = 7.0\times10^{-16}` N s, rod-like
    RFT of Section 3A with :math:`C_n' = -4\pi\mu c'`, :math:`c' = 0.13`:
    :math:`k_C = C_n'L`, :math:`k_T = C_n'L^2/2`, :math:`k_F = C_n'L^3/3`.  The printed
    frequencies :math:`\nu_{0T} \approx 0.36`, :math:`\nu_{0T3} \approx 0.29`,
    :math:`\nu_{0R} \approx 1.33`, :math:`\nu_{0R3} \approx 1.34` Hz (eq. (74) (label eq:153a), eq.
    (75) (label eq:153b)) are reproduced only with no axial drag, :math:`K_C = 0`, which the paper
    does not state: :math:`K_C` enters :math:`C_{D1} = C_D + (N/2)(K_C + k_C)` (eq. (53) (label
    eq:96b)), and
    :math:`K_C = \gamma k_C` with :math:`\gamma = 0.7` gives :math:`\nu_{0T} = 0.52` Hz.
``ecoli-complete``
    The same cell with the physics the estimate leaves out: :math:`K_C = \gamma C_n' L`
    (:math:`\gamma = 0.7`), :math:`K_F` from RFT of the normal *E. coli* helix, and the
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
engine :math:`K_C = -\epsilon|k_C|` with :data:`K_C_REGULARISATION` :math:`\epsilon =
10^{-12}` and says so in :attr:`Nondimensional.regularised`.  :math:`K_C` enters the
regular-polygon problem only through :math:`C_{D1}, C_{D2}` (eq. (53)) next to the body's
:math:`C_D`, so every critical rate and eigenvalue moves by a relative amount below
:math:`\epsilon (N/2)|k_C|/|C_{D1}| < \epsilon`.
"""

from __future__ import annotations

import math
import tomllib
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from types import MappingProxyType
from typing import Any, Literal

import numpy as np

from nflag._docs import shared_parameters
from nflag.constants import BodyDrag, FlagellumConstants
from nflag.model.rft import DragCoefficients, flagellum_constants, helix, helix_angle
from nflag.physical import provenance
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
from nflag.validation import ParameterError, require_integer, require_real_scalar

__all__ = [
    "FLAGELLUM_SYMBOLS",
    "K_C_REGULARISATION",
    "PRINTED_DECIMALS",
    "PRINTED_FREQUENCIES",
    "Nondimensional",
    "Preset",
    "Value",
    "get",
    "names",
    "rft_trace_identity",
    "variant",
]

#: Relative size of the axial drag passed to the engine for the idealisation K_C = 0.
K_C_REGULARISATION = 1e-12

FLAGELLUM_SYMBOLS = ("k_C", "K_C", "k_T", "K_T", "k_D", "k_F", "K_F")


# Which quantity of nflag.physical.units each preset symbol is (for its unit check); symbols not
# listed are dimensionless.
_KIND = {
    "R": "length", "L": "length", "pitch": "length", "helix_radius": "length",
    "filament_radius": "length", "mu": "viscosity", "C_n": "C_n", "C_t": "C_t",
    "C_D": "C_D", "C_R": "C_R", "kappa": "kappa",
    **{s: s for s in FLAGELLUM_SYMBOLS},
}

#: The presets as data: values, units, statuses, sources and assumptions.
DATA = Path(__file__).resolve().parent / "data" / "presets.toml"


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
        Provenance of the value.
    source : str
        Citation, or the formula it is derived by.
    """

    symbol: str
    value: float
    unit: str
    status: provenance.Status
    source: str

    def __post_init__(self) -> None:
        if not math.isfinite(self.value):
            raise ParameterError(f"preset value {self.symbol} must be finite, got {self.value!r}")
        if self.status not in provenance.STATUSES:
            raise ParameterError(
                f"status of {self.symbol} must be one of {provenance.STATUSES}")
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
    r"""A preset in the engine's units (:math:`R = \mu = 1`, time unit 1 s).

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
    constants of eq. (25) (label eq:90a1); other entries document how those were obtained.
    ``printed`` holds the frequencies the paper prints for this parameter set, if any;
    ``title`` is what the book's prose calls the cell (a variant's names its preset).
    """

    name: str
    description: str
    N: int
    values: tuple[Value, ...]
    assumptions: tuple[str, ...]
    printed: Mapping[str, float] = field(default_factory=dict)
    #: What the book calls the cell in prose, plain text (it may be a link's text).
    title: str = ""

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

    @shared_parameters("symbol")
    def value(self, symbol: str) -> float:
        """The SI value of ``symbol``.

        Parameters
        ----------

        Returns
        -------
        float
            Its value in the SI unit of its :class:`Value` record.

        Raises
        ------
        ParameterError
            If the preset has no such value.
        """
        return self.entry(symbol).value

    @shared_parameters("symbol")
    def entry(self, symbol: str) -> Value:
        """The :class:`Value` record (value, unit, status, source) of ``symbol``.

        Parameters
        ----------

        Returns
        -------
        Value
            The record.

        Raises
        ------
        ParameterError
            If the preset has no such value (the message lists those it has).
        """
        for v in self.values:
            if v.symbol == symbol:
                return v
        raise ParameterError(
            f"preset {self.name} has no value {symbol!r}; it has "
            f"{', '.join(v.symbol for v in self.values)}"
        )

    @property
    def scales(self) -> Scales:
        r"""Length :math:`R`, viscosity :math:`\mu`, time 1 s."""
        return Scales(length=self.value("R"), viscosity=self.value("mu"))

    def nondimensional(self) -> Nondimensional:
        r"""N, the nondimensional flagellum constants, body drag and :math:`\kappa`.

        A zero axial drag :math:`K_C` (an idealisation the engine's validation does not
        admit) is passed as :math:`-\epsilon|k_C|`, :math:`\epsilon` =
        :data:`K_C_REGULARISATION`, and reported in ``regularised``.

        Returns
        -------
        Nondimensional
            ``N``, ``flagellum``, ``body`` and ``kappa`` in the units :math:`R = \mu = 1`,
            time 1 s (:attr:`scales`), and the names of the ``regularised`` constants.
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
        r"""Critical rotation frequencies :math:`\nu_0 = \omega_0/2\pi` in Hz (eq. (74),
        eq. (75); labels eq:153a, eq:153b).

        The rates of :func:`nflag.polygon.closed_form.critical_rates` for the preset's
        nondimensional constants, converted by :func:`~nflag.physical.units.frequency_from_rate`.

        Parameters
        ----------
        model : {"paper", "exact"}, optional
            The paper's closed forms (default) or the first-principles crossings.
        N : int or None, optional
            Number of flagella (:math:`\ge 2`); ``None`` (default) is the preset's ``N``.

        Returns
        -------
        dict of str to float
            Keys ``nu0T, nu0T3, nu0R, nu0R3``: signed frequencies in Hz.

        Raises
        ------
        ParameterError
            If a rate is complex or not finite (``model="exact"`` with no real crossing),
            rather than returning NaN.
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
        """A JSON-ready description: values with units, status and sources, assumptions.

        Returns
        -------
        dict of str to Any
            ``name``, ``description``, ``N``, ``values`` (one dict per :class:`Value`),
            ``assumptions``, ``nondimensional`` (the seven flagellum constants, ``C_D``,
            ``C_R`` and ``kappa`` of :meth:`nondimensional`), ``regularised`` and
            ``printed_frequencies_Hz`` (the frequencies the paper prints, if any).
        """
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
# The presets: read from DATA; the derived values computed by the rules below.


def rft_trace_identity(flagellum: FlagellumConstants) -> float:
    r""":math:`2k_D + K_T`, which vanishes for every RFT filament.

    :math:`K_{TF}^{(0)} = \int C\cdot\tilde A\,ds` (eq. (9), label eq:20) with :math:`C`
    symmetric (eq. (1), eq:m01) and :math:`\tilde A` antisymmetric (eq. (5), eq:m05), so
    the integrand is traceless pointwise; the rotation average keeps the trace, and the
    trace of the form eq. (25) (eq:90a1) is :math:`2k_D + K_T`.  Hence
    :math:`k_D = -K_T/2` within RFT.

    Parameters
    ----------
    flagellum : FlagellumConstants
        The constants (nondimensional or in any consistent units).

    Returns
    -------
    float
        :math:`2k_D + K_T`, in the unit of :math:`K_T`.
    """
    return 2.0 * flagellum.k_D + flagellum.K_T


def _scales(v: Mapping[str, float]) -> Scales:
    return Scales(v["R"], v["mu"])


def _stokes(v: Mapping[str, float], symbol: str) -> float:
    C_D, C_R = stokes_sphere_si(_scales(v))
    return {"C_D": C_D, "C_R": C_R}[symbol]


def _rod(v: Mapping[str, float], symbol: str) -> float:
    """Rod-like RFT of Section 3A with the helix-averaged prefactor c' (eq. (52) (label eq:82b))."""
    C_n = -4.0 * math.pi * v["mu"] * v["c_prime"]
    L = v["L"]
    return {"C_n": C_n, "k_C": C_n * L, "k_T": C_n * L**2 / 2.0,
            "k_F": C_n * L**3 / 3.0}[symbol]


def _helix_angle(v: Mapping[str, float], symbol: str) -> float:
    return helix_angle(v["pitch"], v["helix_radius"])


def _line(v: Mapping[str, float]):
    R = v["R"]
    return helix(v["L"] / R, v["pitch"] / R, v["helix_radius"] / R, handedness=-1)


def _paper_filament_drag(v: Mapping[str, float]) -> DragCoefficients:
    r"""Filament coefficients whose helix-averaged normal drag is the paper's c'
    (eq. (52) (label eq:82b)).

    :math:`C_n = C_n'/[1 - \tfrac12(1-\gamma)\sin^2\Psi]`, :math:`C_t = \gamma C_n`, in
    nondimensional units (:math:`\mu = 1`).
    """
    Cn_prime = -4.0 * math.pi * v["c_prime"]
    gamma = v["gamma"]
    Cn = Cn_prime / (1.0 - 0.5 * (1.0 - gamma) * math.sin(v["helix_angle"]) ** 2)
    return DragCoefficients(C_n=Cn, C_t=gamma * Cn,
                            source=f"paper c'={v['c_prime']:g}, gamma={gamma:g} (eq:82b)")


def _rft_paper_drag(v: Mapping[str, float], symbol: str) -> float:
    rft = flagellum_constants(_line(v), _paper_filament_drag(v))
    return to_si(symbol, getattr(rft, symbol), _scales(v))


def _lighthill_drag(v: Mapping[str, float]) -> DragCoefficients:
    R = v["R"]
    return DragCoefficients.lighthill(v["pitch"] / R, v["filament_radius"] / R, v["helix_angle"])


def _lighthill(v: Mapping[str, float], symbol: str) -> float:
    drag = _lighthill_drag(v)
    return to_si(symbol, {"C_n": drag.C_n, "C_t": drag.C_t}[symbol], _scales(v))


@cache
def _rft_lighthill_constants(key: tuple[tuple[str, float], ...]) -> FlagellumConstants:
    v = dict(key)
    return flagellum_constants(_line(v), _lighthill_drag(v))


def _rft_lighthill(v: Mapping[str, float], symbol: str) -> float:
    rft = _rft_lighthill_constants(tuple(sorted(v.items())))
    return to_si(symbol, getattr(rft, symbol), _scales(v))


#: How each ``derive`` rule of DATA computes a value from the values listed before it.
_DERIVATIONS: Mapping[str, Callable[[Mapping[str, float], str], float]] = {
    "stokes": _stokes,                    # -6 pi mu R, -8 pi mu R^3
    "rod": _rod,                          # Section 3A
    "helix_angle": _helix_angle,          # Psi = arctan(2 pi a / pitch)
    "gamma_k_C": lambda v, s: v["gamma"] * v["k_C"],   # K_C = gamma C_n' L
    "rft_trace": lambda v, s: -0.5 * v["K_T"],         # k_D = -K_T/2 (rft_trace_identity)
    "rft_paper_drag": _rft_paper_drag,    # RFT of the helix with the paper's c', gamma
    "lighthill": _lighthill,              # Lighthill's coefficients
    "rft_lighthill": _rft_lighthill,      # RFT of the helix with Lighthill's coefficients
}


@cache
def _data() -> dict[str, Any]:
    try:
        return tomllib.loads(DATA.read_text(encoding="utf-8"))
    except (OSError, tomllib.TOMLDecodeError) as exc:
        raise ParameterError(f"cannot read the presets file {DATA}: {exc}") from None


def _text(template: str) -> str:
    data = _data()
    words = {**data["sources"], "K_C_REGULARISATION": f"{K_C_REGULARISATION:g}"}
    words.update({k: v.format(**words) for k, v in data["texts"].items()})
    return template.format(**words)


def _build(entry: Mapping[str, Any], overrides: Mapping[str, float] | None = None,
           name: str | None = None) -> Preset:
    overrides = dict(overrides or {})
    known: dict[str, float] = {}
    values = []
    for item in entry["values"]:
        symbol = item["symbol"]
        if symbol in overrides:
            value = overrides.pop(symbol)
            item = {**item, "status": "assumption",
                    "source": (f"set to {value:g} {item['unit']} for this variant of "
                               f"{entry['name']}")}
        elif "derive" in item:
            rule = _DERIVATIONS.get(item["derive"])
            if rule is None:
                raise ParameterError(f"preset {entry['name']}: {symbol} has an unknown rule "
                                     f"{item['derive']!r}; known: {', '.join(_DERIVATIONS)}")
            value = rule(known, symbol)
        else:
            value = item["value"]
        known[symbol] = float(value)
        values.append(Value(symbol, float(value), item["unit"], item["status"],
                            _text(item["source"])))
    if overrides:
        raise ParameterError(f"preset {entry['name']} has no value {sorted(overrides)[0]!r} to "
                             f"override; it has {', '.join(i['symbol'] for i in entry['values'])}")
    varied = name is not None
    return Preset(name=name or entry["name"], description=entry["description"], N=entry["N"],
                  title=f"a variant of {entry['title']}" if varied else entry["title"],
                  values=tuple(values),
                  assumptions=tuple(_text(a) for a in entry["assumptions"]),
                  # A variant is not the cell whose frequencies the paper prints.
                  printed={} if varied else dict(entry.get("printed", {})))


@cache
def _registry() -> dict[str, Preset]:
    return {entry["name"]: _build(entry) for entry in _data()["preset"]}


def names() -> tuple[str, ...]:
    """The preset names, in the order they are listed.

    Returns
    -------
    tuple of str
        The names in ``data/presets.toml`` (:data:`DATA`), e.g. ``"ecoli-paper"``.
    """
    return tuple(entry["name"] for entry in _data()["preset"])


def variant(name: str, **values: float) -> Preset:
    """Preset ``name`` with some of its values replaced, every value derived from them
    derived again (e.g. ``variant("ecoli-complete", gamma=0.5)`` changes :math:`K_C` too).

    Parameters
    ----------
    name : str
        One of :func:`names`.
    **values : float
        Symbol -> value in the preset's SI unit; each must be a value the preset lists.

    Returns
    -------
    Preset
        Named ``"<name> (gamma=0.5)"``; the overridden values have status
        ``"assumption"``, and it has no printed frequencies.

    Raises
    ------
    ParameterError
        For an unknown preset or symbol, or a value the preset's checks refuse.
    """
    if name not in names():
        raise ParameterError(f"unknown preset {name!r}; choose one of {', '.join(names())}")
    entry = next(e for e in _data()["preset"] if e["name"] == name)
    for symbol, value in values.items():
        require_real_scalar(symbol, value)
    label = ", ".join(f"{k}={v:g}" for k, v in values.items())
    return _build(entry, {k: float(v) for k, v in values.items()}, name=f"{name} ({label})")


def get(name: str) -> Preset:
    """The preset called ``name``; raises :class:`ParameterError` naming the choices.

    Parameters
    ----------
    name : str
        One of :func:`names` (``"ecoli-paper"``, ``"ecoli-complete"``, ``"ecoli-rft"``).

    Returns
    -------
    Preset
        The preset, built once from :data:`DATA` (derived values computed) and cached.

    Raises
    ------
    ParameterError
        If ``name`` is not a preset.
    """
    if name not in names():
        raise ParameterError(f"unknown preset {name!r}; choose one of {', '.join(names())}")
    return _registry()[name]



#: The frequencies printed in the Discussion (Hz), for N = 4 (the ``ecoli-paper`` preset).
PRINTED_FREQUENCIES: Mapping[str, float] = MappingProxyType(
    dict(next(e for e in _data()["preset"] if e["name"] == "ecoli-paper")["printed"]))

#: The decimals the Discussion prints them with (0.36, 0.29, 1.33 and 1.34 Hz): a
#: frequency "reproduces" a printed one when it rounds to it at this many decimals.
PRINTED_DECIMALS = 2
