r"""Your own cell: a bacterium described in a TOML file, in physical units.

A *cell file* states one cell of the model of Section II the way a biologist measures
it: the number of flagella, the body (a sphere or a spheroid), the viscosity, the
flagellum's geometry, a drag law, the hook stiffness :math:`\kappa` and the motor.  From
the geometry it computes the seven flagellum constants of eq. (25) (label eq:90a1) by
resistive-force theory (RFT; :mod:`nflag.model.rft`), in SI, and hands the engine the
same nondimensional problem a named preset does (:class:`nflag.physical.presets.Nondimensional`).
``nflag critical --cell FILE`` and ``nflag eigen --cell FILE`` read one;
``nflag presets --export NAME`` writes one (:func:`from_preset`, :func:`dumps`) that
reproduces ``--preset NAME`` bit for bit.

Units
-----
Every dimensional value is an inline table ``{ value = 1.0e-6, unit = "m" }``; the unit
is parsed by :func:`nflag.physical.units.parse_unit` (SI prefixes, ``"um"``, ``"µm"``,
``"mPa s"``, ``"pN nm"``) and its dimension checked against the key's, so a pitch in
``"N m"`` is refused rather than converted.  A bare number is refused for a dimensional
key (a unit must be stated); counts and ratios (``N``, ``c_prime``, ``gamma``) are bare
numbers.  The motor's rotation may be in ``"Hz"`` (a frequency :math:`\nu`, converted by
:math:`\omega_0 = 2\pi\nu`) or in an angular unit such as ``"rad/s"``.

Schema
------
Top level: ``name`` (text), ``description`` (text, optional), ``N`` (an integer
:math:`\ge 2`).

``[body]``
    ``shape = "sphere"`` with ``radius`` (length), or ``shape = "spheroid"`` with
    ``axial`` (the semi-axis along the symmetry axis, normal to the flagellar plane) and
    ``equatorial`` (the radius of the equator where the flagella are attached;
    :mod:`nflag.physical.spheroid`).  The length unit of the engine is the radius,
    respectively the equatorial radius; the sphere has Stokes drag
    :math:`C_D = -6\pi\mu R`, :math:`C_R = -8\pi\mu R^3`.
``[fluid]``
    ``viscosity`` (Pa s).
``[flagellum]``
    ``length`` (the arc length).  For a helix (the drag laws other than ``"rod"``) also
    ``pitch``, ``helix_radius``, ``filament_radius`` (smaller than ``helix_radius``) and
    ``handedness = "left"`` (the normal form of *E. coli*) or ``"right"``.
``[drag]``
    ``law``, one of

    * ``"lighthill"``: :meth:`~nflag.model.rft.DragCoefficients.lighthill` of the pitch,
      filament radius and helix angle :math:`\Psi = \arctan(2\pi a/\lambda)`;
    * ``"gray-hancock"``: :meth:`~nflag.model.rft.DragCoefficients.gray_hancock`;
    * ``"coefficients"``: explicit ``C_n`` and ``C_t`` (Pa s, negative);
    * ``"rod"``: the rod-like flagellum of Section III A, :math:`C_n' = -4\pi\mu c'` with
      the bare ``c_prime``, :math:`k_C = C_n'L`, :math:`k_T = C_n'L^2/2`,
      :math:`k_F = C_n'L^3/3`, :math:`k_D = K_F = 0`, :math:`K_C = \gamma k_C` with the
      optional bare ``gamma``; a rod does not propel, so ``K_T`` must be given in
      ``[constants]`` (the paper's *active rod*).

    The helix laws give all seven constants by RFT of the helix averaged over the spin
    phase (eq. (9) (label eq:20), :func:`~nflag.model.rft.flagellum_constants`).
``[constants]`` (optional)
    Any of ``k_C, K_C`` (N s/m), ``k_T, K_T, k_D`` (N s), ``k_F, K_F`` (N m s): a value
    here replaces the one the drag law computes (a measured propulsion :math:`K_T`, the
    paper's idealisation :math:`K_C = 0`).  :math:`K_C = 0` is passed to the engine as
    :math:`-\epsilon|k_C|` exactly as for the presets
    (:data:`~nflag.physical.presets.K_C_REGULARISATION`).
``[hook]``
    ``kappa`` (N m, > 0).
``[motor]``
    Exactly one of ``rotation`` (Hz or rad/s; the drive of ``nflag eigen``) and
    ``torque`` (N m, Appendix B).
``[printed]`` (optional)
    Frequencies a publication prints for this cell (Hz), keys ``nu0T, nu0T3, nu0R,
    nu0R3``, shown beside the computed ones.

Any other key, a missing key, a wrong type or unit, a length that is not positive, an
unknown law or shape is refused with :class:`~nflag.validation.ParameterError` naming the
key (``flagellum.pitch``) and its allowed range.

Exactness
---------
A cell is converted along the presets' own path: the constants in SI (helix RFT in the
engine's units, then :func:`~nflag.physical.units.to_si`), then
:func:`~nflag.physical.units.to_nondimensional` of each, with the same arithmetic as
:meth:`nflag.physical.presets.Preset.nondimensional`.  :func:`from_preset` writes the
law that computes a preset's constants and states in ``[constants]`` every constant that
law does not reproduce bit for bit (e.g. the RFT :math:`K_F` of ``ecoli-complete``'s
hybrid cell), with floats written by :func:`repr` (which round-trips exactly), so the
exported file reproduces the preset exactly.
"""

