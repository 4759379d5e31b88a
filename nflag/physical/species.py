"""Morphology and motor data of peritrichous bacteria, each value with its source.

Every entry is a :class:`Datum` with a status: ``"measured"``, ``"estimate"``,
``"derived"`` (here: from numbers the cited work states; the note says how) or
``"assumption"`` (:mod:`nflag.physical.provenance`), or

* ``"not found"``: this book has no value pinned to a published source (it was written
  offline, from the sources in ``book/references.bib``); ``value`` is ``None``.  The
  note says when the quantity *has* been measured by a cited work whose number is not
  transcribed here.

``source`` is a BibTeX key of ``book/references.bib`` (empty for assumptions), so the
book cites it; the tests check that every key exists.  Nothing here is invented: a
value without a source is ``"not found"``.

:func:`model_inputs` turns a :class:`Species` into the inputs of the model, filling
every missing value with the *E. coli* one and saying so, and :func:`predict` gives the
critical frequencies (eq. (74) (label eq:153a), eq. (75) (label eq:153b)) for a spherical body of
the equivalent radius (:func:`nflag.physical.spheroid.equivalent_sphere_radius`, mobility rule) or
for the prolate spheroid with the cell's length and width
(:meth:`nflag.physical.spheroid.Spheroid.from_rod`), flagella in its equatorial plane.  The
flagellum constants, propulsion included, come from RFT of the helix with Lighthill's coefficients
(as the ``ecoli-rft`` preset): no other species has a measured propulsion constant :math:`K_T`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import Literal, get_args

from nflag.constants import BodyDrag, FlagellumConstants
from nflag.model.rft import DragCoefficients, flagellum_constants, helix
from nflag.physical import provenance
from nflag.physical.estimate import frequencies
from nflag.physical.spheroid import Spheroid, body_drag, equivalent_sphere_radius
from nflag.validation import ParameterError

__all__ = [
    "B_SUBTILIS",
    "E_COLI",
    "QUANTITIES",
    "SALMONELLA",
    "SPECIES",
    "STATUSES",
    "Datum",
    "ModelInputs",
    "Species",
    "model_inputs",
    "predict",
]

#: The statuses of :mod:`nflag.physical.provenance`, and "not found".
Status = Literal[provenance.Status, "not found"]
STATUSES: tuple[Status, ...] = get_args(Status)

#: Viscosity of water (Pa s), as in the paper's Discussion.
WATER = 1e-3


@dataclass(frozen=True)
class Datum:
    """One value: ``value`` in ``unit`` (``None`` when ``status == "not found"``)."""

    value: float | None
    unit: str
    status: Status
    source: str = ""
    note: str = ""

    def __post_init__(self) -> None:
        if self.status not in STATUSES:
            raise ParameterError(f"status must be one of {STATUSES}, got {self.status!r}")
        if (self.value is None) != (self.status == "not found"):
            raise ParameterError("a value is None exactly when its status is 'not found'")
        if self.value is not None and not (math.isfinite(self.value) and self.value > 0):
            raise ParameterError(f"a value must be finite and positive, got {self.value!r}")
        if self.status in provenance.SOURCED and not self.source:
            raise ParameterError(f"a {self.status} value needs a source")


def _nf(unit: str, note: str = "", source: str = "") -> Datum:
    return Datum(None, unit, "not found", source, note)


@dataclass(frozen=True)
class Species:
    """The quantities the model needs, for one species (SI units except where stated)."""

    name: str
    body_length: Datum
    body_width: Datum
    n_flagella: Datum
    filament_length: Datum
    helix_pitch: Datum
    helix_diameter: Datum
    filament_diameter: Datum
    hook_stiffness: Datum
    motor_rate: Datum

    def data(self) -> dict[str, Datum]:
        """The :class:`Datum` entries by field name.

        Returns
        -------
        dict of str to Datum
            Every field but ``name`` (``body_length``, ..., ``motor_rate``), SI values.
        """
        return {f.name: getattr(self, f.name) for f in fields(self) if f.name != "name"}


#: Field name -> (label, unit shown in tables, factor from SI to that unit).
QUANTITIES: dict[str, tuple[str, str, float]] = {
    "body_length": ("body length", "µm", 1e6),
    "body_width": ("body width", "µm", 1e6),
    "n_flagella": ("flagella", "", 1.0),
    "filament_length": ("filament length", "µm", 1e6),
    "helix_pitch": ("helix pitch", "µm", 1e6),
    "helix_diameter": ("helix diameter", "µm", 1e6),
    "filament_diameter": ("filament diameter", "nm", 1e9),
    "hook_stiffness": ("hook stiffness κ", "N·m", 1.0),
    "motor_rate": ("motor (bundle) rate", "Hz", 1.0),
}

E_COLI = Species(
    name="Escherichia coli",
    body_length=Datum(2.5e-6, "m", "measured", "darnton2007", "swimming cells, mean"),
    body_width=Datum(0.88e-6, "m", "measured", "darnton2007", "swimming cells, mean"),
    n_flagella=Datum(4.0, "1", "measured", "berg2003", "'four, on average'"),
    filament_length=Datum(10e-6, "m", "estimate", "lauga2009",
                          "typical length used by the paper (Section III A)"),
    helix_pitch=Datum(2.3e-6, "m", "measured", "darnton2007",
                      "normal (left-handed) form, as quoted by Darnton et al. from earlier "
                      "measurements"),
    helix_diameter=Datum(0.4e-6, "m", "measured", "darnton2007",
                         "normal form, as quoted by Darnton et al."),
    filament_diameter=Datum(20e-9, "m", "assumption", "",
                            "commonly quoted; enters the RFT coefficients only through a "
                            "logarithm"),
    hook_stiffness=Datum(5e-21, "N m", "estimate", "ishimoto2019",
                         "the paper's choice in its range 2.9–8.7 × 10⁻²¹ N·m, estimated from "
                         "hook bending stiffness and length (Son et al. 2013; Riley et al. "
                         "2018)"),
    motor_rate=Datum(100.0, "Hz", "measured", "lowe1987",
                     "bundle rotation 'over 100 Hz' (as summarised by Macnab 1996)"),
)

SALMONELLA = Species(
    name="Salmonella enterica sv. Typhimurium",
    body_length=_nf("m"),
    body_width=_nf("m"),
    n_flagella=_nf("1"),
    filament_length=_nf("m"),
    helix_pitch=Datum(2.45e-6, "m", "derived", "magariyama2001",
                      "their swimming distance per bundle turn, 0.27 µm, is stated to be "
                      "11 % of the flagellar pitch"),
    helix_diameter=_nf("m"),
    filament_diameter=_nf("m"),
    hook_stiffness=_nf("N m", "no measurement found for this species"),
    motor_rate=_nf("Hz", "bundle rotation rate measured (laser dark-field), value not "
                   "transcribed here", "magariyama2001"),
)

B_SUBTILIS = Species(
    name="Bacillus subtilis",
    body_length=_nf("m"),
    body_width=_nf("m"),
    n_flagella=Datum(26.0, "1", "measured", "guttenplan2013",
                     "flagellar basal bodies per cell, on average (not all need carry a "
                     "filament)"),
    filament_length=_nf("m"),
    helix_pitch=_nf("m"),
    helix_diameter=_nf("m"),
    filament_diameter=_nf("m"),
    hook_stiffness=_nf("N m", "no measurement found for this species"),
    motor_rate=_nf("Hz"),
)

SPECIES: tuple[Species, ...] = (E_COLI, SALMONELLA, B_SUBTILIS)


@dataclass(frozen=True)
class ModelInputs:
    """The values :func:`predict` uses (SI) and the fields filled from *E. coli*."""

    species: str
    values: dict[str, float]
    filled: tuple[str, ...]

    @property
    def N(self) -> int:
        return round(self.values["n_flagella"])

    @property
    def spheroid(self) -> Spheroid:
        """The prolate spheroid with the cell's length and width (m)."""
        return Spheroid.from_rod(self.values["body_length"], self.values["body_width"])


