"""nflag._derived: a stage computed from another takes the other's parameters, its
validation and its documented Parameters, and gives the same numbers as the two calls
written out."""

from __future__ import annotations

import inspect
import re

import numpy as np
import pytest

from nflag import FlagellumConstants
from nflag._derived import computed_from
from nflag.polygon import perturbation, symmetry, torque
from nflag.validation import ParameterError

F = FlagellumConstants(k_C=-2.0, K_C=-4.0, k_T=0.3, K_T=0.5, k_D=0.0, k_F=-3.0, K_F=-0.2)


def _source(n, scale=2.0, *, shift=0.0):
    """Scale and shift.

    Parameters
    ----------
    n : int
        How many.
    scale : float, optional
        The factor,
        on two lines.
    shift : float, optional
        Added.

    Returns
    -------
    numpy.ndarray
        The values.
    """
    if n < 1:
        raise ValueError(f"n must be >= 1, got {n}")
    return scale * np.arange(n) + shift


def test_the_stage_takes_the_source_arguments_and_sees_them_by_name():
    @computed_from(_source)
    def total(values, inputs) -> float:
        """Their sum."""
        return float(values.sum()) + 1000 * inputs["shift"]

    assert str(inspect.signature(total)) == "(n, scale=2.0, *, shift=0.0) -> 'float'"
    assert total(3) == 6.0
    assert total(3, 1.0, shift=0.5) == 4.5 + 500.0  # defaults filled, keywords passed
    with pytest.raises(ValueError, match="n must be >= 1"):  # the source's validation
        total(0)
    with pytest.raises(TypeError):  # a wrong argument is refused as by the source
        total(3, bogus=1)


def test_the_docstring_gets_the_source_parameters_in_signature_order():
    @computed_from(_source)
    def first(values, inputs) -> float:
        """The first value.

        Parameters
        ----------
        n : int
            How many, at least one.

        Returns
        -------
        float
            The first.
        """
        return float(values[0])

    doc = first.__doc__
    # The stage's own entry replaces the source's; the others are the source's, whole.
    assert "How many, at least one." in doc and "How many.\n" not in doc
    assert re.search(r"The factor,\n +on two lines\.", doc)
    assert doc.index("n : int") < doc.index("scale : float") < doc.index("shift : float")
    assert doc.index("shift : float") < doc.index("Returns") < doc.index("The first.")
    assert doc.count("Parameters\n") == 1

    @computed_from(_source)
    def summary_only(values, inputs):
        """Only a summary."""

    assert summary_only.__doc__.startswith("Only a summary.\n\n    Parameters\n    ----------\n")


def test_a_stage_documenting_an_unknown_parameter_or_a_bare_source_is_refused():
    def bare(n):
        """No sections."""

    with pytest.raises(ValueError, match="no Parameters section"):
        computed_from(bare)(lambda values, inputs: None)

    def stage(values, inputs):
        """S.

        Parameters
        ----------
        m : int
            Not the source's.
        """

    with pytest.raises(ValueError, match=r"documents \['m'\]"):
        computed_from(_source)(stage)


def test_polygon_stages_equal_their_steps_written_out():
    kappa, omega0, delta, M0 = 1.3, np.array([-2.0, 0.7]), 0.05, -0.4
    blocks = symmetry.block_systems(4, F, kappa, omega0, couplings=False)
    direct = {a: np.linalg.solve(A, G)[..., 2:, :] for a, (A, G) in blocks.items()}
    reduced = symmetry.reduced_matrices(4, F, kappa, omega0, couplings=False)
    for axis in direct:
        assert np.array_equal(reduced[axis], direct[axis])

    chiral = perturbation.chiral_blocks(5, F, kappa, omega0, delta, kt_couplings=False)
    spectrum = perturbation.chiral_spectrum(5, F, kappa, omega0, delta, kt_couplings=False)
    for axis, (A, G) in chiral.items():
        expected = np.linalg.eigvals(np.linalg.solve(A, G)[..., 2:, :].astype(complex))
        assert np.array_equal(spectrum[axis], expected)

    J = torque.torque_reduced_matrices(3, F, kappa, M0, model="normal")
    lam = torque.torque_spectrum(3, F, kappa, M0, model="normal")
    from_blocks = np.concatenate([np.linalg.eigvals(J[a]) for a in ("x", "y", "z")])
    assert np.allclose(np.sort_complex(lam), np.sort_complex(from_blocks),
                       rtol=0, atol=1e-12 * np.max(np.abs(lam)))


def test_polygon_stages_validate_and_document_like_their_source():
    with pytest.raises(ParameterError, match="kappa"):
        symmetry.reduced_matrices(3, F, -1.0, 1.0)
    with pytest.raises(ParameterError, match="model"):
        torque.torque_spectrum(3, F, 1.0, 0.3, model="hook")
    with pytest.raises(ParameterError, match="N"):  # this stage takes one cell only
        torque.torque_spectrum(np.array([3, 4]), F, 1.0, 0.3)
    assert inspect.signature(symmetry.reduced_matrices).parameters.keys() == (
        inspect.signature(symmetry.block_systems).parameters.keys())
    for stage in (symmetry.reduced_matrices, perturbation.chiral_spectrum,
                  torque.torque_reduced_matrices, torque.torque_spectrum):
        doc = stage.__doc__
        for name in inspect.signature(stage).parameters:
            assert f"\n    {name} : " in doc, (stage.__name__, name)
    assert "N : int\n" in torque.torque_spectrum.__doc__  # its own, scalar, entry


def test_combined_entries_raises_annotations_and_the_callers_name():
    def source(n: int, a: float = 1.0, *, b: float = 0.0) -> float:
        """S.

        Parameters
        ----------
        n : int
            How many.
        a, b : float
            Two factors.

        Raises
        ------
        ValueError
            If n is negative.
        """
        return n * a + b

    @computed_from(source)
    def twice(value, inputs) -> float:
        """Twice.

        Notes
        -----
        A note.
        """
        return 2 * value

    doc = twice.__doc__
    assert doc.count("a, b : float") == 1  # one entry for the two names, kept whole
    # The source's Raises arrives, in numpydoc's order: after Parameters, before Notes.
    assert doc.index("Parameters") < doc.index("Raises") < doc.index("If n is negative")
    assert doc.index("If n is negative") < doc.index("Notes")
    # (strings: this module has postponed annotations, as the package does)
    assert twice.__annotations__ == {"n": "int", "a": "float", "b": "float", "return": "float"}
    assert twice(2, 3.0, b=1.0) == 14.0
    with pytest.raises(TypeError, match=r"^twice\(\) too many positional arguments"):
        twice(1, 2.0, 3.0)

    def undocumented(n, m):
        """U.

        Parameters
        ----------
        n : int
            Only n.
        """

    with pytest.raises(ValueError, match=r"no entry for \['m'\]"):
        computed_from(undocumented)(lambda value, inputs: None)