from __future__ import annotations

import json
import math
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal, get_args

from nflag.constants import BodyDrag, FlagellumConstants
from nflag.model.rft import DragCoefficients, flagellum_constants, helix
from nflag.physical import presets, spheroid
from nflag.physical.units import (
    QUANTITIES,
    Scales,
    body_from_si,
    parse_unit,
    rate_from_frequency,
    stokes_sphere_si,
    to_nondimensional,
    to_si,
)
from nflag.validation import CONSTANT_NAMES, ParameterError

__all__ = [
    "DRAG_LAWS",
    "N_MAX",
    "SCHEMA",
    "CellFile",
    "Motor",
    "dumps",
    "from_preset",
    "from_species",
    "load",
    "loads",
]

DragLaw = Literal["lighthill", "gray-hancock", "coefficients", "rod"]
#: The drag laws of ``[drag] law`` (module docstring).
DRAG_LAWS: tuple[DragLaw, ...] = get_args(DragLaw)
_HELIX_LAWS = ("lighthill", "gray-hancock", "coefficients")

#: Largest N accepted: the CLI's own range is any integer >= 2; a million flagella keep the
#: closed forms and the O(N) structured spectrum meaningful and bounded.
N_MAX = 1_000_000

#: Section -> key -> quantity of nflag.physical.units.QUANTITIES (a unit-carrying value),
#: or a Python type for a bare value.  "frequency_or_rate" is the motor's rotation.
SCHEMA: Mapping[str, Mapping[str, Any]] = {
    "": {"name": str, "description": str, "N": int},
    "body": {"shape": str, "radius": "length", "axial": "length", "equatorial": "length"},
    "fluid": {"viscosity": "viscosity"},
    "flagellum": {"length": "length", "pitch": "length", "helix_radius": "length",
                  "filament_radius": "length", "handedness": str},
    "drag": {"law": str, "C_n": "C_n", "C_t": "C_t", "c_prime": float, "gamma": float},
    "constants": {name: name for name in CONSTANT_NAMES},
    "hook": {"kappa": "kappa"},
    "motor": {"rotation": "frequency_or_rate", "torque": "M0"},
    "printed": {name: "frequency" for name in ("nu0T", "nu0T3", "nu0R", "nu0R3")},
}
_OPTIONAL_SECTIONS = ("constants", "printed")


def _where(key: str, source: str | None) -> str:
    return f"cell file {source}: {key}" if source else f"cell {key}"


@dataclass(frozen=True)
class Motor:
    """The drive: ``kind`` ``"frequency"`` (Hz), ``"rate"`` (rad/s) or ``"torque"`` (N m)."""

    kind: Literal["frequency", "rate", "torque"]
    value: float


