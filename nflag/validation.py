"""Input validation shared by every public entry point.

Every check raises :class:`ParameterError` (a :class:`ValueError`) whose message
names the offending parameter, the value received and the allowed range, so that
bad input never propagates into a NaN or a silently wrong spectrum.

The helpers come in three groups:

* numbers and arrays: :func:`require_real`, :func:`require_real_scalar`,
  :func:`require_finite`, :func:`require_positive`, :func:`require_negative`,
  :func:`require_nonpositive`, :func:`require_integer`, :func:`require_shape`;
* the model's own objects, one choke point per concept:
  :func:`require_constants` (flagellum constants given as
  :class:`~nflag.constants.FlagellumConstants` or as a mapping of arrays, validated
  entrywise with the rules of :class:`~nflag.constants.FlagellumConstants`),
  :func:`require_flagellum` (one set of constants), :func:`require_body`,
  :func:`require_cell`, :func:`require_polygon_cell`;
* results: :func:`require_finite_result`, the last line of a public function whose
  arithmetic can overflow for extreme but valid input.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

__all__ = [
    "CONSTANT_NAMES",
    "ParameterError",
    "require_body",
    "require_broadcast",
    "require_cell",
    "require_constants",
    "require_finite",
    "require_finite_result",
    "require_flagellum",
    "require_integer",
    "require_negative",
    "require_nonpositive",
    "require_nonzero",
    "require_polygon_cell",
    "require_positive",
    "require_real",
    "require_real_scalar",
    "require_shape",
]

#: The seven flagellum-frame constants of eq:90a1, in the order of
#: :class:`~nflag.constants.FlagellumConstants`.
CONSTANT_NAMES = ("k_C", "K_C", "k_T", "K_T", "k_D", "k_F", "K_F")


class ParameterError(ValueError):
    """A parameter lies outside its allowed range."""


def _show(value: Any) -> str:
    """A short ``repr`` of a received value (arrays summarised, real scalars as floats)."""
    if isinstance(value, np.ndarray) and value.size > 6:
        return f"array of shape {value.shape}"
    if (isinstance(value, np.ndarray | np.generic) and value.ndim == 0
            and value.dtype.kind in "iuf"):
        return repr(float(value))
    text = repr(value)
    return text if len(text) <= 120 else text[:117] + "..."


def _first_failure(ok: Any, shape: tuple[int, ...]) -> tuple[int, ...]:
    """Index of the first entry where the boolean array ``ok`` (broadcast to ``shape``) fails."""
    if not shape:
        return ()
    return tuple(int(i) for i in np.argwhere(~np.broadcast_to(ok, shape))[0])


def _at(idx: tuple[int, ...]) -> str:
    """`` at index i`` for an entry of an array argument, empty for a scalar."""
    if not idx:
        return ""
    return f" at index {idx[0] if len(idx) == 1 else idx}"


def _first_bad(name: str, arr: np.ndarray, ok: np.ndarray) -> str:
    """``name[index] = value`` of the first entry where ``ok`` fails (or ``name = value``)."""
    if arr.ndim == 0:
        return f"{name} = {arr.item()!r}"
    idx = _first_failure(ok, arr.shape)
    return f"{name}[{', '.join(map(str, idx))}] = {arr[idx].item()!r}"


def _as_array(name: str, value: Any) -> np.ndarray:
    """``value`` as a float array; refuses complex, boolean, text and non-numeric input."""
    if isinstance(value, bool | np.bool_):
        raise ParameterError(f"{name} must be a real number, got the boolean {value!r}")
    if isinstance(value, str | bytes):
        raise ParameterError(f"{name} must be a real number, got the string {value!r}")
    if isinstance(value, complex | np.complexfloating):
        raise ParameterError(f"{name} must be real, got the complex value {value!r}")
    try:
        raw = np.asarray(value)
    except (TypeError, ValueError) as exc:  # ragged nested sequences
        raise ParameterError(
            f"{name} must be a real number or array, got {_show(value)}"
        ) from exc
    kind = raw.dtype.kind
    if kind == "c":
        raise ParameterError(
            f"{name} must be real (its imaginary part would be discarded), got {_show(value)}"
        )
    if kind == "b":
        raise ParameterError(f"{name} must be a real number, got booleans {_show(value)}")
    if kind not in "iufO":
        raise ParameterError(
            f"{name} must be a real number, got {_show(value)} (dtype {raw.dtype})"
        )
    if kind == "O":
        if any(isinstance(v, bool | complex | str | bytes | np.complexfloating) for v in raw.flat):
            raise ParameterError(f"{name} must be real numbers, got {_show(value)}")
    try:
        return raw.astype(float) if kind != "f" or raw.dtype != np.float64 else raw
    except (TypeError, ValueError) as exc:
        raise ParameterError(f"{name} must be a real number, got {_show(value)}") from exc


def require_real(name: str, value: Any) -> np.ndarray:
    """Return ``value`` as a float array whose every entry is a finite real number.

    Raises :class:`ParameterError` for complex input (rather than dropping the
    imaginary part), booleans, strings, NaN and infinities, naming the first bad entry.
    """
    arr = _as_array(name, value)
    finite = np.isfinite(arr)
    if not np.all(finite):
        raise ParameterError(
            f"{name} must be finite (allowed range (-inf, inf)), "
            f"got {_first_bad(name, arr, finite)}"
        )
    return arr


def require_real_scalar(name: str, value: Any) -> float:
    """Return ``value`` as a ``float``: one finite real number (a 0-d or size-1 array is fine)."""
    arr = require_real(name, value)
    if arr.size != 1 or arr.ndim > 1:
        raise ParameterError(
            f"{name} must be a single real number (expected shape (), got shape {arr.shape})"
        )
    return float(arr.reshape(()))


def require_finite(name: str, value: Any) -> Any:
    """Return ``value`` unchanged if every entry is a finite real number."""
    require_real(name, value)
    return value


def _require_sign(name: str, value: Any, ok: Callable[[np.ndarray], np.ndarray],
                  rule: str) -> Any:
    """``value`` unchanged if it is finite and ``ok`` holds entrywise; else the error
    "``name`` must be ``rule``", naming the first entry that breaks it."""
    arr = require_real(name, value)
    good = ok(arr)
    if not np.all(good):
        raise ParameterError(f"{name} must be {rule}, got {_first_bad(name, arr, good)}")
    return value


def require_positive(name: str, value: Any) -> Any:
    """Require finite ``value > 0`` (entrywise); returns ``value`` unchanged."""
    return _require_sign(name, value, lambda a: a > 0, "> 0 (allowed range (0, inf))")


def require_positive_scalar(name: str, value: Any) -> float:
    """One finite real number ``> 0``, as a ``float`` (:func:`require_real_scalar`, then
    :func:`require_positive`): a hook stiffness, a step, a bound."""
    return require_positive(name, require_real_scalar(name, value))


def require_negative(name: str, value: Any) -> Any:
    """Require finite ``value < 0`` (entrywise): a dissipative resistance coefficient."""
    return _require_sign(name, value, lambda a: a < 0,
                         "< 0 (allowed range (-inf, 0): Stokes resistance is negative definite)")


def require_nonpositive(name: str, value: Any) -> Any:
    """Require finite ``value <= 0`` (entrywise)."""
    return _require_sign(name, value, lambda a: a <= 0, "<= 0 (allowed range (-inf, 0])")


def require_integer(name: str, value: Any, minimum: int) -> int:
    """Require an integer ``value >= minimum`` and return it as ``int``.

    Floats with an integral value (``4.0``) are accepted; ``True``/``False`` and
    ``4.5`` are not.
    """
    if isinstance(value, bool | np.bool_):
        raise ParameterError(f"{name} must be an integer >= {minimum}, got {value!r}")
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value.item()
    if isinstance(value, numbers.Integral):
        ivalue = int(value)
    elif isinstance(value, numbers.Real) and math.isfinite(value) and float(value).is_integer():
        ivalue = int(value)
    else:
        raise ParameterError(f"{name} must be an integer >= {minimum}, got {_show(value)}")
    if ivalue < minimum:
        raise ParameterError(f"{name} must be an integer >= {minimum}, got {value!r}")
    return ivalue


def require_shape(
    name: str, value: Any, shape: tuple[int | None, ...], *, complex_ok: bool = False
) -> np.ndarray:
    """Return ``value`` as a finite array of exactly ``shape`` (``None`` matches any length).

    ``complex_ok=True`` admits complex entries (complex-step derivatives); otherwise
    the array is real (float).
    """
    if complex_ok and np.iscomplexobj(value):
        arr = np.asarray(value, dtype=complex)
        finite = np.isfinite(arr)
        if not np.all(finite):
            raise ParameterError(f"{name} must be finite, got {_first_bad(name, arr, finite)}")
    else:
        arr = require_real(name, value)
    wanted = "(" + ", ".join("n" if s is None else str(s) for s in shape)
    wanted += ",)" if len(shape) == 1 else ")"
    if arr.ndim != len(shape) or any(
        s is not None and s != a for s, a in zip(shape, arr.shape, strict=True)
    ):
        raise ParameterError(f"{name} must have shape {wanted}, got shape {arr.shape}")
    return arr


def require_finite_result(quantity: str, value: Any, **inputs: Any) -> Any:
    """Return ``value`` unchanged if every entry is finite; else name what overflowed.

    ``inputs`` are the parameters the caller received (shown in the message), e.g.
    ``require_finite_result("the growth rates", rates, omega0=omega0, kappa=kappa)``.
    ``value`` may be an array, a mapping of arrays or a list of arrays or numbers.
    """
    if isinstance(value, Mapping):
        items = list(value.values())
    elif isinstance(value, list | tuple):
        items = list(value)
    else:
        items = [value]
    for item in items:
        arr = np.asarray(item)
        if arr.dtype.kind not in "fc":
            continue
        if not np.all(np.isfinite(arr)):
            shown = ", ".join(f"{k} = {_show(v)}" for k, v in inputs.items())
            raise ParameterError(
                f"{quantity} overflow (are not finite in double precision) for {shown}: "
                "the result would be inf or NaN (an overflow, or a vanishing denominator); "
                "rescale the problem (the spectrum scales linearly in kappa and omega0 "
                "jointly) or use smaller values"
            )
    return value


def require_constants(flagellum: Any, name: str = "flagellum") -> dict[str, np.ndarray]:
    """The seven constants of eq:90a1 as float arrays, validated entrywise.

    The one choke point for a constants argument.  Accepts a
    :class:`~nflag.constants.FlagellumConstants` (already validated) or a mapping of
    the names :data:`CONSTANT_NAMES` to numbers or broadcastable arrays (for grids); a
    missing ``k_D`` means zero chirality.  Each entry obeys the rules of
    :class:`~nflag.constants.FlagellumConstants`: finite and real; ``k_C, K_C, k_F < 0``;
    ``K_F <= 0``; and a negative definite flagellum resistance, which for the form
    eq:90a1 reads :math:`k_T^2 + k_D^2 < k_Ck_F` (transverse block) and, where
    :math:`K_F < 0`, :math:`K_T^2 < K_CK_F` (axial block).  The checks are vectorised.
    """
    from nflag.constants import FlagellumConstants  # constants imports this module

    if isinstance(flagellum, FlagellumConstants):
        return {k: np.asarray(v) for k, v in flagellum.as_dict().items()}
    if not isinstance(flagellum, Mapping):
        raise ParameterError(
            f"{name} must be FlagellumConstants or a mapping of the constants "
            f"{CONSTANT_NAMES}, got {type(flagellum).__name__} {_show(flagellum)}"
        )
    values = dict(flagellum)
    values.setdefault("k_D", 0.0)
    unknown = set(values) - set(CONSTANT_NAMES)
    missing = set(CONSTANT_NAMES) - set(values)
    if unknown or missing:
        raise ParameterError(
            f"{name} needs exactly the constants {CONSTANT_NAMES}; missing {sorted(missing)}, "
            f"unknown {sorted(map(str, unknown))}"
        )
    out = {k: require_real(k, values[k]) for k in CONSTANT_NAMES}
    try:
        shape = np.broadcast_shapes(*(v.shape for v in out.values()))
    except ValueError as exc:
        shapes = ", ".join(f"{k}: {v.shape}" for k, v in out.items())
        raise ParameterError(
            f"the constants of {name} must broadcast together, got {shapes}"
        ) from exc
    for k in ("k_C", "K_C", "k_F"):
        require_negative(k, out[k])
    require_nonpositive("K_F", out["K_F"])
    kC, KC, kT, KT, kD, kF, KF = (out[k] for k in CONSTANT_NAMES)
    with np.errstate(over="ignore", invalid="ignore"):
        transverse = kT**2 + kD**2 < kC * kF
        axial = (KF == 0) | (KT**2 < KC * KF)
    for ok, rule, names in (
        (transverse, "k_T^2 + k_D^2 < k_C*k_F", ("k_T", "k_D", "k_C", "k_F")),
        (axial, "K_T^2 < K_C*K_F (where K_F < 0)", ("K_T", "K_C", "K_F")),
    ):
        if not np.all(ok):
            bad = _first_failure(ok, shape)
            got = ", ".join(f"{n} = {np.broadcast_to(out[n], shape)[bad].item()!r}" for n in names)
            raise ParameterError(
                f"the flagellum's resistance matrix [[K_C, K_TF], [K_TF^T, K_FF]] must be "
                f"negative definite: {rule} fails{_at(bad)} ({got})"
            )
    return out


def require_flagellum(flagellum: Any, name: str = "flagellum") -> Any:
    """One set of constants as a :class:`~nflag.constants.FlagellumConstants`.

    A mapping of scalars is converted (and validated); arrays of constants are refused
    by the functions that take one flagellum (they are not vectorised).
    """
    from nflag.constants import FlagellumConstants

    if isinstance(flagellum, FlagellumConstants):
        return flagellum
    arrays = require_constants(flagellum, name)
    sizes = {k: v.shape for k, v in arrays.items() if v.shape != ()}
    if sizes:
        raise ParameterError(
            f"{name} must be one set of constants (scalars), got arrays of shapes {sizes}"
        )
    return FlagellumConstants(**{k: float(v) for k, v in arrays.items()})


def require_body(body: Any, name: str = "body") -> Any:
    """``body`` as a :class:`~nflag.constants.BodyDrag` (``None`` is the unit sphere)."""
    from nflag.constants import BodyDrag

    if body is None:
        return BodyDrag()
    if not isinstance(body, BodyDrag):
        raise ParameterError(
            f"{name} must be a BodyDrag or None, got {type(body).__name__} {_show(body)}"
        )
    return body


def require_cell(cell: Any, name: str = "cell") -> Any:
    """Require a :class:`~nflag.model.cell.Cell` (validated at construction)."""
    from nflag.model.cell import Cell

    if not isinstance(cell, Cell):
        raise ParameterError(f"{name} must be a Cell, got {type(cell).__name__} {_show(cell)}")
    return cell


def require_polygon_cell(polygon: Any, name: str = "polygon") -> Any:
    """Require a :class:`~nflag.polygon_cell.PolygonCell` (validated at construction)."""
    from nflag.polygon_cell import PolygonCell

    if not isinstance(polygon, PolygonCell):
        raise ParameterError(
            f"{name} must be a PolygonCell, got {type(polygon).__name__} {_show(polygon)}")
    return polygon


def require_broadcast(**arrays: Any) -> tuple[int, ...]:
    """The common broadcast shape of the named arrays, or a ParameterError naming their shapes.

    ``require_broadcast(kappa=kappa, omega0=omega0)`` returns ``np.broadcast_shapes`` of
    them; when they do not broadcast, the message lists each parameter with its shape.
    """
    shapes = {k: np.shape(v) for k, v in arrays.items()}
    try:
        return np.broadcast_shapes(*shapes.values())
    except ValueError as exc:
        shown = ", ".join(f"{k} has shape {s}" for k, s in shapes.items())
        raise ParameterError(
            f"{', '.join(shapes)} must broadcast to one shape (NumPy rules), but {shown}"
        ) from exc


def require_nonzero(name: str, value: Any, why: str, **context: Any) -> None:
    """Raise where ``value`` vanishes (entrywise), naming ``name``, why it may not and the
    ``context`` values (e.g. the constants) at the first offending entry."""
    zero = np.asarray(value) == 0
    if not np.any(zero):
        return
    shape = np.broadcast_shapes(zero.shape, *(np.shape(v) for v in context.values()))
    idx = _first_failure(~zero, shape)
    got = ", ".join(f"{k} = {np.broadcast_to(v, shape)[idx].item()!r}" for k, v in context.items())
    raise ParameterError(
        f"{name} must be nonzero (allowed: any value but 0; {why}), got 0{_at(idx)}"
        + (f" ({got})" if got else "")
    )