def model_inputs(species: Species, fallback: Species = E_COLI) -> ModelInputs:
    """Every model input of ``species``; a ``"not found"`` value is taken from ``fallback``.

    Parameters
    ----------
    species : Species
        The species whose data are used.
    fallback : Species, optional
        The species whose values replace missing ones (default :data:`E_COLI`).

    Returns
    -------
    ModelInputs
        ``values``, the SI value of every field of :meth:`Species.data` (metres, N m,
        Hz, a count), and ``filled``, the names of the fields taken from ``fallback``.

    Raises
    ------
    ParameterError
        If a value is missing from both species.
    """
    values: dict[str, float] = {}
    filled: list[str] = []
    for name, datum in species.data().items():
        if datum.value is None:
            other = getattr(fallback, name)
            if other.value is None:
                raise ParameterError(f"{fallback.name} has no {name} to fall back on")
            values[name] = other.value
            filled.append(name)
        else:
            values[name] = datum.value
    return ModelInputs(species.name, values, tuple(filled))


def _flagellum(inputs: ModelInputs, length_unit: float) -> FlagellumConstants:
    """RFT constants of the species' helix (Lighthill's coefficients) in units of
    ``length_unit``."""
    v = {k: x / length_unit for k, x in inputs.values.items()
         if k in ("filament_length", "helix_pitch", "helix_diameter", "filament_diameter")}
    radius = 0.5 * v["helix_diameter"]
    psi = math.atan(2.0 * math.pi * radius / v["helix_pitch"])
    drag = DragCoefficients.lighthill(v["helix_pitch"], 0.5 * v["filament_diameter"], psi)
    return flagellum_constants(helix(v["filament_length"], v["helix_pitch"], radius, -1), drag)