@dataclass(frozen=True)
class CellFile:
    r"""One cell in SI units, validated (module docstring for the meaning of each field).

    Lengths in m, ``viscosity`` in Pa s, ``C_n, C_t`` in Pa s, ``kappa`` in N m,
    ``constants`` (the values given explicitly, by name) in the SI units of eq. (25).
    Build it with :func:`load`, :func:`loads` or :func:`from_preset`; the constructor
    re-checks every cross-key rule.
    """

    name: str
    N: int
    shape: Literal["sphere", "spheroid"]
    body_size: tuple[float, ...]          # (radius,) or (axial, equatorial)
    viscosity: float
    length: float
    drag_law: DragLaw
    kappa: float
    motor: Motor
    pitch: float | None = None
    helix_radius: float | None = None
    filament_radius: float | None = None
    handedness: int | None = None         # -1 left, +1 right
    C_n: float | None = None
    C_t: float | None = None
    c_prime: float | None = None
    gamma: float | None = None
    constants: Mapping[str, float] = field(default_factory=dict)
    printed: Mapping[str, float] = field(default_factory=dict)
    description: str = ""
    #: Comment lines written above the file by :func:`dumps` (sources, statuses).
    notes: tuple[str, ...] = ()
    #: Per-key comments written beside a value by :func:`dumps` ("section.key" -> text).
    comments: Mapping[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        _check_cell(self, None)

    # ----------------------------------------------------------------------------------
    @property
    def length_unit(self) -> float:
        """The engine's unit of length (m): the sphere's radius or the equatorial radius."""
        return self.body_size[-1]

    @property
    def scales(self) -> Scales:
        r"""Length (:attr:`length_unit`), viscosity :math:`\mu`, time 1 s."""
        return Scales(length=self.length_unit, viscosity=self.viscosity)

    def drag(self) -> DragCoefficients | None:
        r"""The RFT coefficients in the engine's units (:math:`\mu = 1`, lengths in
        :attr:`length_unit`); ``None`` for the rod law, which uses :math:`c'` directly.

        Returns
        -------
        DragCoefficients or None
            Lighthill's or Gray & Hancock's coefficients of the pitch and filament
            radius, or the given :math:`C_n/\mu, C_t/\mu`.
        """
        R = self.length_unit
        if self.drag_law == "lighthill":
            # The same expressions, in the same order, as the ecoli-rft preset's rules, so
            # that an exported preset gives the same bits.
            psi = math.atan(2.0 * math.pi * self.helix_radius / self.pitch)
            return DragCoefficients.lighthill(self.pitch / R, self.filament_radius / R, psi)
        if self.drag_law == "gray-hancock":
            return DragCoefficients.gray_hancock(self.pitch / R, self.filament_radius / R)
        if self.drag_law == "coefficients":
            return DragCoefficients(C_n=self.C_n / self.viscosity, C_t=self.C_t / self.viscosity,
                                    source="given C_n, C_t")
        return None

    def law_constants(self) -> dict[str, float]:
        r"""The seven constants of eq. (25) (label eq:90a1) the drag law gives, in SI.

        Helix laws: RFT of the helix averaged over the spin phase
        (:func:`~nflag.model.rft.flagellum_constants`) in the engine's units, converted by
        :func:`~nflag.physical.units.to_si`.  Rod law (Section III A): :math:`C_n' =
        -4\pi\mu c'`, :math:`k_C = C_n'L`, :math:`k_T = C_n'L^2/2`, :math:`k_F = C_n'L^3/3`,
        :math:`K_C = \gamma k_C` (0 without ``gamma``), :math:`K_T = k_D = K_F = 0`.

        Returns
        -------
        dict of str to float
            ``k_C, K_C`` (N s/m), ``k_T, K_T, k_D`` (N s), ``k_F, K_F`` (N m s).
        """
        if self.drag_law == "rod":
            C_n = -4.0 * math.pi * self.viscosity * self.c_prime
            L = self.length
            k_C = C_n * L
            return {"k_C": k_C, "K_C": 0.0 if self.gamma is None else self.gamma * k_C,
                    "k_T": C_n * L**2 / 2.0, "K_T": 0.0, "k_D": 0.0, "k_F": C_n * L**3 / 3.0,
                    "K_F": 0.0}
        R = self.length_unit
        line = helix(self.length / R, self.pitch / R, self.helix_radius / R,
                     handedness=self.handedness)
        rft = flagellum_constants(line, self.drag())
        s = self.scales
        return {n: to_si(n, getattr(rft, n), s) for n in CONSTANT_NAMES}

    def constants_si(self) -> dict[str, float]:
        """The seven constants used: the drag law's, replaced by those given in
        ``[constants]``.

        Returns
        -------
        dict of str to float
            SI values by name (units of :meth:`law_constants`).
        """
        return {**self.law_constants(), **self.constants}

    def body(self) -> BodyDrag:
        r"""The body's drag in the engine's units (Stokes sphere or per-axis spheroid).

        Returns
        -------
        BodyDrag
            :math:`-6\pi, -8\pi` for the sphere (through its SI values, as the presets);
            :func:`nflag.physical.spheroid.body_drag` of the spheroid, symmetry axis
            normal to the flagellar plane.
        """
        s = self.scales
        if self.shape == "sphere":
            return body_from_si(*stokes_sphere_si(s), s)
        axial, equatorial = self.body_size
        return spheroid.body_drag(spheroid.Spheroid(axial=axial, equatorial=equatorial),
                                  length_unit=equatorial, viscosity=self.viscosity)

    def nondimensional(self) -> presets.Nondimensional:
        r"""N, the flagellum constants, body drag and :math:`\kappa` in the engine's units.

        The same conversion as :meth:`nflag.physical.presets.Preset.nondimensional`,
        including the regularisation of :math:`K_C = 0`.

        Returns
        -------
        Nondimensional
            In units of :attr:`length_unit`, :math:`\mu` and 1 s.

        Raises
        ------
        ParameterError
            If the constants are not those of a dissipative flagellum
            (:class:`~nflag.constants.FlagellumConstants`).
        """
        s = self.scales
        nd = {n: to_nondimensional(n, v, s) for n, v in self.constants_si().items()}
        regularised: tuple[str, ...] = ()
        if nd["K_C"] == 0.0:
            nd["K_C"] = -presets.K_C_REGULARISATION * abs(nd["k_C"])
            regularised = ("K_C",)
        try:
            flagellum = FlagellumConstants(**nd)
        except ParameterError as exc:
            raise ParameterError(f"cell {self.name}: the flagellum constants (drag law "
                                 f"{self.drag_law!r} and [constants]) are invalid: {exc}") from None
        return presets.Nondimensional(
            N=self.N, flagellum=flagellum, body=self.body(),
            kappa=to_nondimensional("kappa", self.kappa, s), scales=s, regularised=regularised)

    def drive(self) -> dict[str, float]:
        r"""The motor as the engine's drive: ``{"omega0": ...}`` (rad/s, time unit 1 s) or
        ``{"M0": ...}`` (nondimensional torque).

        Returns
        -------
        dict of str to float
            One entry; a frequency :math:`\nu` becomes :math:`\omega_0 = 2\pi\nu`.
        """
        s = self.scales
        if self.motor.kind == "frequency":
            return {"omega0": rate_from_frequency(self.motor.value, s)}
        if self.motor.kind == "rate":
            return {"omega0": to_nondimensional("omega", self.motor.value, s)}
        return {"M0": to_nondimensional("M0", self.motor.value, s)}


# --------------------------------------------------------------------------------------
# Validation


def _positive(key: str, value: float, source: str | None, what: str = "a length") -> None:
    if not (math.isfinite(value) and value > 0):
        raise ParameterError(f"{_where(key, source)} = {value!r} must be {what} > 0 "
                             "(allowed range (0, inf))")


def _check_cell(cell: CellFile, source: str | None) -> None:
    """The rules that involve one value or several (every constructor passes here)."""
    w = lambda key: _where(key, source)  # noqa: E731
    if isinstance(cell.N, bool) or not isinstance(cell.N, int) or not 2 <= cell.N <= N_MAX:
        raise ParameterError(f"{w('N')} = {cell.N!r} must be an integer in [2, {N_MAX}]")
    if cell.shape not in ("sphere", "spheroid"):
        raise ParameterError(f"{w('body.shape')} = {cell.shape!r} is unknown; allowed "
                             "'sphere' (with radius) or 'spheroid' (with axial, equatorial)")
    names = ("body.radius",) if cell.shape == "sphere" else ("body.axial", "body.equatorial")
    for key, value in zip(names, cell.body_size, strict=True):
        _positive(key, value, source)
    _positive("fluid.viscosity", cell.viscosity, source, "a viscosity")
    _positive("flagellum.length", cell.length, source)
    _positive("hook.kappa", cell.kappa, source, "a hook stiffness")
    if cell.drag_law not in DRAG_LAWS:
        raise ParameterError(f"{w('drag.law')} = {cell.drag_law!r} is unknown; allowed "
                             f"{', '.join(repr(x) for x in DRAG_LAWS)}")
    helix_keys = ("pitch", "helix_radius", "filament_radius", "handedness")
    if cell.drag_law == "rod":
        for key in helix_keys:
            if getattr(cell, key) is not None:
                raise ParameterError(
                    f"{w('flagellum.' + key)} is not used by drag.law = 'rod' (a straight "
                    "rod of Section III A); remove it, or choose a helix law "
                    f"({', '.join(_HELIX_LAWS)})")
        if cell.c_prime is None:
            raise ParameterError(f"{w('drag.c_prime')} is missing: drag.law = 'rod' needs "
                                 "the prefactor c' > 0 (C_n' = -4 pi mu c')")
        _positive("drag.c_prime", cell.c_prime, source, "a prefactor")
        if cell.gamma is not None:
            _positive("drag.gamma", cell.gamma, source, "a ratio C_t/C_n")
        if "K_T" not in cell.constants:
            raise ParameterError(
                f"{w('constants.K_T')} is missing: a rod (drag.law = 'rod') does not "
                "propel, so give its propulsion K_T (N s) in [constants]")
        if cell.gamma is None and "K_C" not in cell.constants:
            raise ParameterError(f"{w('drag.gamma')} is missing: drag.law = 'rod' needs the "
                                 "axial drag, gamma = C_t/C_n > 0 (K_C = gamma k_C) or "
                                 "constants.K_C")
    else:
        for key in helix_keys:
            if getattr(cell, key) is None:
                raise ParameterError(f"{w('flagellum.' + key)} is missing: drag.law = "
                                     f"{cell.drag_law!r} computes RFT of a helix")
        for key in ("pitch", "helix_radius", "filament_radius"):
            _positive("flagellum." + key, getattr(cell, key), source)
        if cell.handedness not in (-1, 1):
            raise ParameterError(f"{w('flagellum.handedness')} must be 'left' or 'right'")
        if cell.filament_radius >= cell.helix_radius:
            raise ParameterError(
                f"{w('flagellum.filament_radius')} = {cell.filament_radius!r} m must be "
                f"smaller than flagellum.helix_radius = {cell.helix_radius!r} m (allowed "
                "range 0 < filament_radius < helix_radius: a slender helix)")
        unused = [k for k in ("c_prime", "gamma") if getattr(cell, k) is not None]
        if unused:
            raise ParameterError(f"{w('drag.' + unused[0])} is used only by drag.law = "
                                 "'rod'; remove it")
        explicit = cell.drag_law == "coefficients"
        for key in ("C_n", "C_t"):
            value = getattr(cell, key)
            if explicit and value is None:
                raise ParameterError(f"{w('drag.' + key)} is missing: drag.law = "
                                     "'coefficients' needs C_n and C_t (Pa s, < 0)")
            if not explicit and value is not None:
                raise ParameterError(f"{w('drag.' + key)} is used only by drag.law = "
                                     "'coefficients'; remove it")
            if explicit and not (math.isfinite(value) and value < 0):
                raise ParameterError(f"{w('drag.' + key)} = {value!r} Pa s must be negative "
                                     "(a drag; allowed range (-inf, 0))")
    for key, value in cell.constants.items():
        if key not in CONSTANT_NAMES or not math.isfinite(value):
            raise ParameterError(f"{w('constants.' + key)} must be one of "
                                 f"{', '.join(CONSTANT_NAMES)} with a finite value")
    if cell.motor.kind not in ("frequency", "rate", "torque") or not (
            math.isfinite(cell.motor.value) and cell.motor.value != 0):
        raise ParameterError(f"{w('motor')} must be a finite, nonzero rotation or torque")


# --------------------------------------------------------------------------------------
# Reading


def _value(section: str, key: str, raw: Any, source: str | None) -> Any:
    """The SI value of ``raw`` (or the bare value), refused by key if malformed."""
    kind = SCHEMA[section][key]
    name = f"{section}.{key}" if section else key
    if isinstance(kind, type):
        ok = (isinstance(raw, kind) and not isinstance(raw, bool) if kind is not float
              else isinstance(raw, int | float) and not isinstance(raw, bool))
        if not ok:
            expected = {str: "text", int: "an integer", float: "a number"}[kind]
            raise ParameterError(f"{_where(name, source)} must be {expected}, got {raw!r}")
        if kind is float and not math.isfinite(raw):
            raise ParameterError(f"{_where(name, source)} must be finite, got {raw!r}")
        return float(raw) if kind is float else raw
    si = "Hz or rad/s" if kind == "frequency_or_rate" else (
        "Hz" if kind == "frequency" else QUANTITIES[kind].si_unit)
    if not isinstance(raw, dict) or set(raw) != {"value", "unit"}:
        raise ParameterError(f"{_where(name, source)} must be {{ value = ..., unit = "
                             f"\"{si}\" }} (a value with its unit), got {raw!r}")
    value, unit = raw["value"], raw["unit"]
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise ParameterError(f"{_where(name, source)}.value must be a finite number, got "
                             f"{value!r}")
    if not isinstance(unit, str):
        raise ParameterError(f"{_where(name, source)}.unit must be text, got {unit!r}")
    if kind in ("frequency", "frequency_or_rate") and unit.strip() == "Hz":
        return ("frequency", float(value)) if kind == "frequency_or_rate" else float(value)
    if kind == "frequency":
        raise ParameterError(f"{_where(name, source)}: unit {unit!r} is not allowed; a "
                             "printed frequency is in \"Hz\"")
    try:
        factor, dim = parse_unit(unit)
    except ParameterError as exc:
        raise ParameterError(f"{_where(name, source)}: {exc}; expected a unit of "
                             f"{si}") from None
    expected = QUANTITIES["omega" if kind == "frequency_or_rate" else kind]
    if dim != expected.dimension:
        raise ParameterError(f"{_where(name, source)}: unit {unit!r} has dimension {dim}, "
                             f"expected {expected.dimension} (SI unit {si}): wrong unit")
    si_value = float(value) * factor
    return ("rate", si_value) if kind == "frequency_or_rate" else si_value


def _parse(data: Mapping[str, Any], source: str | None) -> CellFile:
    w = lambda key: _where(key, source)  # noqa: E731
    sections = [s for s in SCHEMA if s]
    top = {k: v for k, v in data.items() if k not in sections}
    for key in top:
        if key not in SCHEMA[""]:
            raise ParameterError(f"{w(key)} is an unknown key; allowed at the top: "
                                 f"{', '.join(SCHEMA[''])} and the sections "
                                 f"{', '.join('[' + s + ']' for s in sections)}")
    got: dict[str, dict[str, Any]] = {"": {k: _value("", k, v, source) for k, v in top.items()}}
    for section in sections:
        raw = data.get(section)
        if raw is None:
            if section in _OPTIONAL_SECTIONS:
                raw = {}
            else:
                raise ParameterError(f"{w('[' + section + ']')} is missing: a cell file has "
                                     f"the sections {', '.join(s for s in sections)}")
        if not isinstance(raw, dict):
            raise ParameterError(f"{w(section)} must be a section [{section}], got {raw!r}")
        for key in raw:
            if key not in SCHEMA[section]:
                raise ParameterError(f"{w(section + '.' + key)} is an unknown key; allowed in "
                                     f"[{section}]: {', '.join(SCHEMA[section])}")
        got[section] = {k: _value(section, k, v, source) for k, v in raw.items()}

    def need(section: str, key: str, why: str = "") -> Any:
        if key not in got[section]:
            name = f"{section}.{key}" if section else key
            raise ParameterError(f"{w(name)} is missing{why}")
        return got[section][key]

    N = need("", "N", ": the number of flagella, an integer >= 2")
    name = need("", "name", ": a short name for the cell")
    body = got["body"]
    shape = need("body", "shape", ": 'sphere' or 'spheroid'")
    if shape == "sphere":
        wanted, other = ("radius",), ("axial", "equatorial")
    elif shape == "spheroid":
        wanted, other = ("axial", "equatorial"), ("radius",)
    else:
        raise ParameterError(f"{w('body.shape')} = {shape!r} is unknown; allowed 'sphere' "
                             "(with radius) or 'spheroid' (with axial, equatorial)")
    for key in other:
        if key in body:
            raise ParameterError(f"{w('body.' + key)} does not belong to shape = {shape!r}; "
                                 f"it takes {', '.join(wanted)}")
    size = tuple(need("body", k, " (a length, m)") for k in wanted)
    law = need("drag", "law", f": one of {', '.join(DRAG_LAWS)}")
    if law not in DRAG_LAWS:
        raise ParameterError(f"{w('drag.law')} = {law!r} is unknown; allowed "
                             f"{', '.join(repr(x) for x in DRAG_LAWS)}")
    flag = got["flagellum"]
    hand = flag.get("handedness")
    if hand is not None:
        if hand not in ("left", "right"):
            raise ParameterError(f"{w('flagellum.handedness')} = {hand!r} is unknown; "
                                 "allowed 'left' (normal E. coli form) or 'right'")
        hand = -1 if hand == "left" else 1
    motor = got["motor"]
    if len(motor) != 1:
        raise ParameterError(f"{w('motor')}: give exactly one of motor.rotation (Hz or "
                             f"rad/s) and motor.torque (N m), got {sorted(motor) or 'neither'}")
    if "torque" in motor:
        drive = Motor("torque", motor["torque"])
    else:
        kind, value = motor["rotation"]
        drive = Motor(kind, value)
    if not (math.isfinite(drive.value) and drive.value != 0):
        raise ParameterError(f"{w('motor.' + next(iter(motor)))} must be nonzero (allowed "
                             "range: any finite value but 0)")
    cell = CellFile(
        name=name, N=N, shape=shape, body_size=size,
        viscosity=need("fluid", "viscosity", " (Pa s)"),
        length=need("flagellum", "length", " (the arc length, m)"),
        drag_law=law, kappa=need("hook", "kappa", " (N m, > 0)"), motor=drive,
        pitch=flag.get("pitch"), helix_radius=flag.get("helix_radius"),
        filament_radius=flag.get("filament_radius"), handedness=hand,
        C_n=got["drag"].get("C_n"), C_t=got["drag"].get("C_t"),
        c_prime=got["drag"].get("c_prime"), gamma=got["drag"].get("gamma"),
        constants=dict(got["constants"]), printed=dict(got["printed"]),
        description=got[""].get("description", ""),
    )
    return cell


def loads(text: str, source: str | None = None) -> CellFile:
    """A cell from the text of a cell file (module docstring for the schema).

    Parameters
    ----------
    text : str
        TOML text.
    source : str or None, optional
        Where it came from (a path), for the error messages.

    Returns
    -------
    CellFile
        The validated cell.

    Raises
    ------
    ParameterError
        For a TOML syntax error or any key out of its range, naming the key.
    """
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ParameterError(f"{_where('TOML syntax', source)}: {exc}") from None
    try:
        cell = _parse(data, source)
        # The constants the law and [constants] give together must be a dissipative
        # flagellum: checked here, so that the message names the file.
        cell.nondimensional()
        return cell
    except ParameterError as exc:
        message = str(exc)
        if source and not message.startswith(f"cell file {source}"):
            message = message.replace("cell ", f"cell file {source}: ", 1)
        raise ParameterError(message) from None


def load(path: str | Path) -> CellFile:
    """A cell from the cell file at ``path`` (:func:`loads`).

    Parameters
    ----------
    path : str or Path
        The TOML file.

    Returns
    -------
    CellFile
        What :func:`loads` makes of the file's text, its messages naming ``path``.

    Raises
    ------
    ParameterError
        If the file cannot be read (UTF-8) or is not a valid cell file.
    """
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise ParameterError(f"cannot read the cell file {path}: {exc}") from None
    return loads(text, str(path))


# --------------------------------------------------------------------------------------
# Writing: a small emitter for this flat schema (tomllib reads TOML but cannot write it).


def _toml_float(key: str, value: float) -> str:
    """``repr`` of a float: the shortest text that reads back as the same bits, and valid
    TOML (``1e-06``, ``-7e-16``, ``0.13``, ``100.0``)."""
    value = float(value)
    if not math.isfinite(value):
        raise ParameterError(f"cannot write {key} = {value!r}: TOML cell files hold finite "
                             "numbers only")
    return repr(value)


def _toml_string(text: str) -> str:
    # A JSON string is a TOML basic string: the same escapes (\", \\, \n, \uXXXX).
    return json.dumps(str(text), ensure_ascii=False)


def _comment(text: str) -> str:
    return " ".join(str(text).split())


def _quantity(key: str, value: float, unit: str) -> str:
    return f"{{ value = {_toml_float(key, value)}, unit = {_toml_string(unit)} }}"


def _rows(cell: CellFile) -> list[tuple[str, list[tuple[str, str]]]]:
    """The file's sections as (section, [(key, TOML value)]) in the order written."""
    top = [("name", _toml_string(cell.name))]
    if cell.description:
        top.append(("description", _toml_string(cell.description)))
    top.append(("N", str(int(cell.N))))
    if cell.shape == "sphere":
        body = [("shape", '"sphere"'), ("radius", _quantity("radius", cell.body_size[0], "m"))]
    else:
        body = [("shape", '"spheroid"'),
                ("axial", _quantity("axial", cell.body_size[0], "m")),
                ("equatorial", _quantity("equatorial", cell.body_size[1], "m"))]
    flagellum = [("length", _quantity("length", cell.length, "m"))]
    for key in ("pitch", "helix_radius", "filament_radius"):
        if getattr(cell, key) is not None:
            flagellum.append((key, _quantity(key, getattr(cell, key), "m")))
    if cell.handedness is not None:
        flagellum.append(("handedness", '"left"' if cell.handedness == -1 else '"right"'))
    drag = [("law", _toml_string(cell.drag_law))]
    for key in ("C_n", "C_t"):
        if getattr(cell, key) is not None:
            drag.append((key, _quantity(key, getattr(cell, key), "Pa s")))
    for key in ("c_prime", "gamma"):
        if getattr(cell, key) is not None:
            drag.append((key, _toml_float(key, getattr(cell, key))))
    constants = [(k, _quantity(k, cell.constants[k], QUANTITIES[k].si_unit))
                 for k in CONSTANT_NAMES if k in cell.constants]
    kind, value = cell.motor.kind, cell.motor.value
    motor = [("torque", _quantity("torque", value, "N m")) if kind == "torque" else
             ("rotation", _quantity("rotation", value, "Hz" if kind == "frequency" else "rad/s"))]
    printed = [(k, _quantity(k, v, "Hz")) for k, v in cell.printed.items()]
    return [("", top), ("body", body), ("fluid", [("viscosity", _quantity(
        "viscosity", cell.viscosity, "Pa s"))]), ("flagellum", flagellum), ("drag", drag),
        ("constants", constants), ("hook", [("kappa", _quantity("kappa", cell.kappa, "N m"))]),
        ("motor", motor), ("printed", printed)]


def dumps(cell: CellFile) -> str:
    """The cell file of ``cell``: TOML that :func:`loads` reads back to an equal cell.

    SI units throughout; floats by :func:`repr`, so every value reads back bit for bit;
    ``cell.notes`` become comment lines at the top and ``cell.comments`` comments beside
    their keys (sources and statuses).

    Parameters
    ----------
    cell : CellFile
        The cell.

    Returns
    -------
    str
        The file's text, ending with a newline.
    """
    lines = [f"# {_comment(n)}" if n else "#" for n in cell.notes]
    for section, rows in _rows(cell):
        if not rows:
            continue
        if section:
            lines += ["", f"[{section}]"]
        elif lines:
            lines.append("")
        for key, text in rows:
            line = f"{key} = {text}"
            note = cell.comments.get(f"{section}.{key}" if section else key)
            if note:
                line += f"  # {_comment(note)}"
            lines.append(line)
    return "\n".join(lines) + "\n"


#: Preset symbol -> the key of the cell file that holds it.
_PRESET_KEYS = {"R": "body.radius", "mu": "fluid.viscosity", "L": "flagellum.length",
                "pitch": "flagellum.pitch", "helix_radius": "flagellum.helix_radius",
                "filament_radius": "flagellum.filament_radius", "kappa": "hook.kappa",
                "c_prime": "drag.c_prime", "gamma": "drag.gamma",
                **{n: f"constants.{n}" for n in CONSTANT_NAMES}}


def from_preset(name: str, motor: Motor | None = None) -> CellFile:
    r"""The named preset as a cell, reproducing :meth:`Preset.nondimensional` exactly.

    The drag law is the rule the preset derives its constants by: ``"rod"`` (with its
    :math:`c'` and, if listed, :math:`\gamma`) for a rod-like preset, ``"lighthill"``
    with the helix's geometry (left-handed, as the presets' helix) otherwise.  Every
    constant the law does not reproduce bit for bit is stated in ``[constants]`` with the
    preset's value.  The preset's values, statuses and sources go into the comments.

    Parameters
    ----------
    name : str
        One of :func:`nflag.physical.presets.names`.
    motor : Motor or None, optional
        The drive (default: the *E. coli* motor rate of
        :data:`nflag.physical.species.E_COLI`, 100 Hz, which no preset holds).

    Returns
    -------
    CellFile
        The cell; ``cell.constants_si()`` equals the preset's seven SI constants.

    Raises
    ------
    ParameterError
        For an unknown preset, or one whose body is not the Stokes sphere.
    """
    from nflag import __version__
    from nflag.physical.species import E_COLI

    preset = presets.get(name)
    v = {x.symbol: x.value for x in preset.values}
    if (v["C_D"], v["C_R"]) != stokes_sphere_si(preset.scales):
        raise ParameterError(f"preset {name}: only a Stokes sphere body can be exported")
    if motor is None:
        motor = Motor("frequency", float(E_COLI.motor_rate.value))
    common = dict(name=preset.name, description=preset.description, N=preset.N,
                  shape="sphere", body_size=(v["R"],), viscosity=v["mu"], length=v["L"],
                  kappa=v["kappa"], motor=motor, printed=dict(preset.printed))
    if "c_prime" in v:
        law = dict(drag_law="rod", c_prime=v["c_prime"], gamma=v.get("gamma"))
    elif "filament_radius" in v:
        law = dict(drag_law="lighthill", pitch=v["pitch"], helix_radius=v["helix_radius"],
                   filament_radius=v["filament_radius"], handedness=-1)
    else:
        raise ParameterError(f"preset {name} has neither a rod prefactor c_prime nor a "
                             "filament radius: no drag law derives its constants")
    given = {n: v[n] for n in CONSTANT_NAMES}
    computed = CellFile(**common, **law, constants=given).law_constants()
    # Only what the law does not give exactly (same bits) is stated.
    constants = {n: x for n, x in given.items() if computed[n] != x}
    if law["drag_law"] == "rod" and law["gamma"] is None:
        # Without gamma a rod's axial drag is not modelled: the file must state it.
        constants["K_C"] = given["K_C"]
    comments = {_PRESET_KEYS[x.symbol]: f"{x.status}: {x.source}" for x in preset.values
                if x.symbol in _PRESET_KEYS}
    comments["motor.rotation"] = (f"{E_COLI.motor_rate.status}: {E_COLI.motor_rate.source} "
                                  f"({E_COLI.motor_rate.note}); not part of the preset")
    comments["drag.law"] = {"rod": "rod-like RFT of Section III A with c' (the preset's rule)",
                            "lighthill": "RFT of the helix with Lighthill's coefficients "
                                         "(the preset's rule)"}[law["drag_law"]]
    for n in CONSTANT_NAMES:
        if n in constants:
            comments[f"constants.{n}"] = (comments.get(f"constants.{n}", "") +
                                          " [stated: the drag law does not give it]")
    notes = [f"Cell file exported from preset {name} by nflag {__version__} "
             "(`nflag presets --export`).",
             "SI units; values with their status and source as comments.",
             "`nflag critical --cell FILE` reproduces `nflag critical --preset "
             f"{name}` exactly.", "", "Assumptions of the preset:",
             *[f"- {a}" for a in preset.assumptions], "", "Values of the preset not written "
             "below (documentation only):",
             *[f"- {x.symbol} = {x.value!r} {x.unit} ({x.status}: {x.source})"
               for x in preset.values
               if x.symbol not in _PRESET_KEYS or (_PRESET_KEYS[x.symbol].startswith(
                   "constants.") and x.symbol not in constants)
               or (law["drag_law"] == "rod" and x.symbol in ("pitch", "helix_radius"))]]
    return CellFile(**common, **law, constants=constants, notes=tuple(notes), comments=comments)


#: Species field -> the key of the cell file that holds it (nflag.physical.species).
_SPECIES_KEYS = {"body_length": "body.axial", "body_width": "body.equatorial",
                 "n_flagella": "N", "filament_length": "flagellum.length",
                 "helix_pitch": "flagellum.pitch", "helix_diameter": "flagellum.helix_radius",
                 "filament_diameter": "flagellum.filament_radius",
                 "hook_stiffness": "hook.kappa", "motor_rate": "motor.rotation"}


_SPECIES_HOW = {"body_length": "half the cell length", "body_width": "half the cell width",
                "helix_diameter": "half the helix diameter",
                "filament_diameter": "half the filament diameter"}


def from_species(species: Any, name: str | None = None) -> CellFile:
    r"""A cell of a species of :mod:`nflag.physical.species`, its gaps filled from *E. coli*.

    The prolate spheroid of the cell's length and width (semi-axes half of each,
    :meth:`~nflag.physical.spheroid.Spheroid.from_rod`; flagella on its equator), water
    (:data:`~nflag.physical.species.WATER`), the left-handed helix of the filament's
    length, pitch and diameter with Lighthill's coefficients, the hook stiffness and the
    motor rate: the inputs of :func:`nflag.physical.species.predict` with
    ``body="spheroid"``.  Each value's status and source (or "not found ... filled from
    *E. coli*") is a comment beside it.

    Parameters
    ----------
    species : Species
        The species (:data:`~nflag.physical.species.SALMONELLA`, ...).
    name : str or None, optional
        The cell's name (default: the species name in lower case, words joined by ``-``).

    Returns
    -------
    CellFile
        The cell, drag law ``"lighthill"``.
    """
    from nflag.physical import species as sp

    inputs = sp.model_inputs(species)
    v = inputs.values
    comments = {}
    for field_name, datum in species.data().items():
        if field_name in inputs.filled:
            other = getattr(sp.E_COLI, field_name)
            text = (f"not found for {species.name}; filled from E. coli: {other.status}"
                    f"{', ' + other.source if other.source else ''}")
            if datum.note:
                text += f" ({species.name}: {datum.note})"
        else:
            text = f"{datum.status}{', ' + datum.source if datum.source else ''}"
            if datum.note:
                text += f" ({datum.note})"
        how = _SPECIES_HOW.get(field_name)
        comments[_SPECIES_KEYS[field_name]] = f"{how}; {text}" if how else text
    comments["fluid.viscosity"] = "water, as in the paper's Discussion"
    comments["drag.law"] = "RFT of the helix with Lighthill's coefficients (no measured K_T)"
    comments["flagellum.handedness"] = "the normal (left-handed) form"
    shape = spheroid.Spheroid.from_rod(v["body_length"], v["body_width"])
    notes = (f"{species.name}: the values of the species table (nflag.physical.species),",
             "each with its status and BibTeX key (book/references.bib) as a comment;",
             "values not found for this species are filled from E. coli and say so.",
             "Body: the prolate spheroid of the cell's length and width (semi-axes half",
             "of each), flagella on its equator.  SI units.")
    return CellFile(
        name=name or "-".join(species.name.lower().replace(".", "").split()[:2]),
        description=f"{species.name} from the species table, gaps filled from E. coli",
        N=inputs.N, shape="spheroid", body_size=(shape.axial, shape.equatorial),
        viscosity=sp.WATER, length=v["filament_length"], drag_law="lighthill",
        pitch=v["helix_pitch"], helix_radius=0.5 * v["helix_diameter"],
        filament_radius=0.5 * v["filament_diameter"], handedness=-1,
        kappa=v["hook_stiffness"], motor=Motor("frequency", v["motor_rate"]),
        notes=notes, comments=comments)
