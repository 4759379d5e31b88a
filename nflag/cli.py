r"""The ``nflag`` command line: spectra, critical rates, the ratio r and the presets.

Commands (``nflag COMMAND --help`` for each):

``eigen``
    The :math:`2N` eigenvalues of the first-principles linearisation of the regular
    polygon (:func:`nflag.model.linear.linear_system`, eq:90c), each with the paper's branch
    name (``A_T``, ``A_T3``, ``A_R``, ``A_R3`` or ``kappa/k_F``, from
    :func:`nflag.polygon.symmetry.labelled_spectrum`) and the rigid-body motion it carries
    (:mod:`nflag.model.modes`).  A torque drive (Appendix B, ``--M0``) is linearised by
    :func:`nflag.model.modes.cell_modes`; its modes carry no branch name.
``critical``
    The critical rotation rates :math:`\omega_{0T}, \omega_{0T3}, \omega_{0R},
    \omega_{0R3}` (eq:153a, eq:153b; ``--model exact`` for the first-principles
    crossings) and the first onset of instability for :math:`\omega_0 > 0`, real or
    oscillatory (``onset_*``, :func:`nflag.polygon.onset.first_onset`), whose branch is the
    ``most_unstable`` mode; with ``--preset`` also the frequencies
    :math:`\nu = \omega/2\pi` in Hz.
``ratio``
    :math:`r = \omega_{0T}/\omega_{0R}` for rod-like flagella (Section 3A, eq:153c).
``presets``
    The named parameter sets of :mod:`nflag.physical.presets` with their values and sources;
    ``--export NAME`` writes one as a cell file (:mod:`nflag.physical.cellfile`).

``--hydrodynamics stokeslet`` (``eigen`` and ``critical``, rotation drive) replaces
resistive-force theory by the whole cell's regularised-Stokeslet resistance with every
hydrodynamic interaction (:mod:`nflag.stokeslets.stability`; needs ``--preset`` or
``--cell`` with a helix and a sphere): the same JSON keys plus ``hydrodynamics`` and
``discretisation`` (``--body-points``, ``--per-turn``, ``--phases``, ``--gap``; defaults
:data:`nflag.stokeslets.defaults.DEFAULT_RESOLUTION`), a progress bar on a terminal, and
minutes per call at the default discretisation.  The default, ``rft``, prints exactly
what it printed before the option existed.

Input is either nondimensional (``--kC ... --KF``, ``--kappa``, optional ``--CD``,
``--CR``; units :math:`R = \mu = 1`), a dimensional ``--preset`` or a cell file
``--cell FILE`` (SI units, :mod:`nflag.physical.cellfile`; its motor is the default drive
of ``eigen``); mixing them is an error.  Plain text goes to stdout by default;
``--json`` prints exactly one JSON object on stdout instead.  Errors name the parameter
and its allowed range, go to stderr and exit with status 2; there is no traceback for bad
input.  Output to a pipe that closes early ends quietly with status 141.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from nflag import __version__
from nflag.compare import is_real
from nflag.constants import TORQUE_MODELS, BodyDrag, FlagellumConstants
from nflag.model import modes
from nflag.model.balance import solve
from nflag.physical import cellfile, presets
from nflag.physical.units import Scales, frequency_from_rate, rate_from_frequency, to_nondimensional
from nflag.polygon import closed_form, onset, rods, symmetry
from nflag.polygon.affine import scale_onset
from nflag.polygon_cell import PolygonCell
from nflag.stokeslets.defaults import DEFAULT_RESOLUTION
from nflag.validation import ParameterError, require_positive

__all__ = ["build_parser", "main"]

PROG = "nflag"
EXIT_USAGE = 2
#: Exit status when stdout is closed early (``nflag ... | head``): 128 + SIGPIPE, as the
#: shell reports for any program killed by a broken pipe.
EXIT_BROKEN_PIPE = 141

#: Largest N linearised densely.  The dense Jacobian is (2N+6)^2 and its eigenvectors
#: cost O(N^3): measured on a 2-core machine, 4 s at N = 400, 39 s at N = 800, 145 s at
#: N = 1200 (and N = 10^6 would need ~64 TB).  Larger regular polygons go through the
#: O(N) symmetry blocks, ``--method structured``.
DENSE_MAX_N = 500

# Option -> FlagellumConstants field (eq:90a1).
_CONSTANTS = {"kC": "k_C", "KC": "K_C", "kT": "k_T", "KT": "K_T",
              "kD": "k_D", "kF": "k_F", "KF": "K_F"}
_NONDIMENSIONAL = (*_CONSTANTS, "CD", "CR", "kappa")

Result = tuple[dict[str, Any], str]


class _UsageError(Exception):
    """An argument problem found after parsing (reported like argparse's own errors)."""


def _finite_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a real number, got {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(
            f"must be finite (allowed range (-inf, inf), no nan), got {text!r}"
        )
    return value


def _flagellum_count(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be an integer >= 2, got {text!r}") from None
    if value < 2:
        raise argparse.ArgumentTypeError(f"must be an integer >= 2, got {text!r}")
    return value


def _add_output(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", action="store_true",
                        help="print exactly one JSON object on stdout instead of text")


def _add_constants(parser: argparse.ArgumentParser, *, kappa: bool = True) -> None:
    nd = parser.add_argument_group(
        "nondimensional input (cell radius R = 1, viscosity mu = 1; eq:90a1)")
    for option, name in (("kC", "k_C, transverse drag (< 0)"),
                         ("KC", "K_C, axial drag (< 0)"),
                         ("kT", "k_T, transverse force-rotation coupling"),
                         ("KT", "K_T, axial propulsion (< 0: omega0 > 0 pushes)"),
                         ("kD", "k_D, chiral coupling (0 for a rod)"),
                         ("kF", "k_F, transverse rotational drag (< 0)"),
                         ("KF", "K_F, axial rotational drag (<= 0; 0 = active rod)")):
        nd.add_argument(f"--{option}", type=_finite_float, metavar="X", help=name)
    nd.add_argument("--CD", type=_finite_float, metavar="X",
                    help="body translational drag C_D (< 0; default -6 pi, a sphere)")
    nd.add_argument("--CR", type=_finite_float, metavar="X",
                    help="body rotational drag C_R (< 0; default -8 pi, a sphere)")
    if kappa:
        nd.add_argument("--kappa", type=_finite_float, metavar="X",
                        help="hook spring constant kappa (> 0)")
    dim = parser.add_argument_group("dimensional input (SI)")
    dim.add_argument("--preset", metavar="NAME",
                     help=f"a named parameter set: {', '.join(presets.names())} "
                          "(see `nflag presets`)")
    dim.add_argument("--cell", metavar="FILE",
                     help="a cell file in SI units (TOML; `nflag presets --export NAME` "
                          "writes an example)")
    parser.add_argument("--N", type=_flagellum_count, metavar="N",
                        help="number of flagella, an integer >= 2 (default: the preset's N)")


@dataclass(frozen=True)
class _Inputs:
    """The resolved, validated, nondimensional problem."""

    N: int
    flagellum: FlagellumConstants
    body: BodyDrag
    kappa: float
    #: The dimensional source: a named preset or a cell file (both give a name, N, the
    #: scales and the printed frequencies).
    preset: presets.Preset | cellfile.CellFile | None
    regularised: tuple[str, ...]

    def polygon(self, kappa: float | None = None, **drive: Any) -> PolygonCell:
        """The problem as a :class:`~nflag.polygon_cell.PolygonCell` (at hook stiffness
        ``kappa``, default the input's, with the drive and torque model given, if any)."""
        return PolygonCell(self.N, self.flagellum, self.kappa if kappa is None else kappa,
                           body=self.body, **drive)

    @property
    def scales(self) -> Scales | None:
        return None if self.preset is None else self.preset.scales

    def describe(self) -> dict[str, Any]:
        return {
            "N": self.N,
            "preset": None if self.preset is None else self.preset.name,
            "units": ("nondimensional (R = mu = 1, time unit 1 s: rates in rad/s)"
                      if self.preset else "nondimensional (R = mu = 1)"),
            "constants": self.flagellum.as_dict(),
            "C_D": _drag_entry(self.body.C_D),
            "C_R": _drag_entry(self.body.C_R),
            "kappa": self.kappa,
            "regularised": list(self.regularised),
        }


def _drag_entry(value: Any) -> float | list[float]:
    """A body drag for the JSON output: one number, or three per axis (a spheroid)."""
    arr = np.asarray(value, dtype=float)
    return float(arr) if arr.ndim == 0 else [float(x) for x in arr]


def _resolve(args: argparse.Namespace, *, kappa: bool = True) -> _Inputs:
    """Nondimensional inputs from the constants, ``--preset`` or ``--cell`` (one of them)."""
    given = [opt for opt in _NONDIMENSIONAL if getattr(args, opt, None) is not None]
    if args.preset is not None and args.cell is not None:
        raise _UsageError(f"give --preset or --cell, not both (got --preset {args.preset} "
                          f"and --cell {args.cell})")
    if args.preset is not None or args.cell is not None:
        option = (f"--preset {args.preset}" if args.preset is not None
                  else f"--cell {args.cell}")
        if given:
            raise _UsageError(
                f"inconsistent units: --{given[0]} is a nondimensional input and cannot be "
                f"combined with {option} (dimensional SI values); give one or "
                "the other"
            )
        preset = (presets.get(args.preset) if args.preset is not None
                  else cellfile.load(args.cell))
        nd = preset.nondimensional()
        return _Inputs(args.N or nd.N, nd.flagellum, nd.body, nd.kappa, preset, nd.regularised)
    missing = [f"--{opt}" for opt in _CONSTANTS if getattr(args, opt) is None]
    if kappa and args.kappa is None:
        missing.append("--kappa")
    if args.N is None:
        missing.append("--N")
    if missing:
        raise _UsageError(
            f"missing {', '.join(missing)}: give all seven constants of eq:90a1 "
            "(--kC --KC --kT --KT --kD --kF --KF), --N and --kappa, or --preset NAME, or "
            "--cell FILE"
        )
    flagellum = FlagellumConstants(**{name: getattr(args, opt) for opt, name in _CONSTANTS.items()})
    body = BodyDrag(C_D=-6.0 * math.pi if args.CD is None else args.CD,
                    C_R=-8.0 * math.pi if args.CR is None else args.CR)
    kappa_value = float(require_positive("kappa", args.kappa)) if kappa else 1.0
    return _Inputs(args.N, flagellum, body, kappa_value, None, ())


def _complex_entry(value: complex) -> dict[str, float]:
    if not (math.isfinite(value.real) and math.isfinite(value.imag)):
        raise ParameterError(f"an eigenvalue overflows a float ({value}): give a smaller "
                             "--kappa and drive (the eigenvalues scale with both)")
    return {"real": float(value.real), "imag": float(value.imag)}


def _homogeneous_scale(
    kappa: float, option: str, drive: float
) -> tuple[float, tuple[float, float]]:
    """``s`` and ``(kappa/s, drive/s)`` with ``s = max(kappa, |drive|)``.

    The rates of change are linear in the hook torques and the drive together (the
    balance is linear in the velocities, forced by kappa * angle and by omega0 or M0), so
    the Jacobian is homogeneous of degree one: J(kappa, drive) = s J(kappa/s, drive/s).
    Solving at unit scale keeps kappa = 1e300 or omega0 = 1e160 exact instead of
    overflowing inside the balance.
    """
    s = max(kappa, abs(drive))
    if kappa / s < 1e-290:
        raise ParameterError(
            f"{option} = {drive:g} is more than 1e290 times kappa = {kappa:g}: the hook "
            "torques vanish against the drive in double precision (allowed range "
            f"|{option.lstrip('-')}| / kappa < 1e290)")
    return s, (kappa / s, drive / s)


#: Smallest size, relative to the spectral radius, at which a dense eigenvalue of a
#: motion-free mode is trusted: the eigensolver's error is about 1e-16 of the radius
#: (times the eigenvector conditioning), so below 1e-8 of it such an eigenvalue would
#: keep fewer than about eight digits.
RESOLVED_FRACTION = 1e-8


def _check_resolved(found: Sequence[modes.Mode], kappa: float, option: str, drive: float) -> None:
    """Refuse a dense spectrum whose motion-free eigenvalues are round-off.

    When the hook stiffness and the drive are decades apart (kappa = 1, omega0 = 1e160;
    M0 / kappa = 1e16), the 2N - 6 motion-free modes (kappa/k_F for a rotation drive)
    are far below the round-off of the largest eigenvalue and a dense eigensolver returns
    noise for them.  The modes that carry motion may be near zero legitimately (at an
    onset) and are not held to this.
    """
    radius = max(abs(m.eigenvalue) for m in found)
    small = [abs(m.eigenvalue) for m in found if m.kind == "none"]
    if radius > 0 and small and min(small) < RESOLVED_FRACTION * radius:
        alternative = ("use --method structured, exact for every eigenvalue"
                       if option == "--omega0" else
                       "bring --M0 and --kappa closer (the spectrum scales with both)")
        raise ParameterError(
            f"the dense spectrum cannot resolve the motion-free eigenvalues at kappa = "
            f"{kappa:g}, {option.lstrip('-')} = {drive:g}: they are {min(small) / radius:.1e} "
            f"of the largest, below the eigensolver's round-off; {alternative}")


def _drive_value(option: str, value: float, given: float, unit: str) -> float:
    """A dimensional drive converted to the engine's units, refused by name if that
    overflows a float."""
    if not math.isfinite(value):
        raise ParameterError(f"{option} = {given:g} {unit} is beyond double precision in the "
                             f"engine's units (mu R^3 per second); give a smaller {option}")
    return value


# --------------------------------------------------------------------------------------
# eigen


def _cmd_eigen(args: argparse.Namespace) -> Result:
    _check_hydrodynamics(args)
    inputs = _resolve(args)
    drives = [opt for opt in ("omega0", "nu0", "M0") if getattr(args, opt) is not None]
    if not drives and isinstance(inputs.preset, cellfile.CellFile):
        # The cell file's motor is the drive unless the command line gives one; it goes
        # through the same options (and conversions) as if typed.
        motor = inputs.preset.motor
        option = {"frequency": "nu0", "rate": "omega0", "torque": "M0"}[motor.kind]
        args = argparse.Namespace(**{**vars(args), option: motor.value})
        drives = [option]
    if len(drives) != 1:
        raise _UsageError("give exactly one of --omega0 (or --nu0 with --preset or --cell) "
                          "and --M0")
    if args.nu0 is not None and inputs.preset is None:
        raise _UsageError("inconsistent units: --nu0 is in Hz and needs --preset or --cell; "
                          "nondimensional input takes --omega0")
    if args.M0 is None and args.torque_model is not None:
        raise _UsageError("--torque-model applies to a torque drive: give --M0")
    if args.M0 is not None and args.method == "structured":
        raise _UsageError("--method structured is the rotation-driven spectrum; a torque "
                          "drive (--M0) is linearised densely")
    if args.hydrodynamics == "stokeslet":
        return _stokeslet_eigen(args, inputs)
    N, kappa = inputs.N, inputs.kappa
    if N > DENSE_MAX_N and (args.M0 is not None or args.method == "dense"):
        alternative = ("a torque drive (--M0) has no structured method; give N <= "
                       f"{DENSE_MAX_N}" if args.M0 is not None else
                       "use --method structured (the O(N) symmetry blocks of eq:150a-b, "
                       "the same eigenvalues)")
        raise _UsageError(
            f"--N {N} is too large for the dense linearisation (allowed N <= {DENSE_MAX_N}: "
            f"its {2 * N}x{2 * N} eigenproblem is O(N^3), about 40 s at N = 800 and growing "
            f"as N^3 on a 2-core machine); {alternative}")
    drive: dict[str, Any]
    entries: list[dict[str, Any]] = []
    if args.M0 is None:
        # With a preset the time unit is 1 s, so a rate in rad/s is the engine's rate.
        omega0 = (_drive_value("--nu0", rate_from_frequency(args.nu0, inputs.scales), args.nu0,
                               "Hz") if args.nu0 is not None else args.omega0)
        drive = {"type": "rotation", "omega0": omega0}
        scale, (kappa_s, omega0_s) = _homogeneous_scale(kappa, "--omega0", omega0)
        cell = inputs.polygon(kappa_s, omega0=omega0_s)
        if args.method == "structured":
            labels = cell.labelled_spectrum()
            for value, label, axis in labels:
                entries.append({**_complex_entry(scale * value), "label": label,
                                "kind": "none" if label == symmetry.HOOK else None,
                                "axis": None if axis is None else
                                ("z" if axis == "z" else "in-plane")})
        else:
            found = cell.modes()
            _check_resolved(found, kappa, "--omega0", omega0)
            for mode in found:
                entries.append({**_complex_entry(scale * mode.eigenvalue), "label": mode.label,
                                "kind": mode.kind, "axis": mode.axis})
    else:
        M0 = (_drive_value("--M0", to_nondimensional("M0", args.M0, inputs.scales), args.M0,
                           "N m") if inputs.preset is not None else args.M0)
        model = args.torque_model or "axis"
        scale, (kappa_s, M0_s) = _homogeneous_scale(kappa, "--M0", M0)
        cell = inputs.polygon(kappa_s, M0=M0_s, torque_model=model)
        rest = cell.cell()
        spin = scale * float(solve(rest, rest.rest_frames).w[0, 2])
        drive = {"type": "torque", "M0": M0, "torque_model": model,
                 "equilibrium_spin": spin}
        # The paper's branch names belong to the rotation drive (labelled_spectrum); a
        # torque-driven mode is named by the motion it carries only.
        found = cell.modes()
        _check_resolved(found, kappa, "--M0", M0)
        for mode in found:
            entries.append({**_complex_entry(scale * mode.eigenvalue), "label": None,
                            "kind": mode.kind, "axis": mode.axis})
    payload = {
        "command": "eigen",
        **inputs.describe(),
        "drive": drive,
        "method": "structured" if args.method == "structured" and args.M0 is None else "dense",
        **_spectrum_fields(entries),
    }
    return payload, _eigen_text(payload)


def _spectrum_fields(entries: list[dict[str, Any]]) -> dict[str, Any]:
    """The eigenvalue entries sorted by decreasing real part, with the stability verdict."""
    # A degenerate real eigenvalue comes out of the dense solver with an imaginary part of
    # round-off size (1e-17 of the radius); a reader (or `imag == 0`) should see it real.
    real = is_real([complex(e["real"], e["imag"]) for e in entries])
    for e, zero in zip(entries, real, strict=True):
        if zero:
            e["imag"] = 0.0
    entries.sort(key=lambda e: (-e["real"], -e["imag"]))
    max_real = entries[0]["real"]
    return {"eigenvalues": entries, "max_real": max_real,
            "unstable_count": sum(e["real"] > 0 for e in entries), "stable": max_real < 0}


def _drive_text(drive: dict[str, Any]) -> str:
    if drive["type"] == "rotation":
        return f"rotation drive omega0 = {drive['omega0']:.10g}"
    return (f"torque drive M0 = {drive['M0']:.10g} ({drive['torque_model']} model), "
            f"equilibrium spin = {drive['equilibrium_spin']:.10g}")


def _discretisation_text(p: dict[str, Any]) -> list[str]:
    """The Stokeslet settings line (nothing for resistive-force theory)."""
    if p.get("hydrodynamics") != "stokeslet":
        return []
    d = p["discretisation"]
    return [f"hydrodynamics: regularised Stokeslets, whole cell with interactions "
            f"({d['body_points']} sphere points, {d['per_turn']} segments per turn, "
            f"{d['phases']} spin phases, base gap {d['gap']:g} R, {d['unknowns']} unknowns; "
            f"finite-difference step {d['step']:g} rad)"]


def _eigen_text(p: dict[str, Any]) -> str:
    head = f"N = {p['N']}, {_drive_text(p['drive'])}, kappa = {p['kappa']:.10g}"
    if p["preset"]:
        head += f" (preset {p['preset']}; rates in 1/s)"
    lines = [head, *_discretisation_text(p),
             f"{len(p['eigenvalues'])} eigenvalues ({p['method']}), decreasing real part:",
             f"  {'#':>4}  {'real':>18}  {'imag':>18}  {'label':<10} {'kind':<21} axis"]
    for i, e in enumerate(p["eigenvalues"], 1):
        lines.append(f"  {i:>4}  {e['real']:>18.10e}  {e['imag']:>18.10e}  "
                     f"{e['label'] or '-':<10} {e['kind'] or '-':<21} {e['axis'] or '-'}")
    verdict = "stable" if p["stable"] else f"UNSTABLE ({p['unstable_count']} growing modes)"
    lines.append(f"max real part {p['max_real']:.10e}: {verdict}")
    return "\n".join(lines)


# --------------------------------------------------------------------------------------
# critical


def _cmd_critical(args: argparse.Namespace) -> Result:
    _check_hydrodynamics(args)
    inputs = _resolve(args)
    if args.hydrodynamics == "stokeslet":
        return _stokeslet_critical(args, inputs)
    args = argparse.Namespace(**{**vars(args), "model": args.model or "paper"})
    f, kappa = inputs.flagellum, inputs.kappa
    # eq:153a divides by K_T k_T and eq:153b by K_T (k_T + k_F); the exact crossings need
    # only k_T (k_T + k_F) + k_D^2 != 0, which closed_form.critical_rates checks.
    if args.model == "paper" and f.k_T == 0.0:
        raise ParameterError("k_T must be nonzero for the paper's critical rates (eq:153a "
                             "divides by K_T k_T; allowed range k_T != 0; --model exact "
                             "needs only k_T (k_T + k_F) + k_D^2 != 0)")
    if args.model == "paper" and f.k_T + f.k_F == 0.0:
        raise ParameterError("k_T + k_F must be nonzero for the paper's critical rates "
                             "(eq:153b divides by K_T (k_T + k_F))")
    if f.K_T == 0.0:
        raise ParameterError("K_T must be nonzero for a critical rate: without propulsion "
                             "there is no instability (allowed range K_T != 0)")
    # Every rate is linear in kappa (J(kappa, omega0) = kappa J(1, omega0/kappa)), so the
    # rates are computed at kappa = 1 and scaled: exact for any representable kappa.
    unit = inputs.polygon(1.0).critical_rates(model=args.model)
    payload: dict[str, Any] = {"command": "critical", **inputs.describe(), "model": args.model}
    warnings = []
    real: dict[str, float] = {}
    for name in closed_form.RATE_NAMES:
        value = complex(np.asarray(unit[name]))
        if not (math.isfinite(value.real) and math.isfinite(value.imag)):
            raise ParameterError(
                f"{name} is not finite ({value}): check k_T != 0 and k_T + k_F != 0"
            )
        if value.imag != 0.0:
            payload[name] = None
            warnings.append(f"{name}: no real critical rate in model {args.model!r} (the "
                            f"block's crossing rates are complex, {kappa * value:.6g}); "
                            "see onset_kind")
        else:
            payload[name] = real[name] = float(scale_onset(kappa, value.real, name))
    if args.model == "exact":
        first = inputs.polygon().first_onset()
    else:
        # The paper's blocks are triangular (eq:131a, eq:133): every onset is a real
        # crossing, the smallest positive closed-form rate.
        positive = {k: v for k, v in real.items() if v > 0}
        search = "every omega0 > 0: the four closed forms eq:153a-b"
        first = (onset.Onset.real_crossing(min(positive, key=positive.__getitem__),
                                           min(positive.values()), search)
                 if positive else onset.Onset.none(search))
    payload.update(first.as_dict())
    payload["most_unstable"] = first.branch
    if first.omega0 is None:
        warnings.append("no instability for any omega0 > 0 "
                        f"({first.search}); with K_T k_T < 0 the flagella push at omega0 < 0")
    elif first.kind == "oscillatory":
        warnings.append(f"the first onset is oscillatory: a complex pair of the {first.block} "
                        f"block crosses at omega0 = {first.omega0:.6g} with frequency "
                        f"{first.frequency:.6g}, before any real critical rate")
    if inputs.preset is not None:
        _add_frequencies(payload, inputs)
    payload["warnings"] = warnings
    return payload, _critical_text(payload)


def _add_frequencies(payload: dict[str, Any], inputs: _Inputs) -> None:
    """The rates as frequencies nu = omega/2pi in Hz (time unit 1 s), and the printed ones."""
    for name in closed_form.RATE_NAMES:
        nu = "nu" + name.removeprefix("omega")
        payload[nu] = (None if payload[name] is None
                       else frequency_from_rate(payload[name], inputs.scales))
    for key, hz in (("onset_omega0", "onset_nu0_Hz"), ("onset_frequency", "onset_frequency_Hz")):
        payload[hz] = (None if payload[key] is None
                       else frequency_from_rate(payload[key], inputs.scales))
    if inputs.preset.printed and inputs.N == inputs.preset.N:
        payload["printed_frequencies_Hz"] = dict(inputs.preset.printed)


def _critical_text(p: dict[str, Any]) -> str:
    head = f"critical rotation rates (model {p['model']}), N = {p['N']}, kappa = {p['kappa']:.6g}"
    if p["preset"]:
        head += f", preset {p['preset']}"
    lines = [head, *_discretisation_text(p)]
    printed = p.get("printed_frequencies_Hz", {})
    for name in closed_form.RATE_NAMES:
        value = p[name]
        text = "no real value" if value is None else f"{value:.10g}"
        line = f"  {name:<9} = {text}"
        if p["preset"] and value is not None:
            nu = "nu" + name.removeprefix("omega")
            line += f" rad/s   {nu:<6} = {p[nu]:.6f} Hz"
            if nu in printed:
                line += f"   (printed {printed[nu]})"
        lines.append(line)
    if p["onset_omega0"] is None:
        lines.append("first onset: none for omega0 > 0")
    else:
        line = f"first onset: omega0 = {p['onset_omega0']:.10g}, {p['onset_kind']}"
        if p["onset_kind"] == "oscillatory":
            line += f" (frequency {p['onset_frequency']:.6g})"
        line += f", {p['onset_block']} block"
        if p["preset"]:
            line += f"; nu0 = {p['onset_nu0_Hz']:.6f} Hz"
        lines.append(line)
    lines.append(f"most unstable: {p['most_unstable'] or 'none'}")
    lines += [f"warning: {w}" for w in p["warnings"]]
    return "\n".join(lines)


# --------------------------------------------------------------------------------------
# --hydrodynamics stokeslet

_DISCRETISATION = ("body_points", "per_turn", "gap", "phases")
#: How the first onset is found for the Stokeslet cell, stated in every result.
_STOKESLET_SEARCH = ("every omega0 > 0: the interacting Jacobian is affine in omega0, so its "
                     "real zero crossings and imaginary-axis crossings are the eigenvalues of "
                     "two matrix pencils, found exactly (no upper bound)")


def _check_hydrodynamics(args: argparse.Namespace) -> None:
    """Discretisation options only with the Stokeslet route."""
    given = [k for k in _DISCRETISATION if getattr(args, k) is not None]
    if args.hydrodynamics == "rft" and given:
        raise _UsageError(f"--{given[0].replace('_', '-')} sets the Stokeslet discretisation: "
                          "it needs --hydrodynamics stokeslet")


def _stokeslet_problem(args: argparse.Namespace, inputs: _Inputs) -> tuple[Any, dict[str, Any]]:
    """The interacting linearisation and the input description of the Stokeslet cell."""
    # Imported here: the solvers load scipy.linalg, which no other command needs.
    from nflag.stokeslets import stability
    from nflag.stokeslets.helix import helix_constants
    from nflag.stokeslets.interactions import sphere_alone

    if inputs.preset is None:
        raise _UsageError("--hydrodynamics stokeslet solves the flow around the cell's "
                          "helices and body: give --preset or --cell (their geometry), not "
                          "the seven constants")
    if getattr(args, "M0", None) is not None:
        raise _UsageError("--hydrodynamics stokeslet linearises the rotation drive; a "
                          "torque drive (--M0) has resistive-force theory only")
    if getattr(args, "method", "dense") == "structured":
        raise _UsageError("--method structured is resistive-force theory's symmetry blocks; "
                          "--hydrodynamics stokeslet is linearised densely")
    resolution = {**DEFAULT_RESOLUTION,
                  **{k: getattr(args, k) for k in _DISCRETISATION if getattr(args, k) is not None}}
    cell = stability.stokeslet_cell(inputs.preset, inputs.N, **resolution)
    lin = stability.linearise(cell, progress=sys.stderr.isatty())
    own = helix_constants(cell.length, cell.pitch, cell.helix_radius, cell.filament_radius,
                          cell.handedness, segments=cell.segments)
    sphere = sphere_alone(cell.body_points)
    described = {
        **inputs.describe(),
        # The isolated helix's and the discretised sphere's own drags, for reference: the
        # linearisation uses the whole cell's resistance, interactions included.
        "constants": own.as_dict(),
        "C_D": float(np.trace(sphere[:3, :3]) / 3.0),
        "C_R": float(np.trace(sphere[3:, 3:]) / 3.0),
        "regularised": [],
        "hydrodynamics": "stokeslet",
        "discretisation": {
            **resolution, "segments_per_flagellum": cell.segments,
            "unknowns": 3 * (cell.body_points + cell.N * cell.segments),
            "step": lin.step, "equilibrium_defect": lin.equilibrium_defect,
            "regularisation": "filament sqrt(e) a (a its radius); body h/3 (h the point "
                              "spacing)",
        },
    }
    return lin, described


def _stokeslet_critical(args: argparse.Namespace, inputs: _Inputs) -> Result:
    if args.model == "paper":
        raise _UsageError("--model paper is the closed forms eq:153a-b of resistive-force "
                          "theory; --hydrodynamics stokeslet finds the exact crossings "
                          "(--model exact, its default)")
    from nflag.stokeslets import stability

    lin, described = _stokeslet_problem(args, inputs)
    kappa = inputs.kappa
    payload: dict[str, Any] = {"command": "critical", **described, "model": "exact"}
    warnings = []
    crossings = stability.critical_rates(lin, kappa)
    lowest = stability.lowest_by_label(crossings)
    for c in crossings:
        if c.label == "other" and c.axis is None:
            # With interactions a hook mode that moves no body can cross zero (chapter 84).
            warnings.append(f"a hook mode that moves no body crosses zero at omega0 = "
                            f"{c.omega0:.6g} (not one of the paper's four rates)")
    for name in closed_form.RATE_NAMES:
        payload[name] = lowest.get(name.removeprefix("omega0"))
        if payload[name] is None:
            warnings.append(f"{name}: no real crossing of the interacting cell for "
                            "omega0 > 0")
    found = stability.first_onset(lin, kappa)
    block = {"z": "normal", "in-plane": "in-plane"}.get(found.axis or "")
    if found.omega0 is None:
        first = onset.Onset.none(_STOKESLET_SEARCH)
    elif found.oscillatory:
        first = onset.Onset(found.omega0, "oscillatory", found.frequency, block,
                            "/".join(onset.BLOCK_RATES[block]) if block else None, None,
                            _STOKESLET_SEARCH)
        warnings.append(f"the first onset is oscillatory: a complex pair crosses at "
                        f"omega0 = {found.omega0:.6g} with frequency {found.frequency:.6g}")
    elif found.label in ("T", "T3", "R", "R3"):
        first = onset.Onset.real_crossing("omega0" + found.label, found.omega0,
                                          _STOKESLET_SEARCH)
    else:
        first = onset.Onset(found.omega0, "real", 0.0, block, None, None, _STOKESLET_SEARCH)
    payload.update(first.as_dict())
    payload["most_unstable"] = first.branch
    if first.omega0 is None:
        warnings.append("no instability for any omega0 > 0")
    _add_frequencies(payload, inputs)
    payload["warnings"] = warnings
    return payload, _critical_text(payload)


def _stokeslet_eigen(args: argparse.Namespace, inputs: _Inputs) -> Result:
    from nflag.stokeslets.stability import body_motion_class

    lin, described = _stokeslet_problem(args, inputs)
    omega0 = (_drive_value("--nu0", rate_from_frequency(args.nu0, inputs.scales), args.nu0,
                           "Hz") if args.nu0 is not None else args.omega0)
    kappa = inputs.kappa
    lam, vec = np.linalg.eig(lin.jacobian(kappa, omega0))
    response = lin.response(kappa, omega0)
    typical = float(np.abs(response).max())
    entries = []
    for k, value in enumerate(lam):
        kind, axis, _ = body_motion_class(response @ vec[:, k], typical)
        entries.append({**_complex_entry(complex(value)), "label": None, "kind": kind,
                        "axis": axis})
    payload = {"command": "eigen", **described, "drive": {"type": "rotation", "omega0": omega0},
               "method": "dense", **_spectrum_fields(entries)}
    return payload, _eigen_text(payload)


# --------------------------------------------------------------------------------------
# ratio


#: Where the rod constants k_C = C_n L, k_T = C_n L^2/2, k_F = C_n L^3/3 (C_n = -4 pi c,
#: Section 3A) and their products stay well inside double precision.
RATIO_RANGE = (1e-50, 1e50)


def _cmd_ratio(args: argparse.Namespace) -> Result:
    lo, hi = RATIO_RANGE
    for name in ("c", "L"):
        value = require_positive(name, getattr(args, name))
        if not lo <= value <= hi:
            raise ParameterError(
                f"{name} = {value:g} is outside [{lo:g}, {hi:g}]: the rod constants k_C = "
                "C_n L, k_T = C_n L^2/2, k_F = C_n L^3/3 (C_n = -4 pi c) would underflow or "
                f"overflow a float; allowed range {lo:g} <= {name} <= {hi:g}")
    r = float(np.asarray(rods.ratio_r(args.c, args.L, args.N)))
    if not math.isfinite(r):
        raise ParameterError(f"r is not finite for c = {args.c!r}, L = {args.L!r}")
    payload = {
        "command": "ratio",
        "c": args.c,
        "L": args.L,
        "N": args.N,
        "r": r,
        "definition": ("omega0T / omega0R (eq:81e1 / eq:81e2)" if args.N == 2 else
                       "omega0T3 / omega0R (eq:153c)") + ", rod-like flagella of Section 3A",
        "first_unstable": "translation" if r < 1 else "rotation",
    }
    text = (f"r = {r:.10g} for c = {args.c:g}, L = {args.L:g}, N = {args.N} "
            f"({payload['definition']}): {payload['first_unstable']} goes unstable first")
    return payload, text


# --------------------------------------------------------------------------------------
# presets


def _cmd_export(args: argparse.Namespace) -> Result:
    """``presets --export NAME [-o FILE]``: the preset as a cell file (TOML)."""
    if args.json or args.name is not None:
        raise _UsageError("--export writes a TOML cell file; it takes neither --json nor "
                          "--name")
    text = cellfile.dumps(cellfile.from_preset(args.export)).rstrip("\n")
    payload = {"command": "presets", "exported": args.export, "output": args.output}
    if args.output is None:
        return payload, text
    try:
        with open(args.output, "w", encoding="utf-8") as handle:
            handle.write(text + "\n")
    except OSError as exc:
        raise ParameterError(f"cannot write the cell file {args.output}: {exc.strerror or exc}"
                             ) from None
    return payload, f"wrote preset {args.export} as a cell file to {args.output}"


def _cmd_presets(args: argparse.Namespace) -> Result:
    if args.export is not None:
        return _cmd_export(args)
    if args.output is not None:
        raise _UsageError("-o/--output is the file of --export NAME; give --export")
    chosen = presets.names() if args.name is None else (presets.get(args.name).name,)
    described = [presets.get(name).as_dict() for name in chosen]
    blocks = []
    for d in described:
        lines = [f"{d['name']}: {d['description']}", f"  N = {d['N']}",
                 f"  {'symbol':<16} {'value':>13} {'unit':<6} {'status':<10} source"]
        for v in d["values"]:
            lines.append(f"  {v['symbol']:<16} {v['value']:>13.6g} {v['unit']:<6} "
                         f"{v['status']:<10} {v['source']}")
        lines.append("  assumptions:")
        lines += [f"    - {a}" for a in d["assumptions"]]
        nd = ", ".join(f"{k} = {v:.6g}" for k, v in d["nondimensional"].items())
        lines.append(f"  nondimensional (R = mu = 1, time 1 s): {nd}")
        if d["regularised"]:
            lines.append(f"  regularised for the engine: {', '.join(d['regularised'])} "
                         f"= -{presets.K_C_REGULARISATION:g} |k_C|")
        if d["printed_frequencies_Hz"]:
            lines.append("  printed critical frequencies (Hz): " + ", ".join(
                f"{k} = {v}" for k, v in d["printed_frequencies_Hz"].items()))
        blocks.append("\n".join(lines))
    return {"command": "presets", "presets": described}, "\n\n".join(blocks)


# --------------------------------------------------------------------------------------


def _eigen_options(eigen: argparse.ArgumentParser) -> None:
    _add_constants(eigen)
    drive = eigen.add_argument_group("drive (exactly one)")
    drive.add_argument("--omega0", type=_finite_float, metavar="W",
                       help="flagellar rotation rate (nondimensional; rad/s with --preset)")
    drive.add_argument("--nu0", type=_finite_float, metavar="HZ",
                       help="flagellar rotation frequency in Hz (only with --preset or "
                            "--cell; default with --cell: the file's motor)")
    drive.add_argument("--M0", type=_finite_float, metavar="M",
                       help="motor torque of a torque drive, Appendix B (nondimensional; "
                            "N m with --preset); needs K_F < 0")
    drive.add_argument("--torque-model", choices=TORQUE_MODELS, default=None,
                       help="torque along the flagellum axis (model i, default) or the body "
                            "normal (model ii)")
    eigen.add_argument("--method", choices=("dense", "structured"), default="dense",
                       help="dense: first-principles Jacobian, O(N^3) (default); structured: "
                            "the O(N) symmetry blocks (eq:150a-b)")
    _add_hydrodynamics(eigen)


def _critical_options(critical: argparse.ArgumentParser) -> None:
    _add_constants(critical)
    critical.add_argument("--model", choices=("paper", "exact"), default=None,
                          help="paper: the closed forms eq:153a-b (default); exact: the zero "
                               "crossings of the first-principles blocks (the only model "
                               "with --hydrodynamics stokeslet)")
    _add_hydrodynamics(critical)


def _add_hydrodynamics(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--hydrodynamics", choices=("rft", "stokeslet"), default="rft",
                        help="rft: resistive-force theory, the paper's (default); stokeslet: "
                             "the whole cell's regularised-Stokeslet resistance with every "
                             "interaction (nflag.stokeslets; needs --preset or --cell with a "
                             "helix and a sphere; minutes at the default discretisation)")
    group = parser.add_argument_group("Stokeslet discretisation (--hydrodynamics stokeslet)")
    for option, meaning in (("body-points", "points on the sphere"),
                            ("per-turn", "segments per helical turn"),
                            ("phases", "common spin phases averaged")):
        default = DEFAULT_RESOLUTION[option.replace("-", "_")]
        group.add_argument(f"--{option}", type=int, default=None, metavar="K",
                           help=f"{meaning} (default {default})")
    group.add_argument("--gap", type=_finite_float, default=None, metavar="G",
                       help="distance of each flagellar base from the body, standing for the "
                            f"hook, in body radii (default {DEFAULT_RESOLUTION['gap']})")


def _ratio_options(ratio: argparse.ArgumentParser) -> None:
    ratio.add_argument("--c", type=_finite_float, required=True, metavar="C",
                       help="RFT prefactor c > 0 (C_n = -4 pi c)")
    ratio.add_argument("--L", type=_finite_float, required=True, metavar="L",
                       help="flagellum length in cell radii, > 0")
    ratio.add_argument("--N", type=_flagellum_count, default=2, metavar="N",
                       help="number of flagella, an integer >= 2 (default 2)")


def _presets_options(listing: argparse.ArgumentParser) -> None:
    listing.add_argument("--name", metavar="NAME", help="show only this preset")
    listing.add_argument("--export", metavar="NAME",
                         help="write preset NAME as a cell file (TOML, SI units) that "
                              "`--cell` reads back to the same results")
    listing.add_argument("-o", "--output", metavar="FILE",
                         help="with --export: the file to write (default: stdout)")


#: The commands: name, handler, options, one-line help and description (``--json`` is
#: added to each, last).
_COMMANDS: tuple[tuple[str, Callable[[argparse.Namespace], Result],
                       Callable[[argparse.ArgumentParser], None], str, str], ...] = (
    ("eigen", _cmd_eigen, _eigen_options, "the 2N eigenvalues of the linearised polygon",
     "The 2N eigenvalues of the first-principles linearisation of the regular "
     "N-polygon (eq:90c), labelled by the paper's branches and by the rigid-body "
     "motion of each mode, sorted by decreasing real part."),
    ("critical", _cmd_critical, _critical_options,
     "critical rotation rates and the most unstable mode",
     "Critical rotation rates omega0T, omega0T3, omega0R, omega0R3 (eq:153a, "
     "eq:153b), the first onset of instability for omega0 > 0 (real or "
     "oscillatory: onset_omega0, onset_kind, onset_frequency) and the most "
     "unstable mode; with --preset also nu = omega/2pi in Hz."),
    ("ratio", _cmd_ratio, _ratio_options, "r = omega0T/omega0R for rod-like flagella",
     "The ratio r of the translation and rotation thresholds for rod-like "
     "flagella with C_n = -4 pi c (Section 3A, Fig. 4; eq:153c for N >= 3)."),
    ("presets", _cmd_presets, _presets_options, "list the named parameter sets",
     "The named dimensional parameter sets: values (SI), status, sources and "
     "assumptions; --export NAME writes one as a cell file for --cell."),
)


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``nflag`` and its four commands (:data:`_COMMANDS`)."""
    parser = argparse.ArgumentParser(
        prog=PROG, allow_abbrev=False,
        description="The N-flagella problem (Ishimoto & Lauga): linear stability of a cell "
                    "with N flagella on elastic hooks.")
    parser.add_argument("--version", action="version", version=f"nflag {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for name, handler, options, summary, description in _COMMANDS:
        command = sub.add_parser(name, allow_abbrev=False, help=summary,
                                 description=description)
        options(command)
        _add_output(command)
        command.set_defaults(handler=handler)
    return parser


def _join_numeric_values(argv: Sequence[str]) -> list[str]:
    """Write ``--opt -7e-16`` as ``--opt=-7e-16``.

    Python 3.11's argparse takes a negative number in exponent form (or ``-inf``) for an
    option name; joining keeps ``--KT -7e-16`` working and lets ``--kappa -inf`` reach the
    finiteness check with a proper message.
    """
    numeric = {"--" + name for name in (*_NONDIMENSIONAL, "omega0", "nu0", "M0", "c", "L")}
    out: list[str] = []
    i = 0
    while i < len(argv):
        token = argv[i]
        if token in numeric and i + 1 < len(argv) and argv[i + 1].startswith("-"):
            try:
                float(argv[i + 1])
            except ValueError:
                pass
            else:
                out.append(f"{token}={argv[i + 1]}")
                i += 2
                continue
        out.append(token)
        i += 1
    return out


def main(argv: Sequence[str] | None = None) -> int:
    """Run ``nflag``; returns its exit status: 0, 2 (bad input) or 141 (broken pipe).

    Arguments that :mod:`argparse` rejects itself raise ``SystemExit(2)`` instead of
    returning (see Raises).

    Parameters
    ----------
    argv : sequence of str, optional
        The arguments after the program's name, e.g. ``["critical", "--preset",
        "ecoli", "--json"]``; default ``sys.argv[1:]``.  A negative number after a
        numeric option (``--KT -7e-16``) is joined to it first (``--KT=-7e-16``).

    Returns
    -------
    int
        The exit status: 0 when the command's output was printed on stdout (text, or
        with ``--json`` one JSON object; with ``--json`` its warnings also go to
        stderr); :data:`EXIT_USAGE` (2) for input rejected after parsing (a parameter
        out of range, conflicting options) or a numerical failure (overflow, division
        by zero, an invalid operation or a singular matrix), the message on stderr;
        :data:`EXIT_BROKEN_PIPE` (141) when stdout was closed early.

    Raises
    ------
    SystemExit
        From :mod:`argparse`: status 2 for arguments it rejects itself (an unknown
        option, a value that is not a finite number, a missing command), 0 after
        ``--help`` or ``--version``.
    """
    parser = build_parser()
    args = parser.parse_args(_join_numeric_values(sys.argv[1:] if argv is None else argv))
    handler: Callable[[argparse.Namespace], Result] = args.handler
    prog = f"{PROG} {args.command}"
    try:
        with np.errstate(divide="raise", over="raise", invalid="raise"):
            payload, text = handler(args)
        output = json.dumps(payload, allow_nan=False) if args.json else text
    except (_UsageError, ParameterError) as exc:
        print(f"{prog}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except (FloatingPointError, np.linalg.LinAlgError) as exc:
        given = ", ".join(f"--{k} {v:g}" for k, v in sorted(vars(args).items())
                          if isinstance(v, float))
        print(f"{prog}: error: numerical failure ({exc}) for {given or 'these inputs'}: a "
              "quantity left the range of double precision; bring the extreme values "
              "closer to 1 (rates scale with kappa and the drive together)", file=sys.stderr)
        return EXIT_USAGE
    try:
        # The text output already ends with its warnings; JSON readers get them on stderr
        # too, besides the "warnings" field.
        for warning in payload.get("warnings", []) if args.json else []:
            print(f"{prog}: warning: {warning}", file=sys.stderr)
        print(output, flush=True)
    except BrokenPipeError:
        # The reader went away (``nflag ... | head``): stop quietly, as other Unix tools do.
        # Point stdout at /dev/null so the interpreter's final flush cannot raise again.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return EXIT_BROKEN_PIPE
    return 0