def predict(
    species: Species | ModelInputs,
    body: Literal["sphere", "spheroid"] = "sphere",
    model: Literal["paper", "exact"] = "exact",
    viscosity: float = WATER,
) -> dict[str, float]:
    r"""Critical frequencies (Hz) of ``species``, keys ``nu0T, nu0T3, nu0R, nu0R3``.

    The flagellum constants are those of RFT of the left-handed helix
    (:func:`~nflag.model.rft.flagellum_constants`, Lighthill's coefficients), the
    hook stiffness is :math:`\kappa/(\mu\ell^3)` with time unit 1 s, and the
    frequencies are those of :func:`nflag.physical.estimate.frequencies`
    (eq. (74), eq. (75); labels eq:153a, eq:153b, for ``model="paper"``).

    Parameters
    ----------
    species : Species or ModelInputs
        A species (missing values filled from *E. coli* by :func:`model_inputs`) or
        inputs already made.
    body : {"sphere", "spheroid"}, optional
        ``"sphere"`` (default): a sphere of the mobility-equivalent radius
        :math:`R_{eq}` (:func:`~nflag.physical.spheroid.equivalent_sphere_radius`) with
        the flagella on its equator, length unit :math:`\ell = R_{eq}`; ``"spheroid"``:
        the prolate spheroid of the cell's length and width, symmetry axis normal to
        the flagellar plane, length unit :math:`\ell` its equatorial radius (where the
        flagella are attached).
    model : {"paper", "exact"}, optional
        Critical rates of the paper's closed forms or the first-principles crossings
        (default ``"exact"``).
    viscosity : float, optional
        Dynamic viscosity :math:`\mu` in Pa s (default :data:`WATER`, 1e-3).

    Returns
    -------
    dict of str to float
        ``nu0T, nu0T3, nu0R, nu0R3`` (signed, Hz) and ``R``, the length unit
        :math:`\ell` in metres.

    Raises
    ------
    ParameterError
        If ``body`` is unknown or the inputs are invalid.
    """
    inputs = species if isinstance(species, ModelInputs) else model_inputs(species)
    shape = inputs.spheroid
    if body == "sphere":
        unit = equivalent_sphere_radius(shape)
        drag = BodyDrag()
    elif body == "spheroid":
        unit = shape.equatorial
        drag = body_drag(shape, length_unit=unit, viscosity=viscosity)
    else:
        raise ParameterError(f"body must be 'sphere' or 'spheroid', got {body!r}")
    flagellum = _flagellum(inputs, unit)
    # kappa in the engine's unit mu l^3 / T with T = 1 s (nflag.physical.units).
    kappa = inputs.values["hook_stiffness"] / (viscosity * unit**3)
    out = frequencies(inputs.N, flagellum, kappa, drag, model=model)
    out["R"] = unit
    return out
