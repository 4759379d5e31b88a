"""Interaction measures of a polygon cell: invariance, bounds, the paper's sums, shipped data."""

from __future__ import annotations

import numpy as np
import pytest

from nflag.compare import relative_error
from nflag.constants import FlagellumConstants
from nflag.stokeslets.helix import helix_constants, helix_segments
from nflag.stokeslets.interactions import (
    block_diagonal,
    coupling,
    couplings,
    isolated_resistance,
    polygon_geometry,
    polygon_resistance,
    rigid_cell_resistance,
    shipped_polygon_resistance,
)
from nflag.validation import ParameterError

L, PITCH, AMP, A = 10.0, 2.22, 0.2, 0.01


@pytest.fixture(scope="module")
def small_cell():
    """A coarse three-flagellum cell with short helices (cheap, same structure)."""
    return polygon_resistance(3, 3.0, PITCH, AMP, A, body_points=150, per_turn=8, phases=2)


def test_coupling_is_invariant_under_units_and_reference_point(small_cell):
    """A change of reference point of body 1 and of the length unit is a congruence of
    R's rows and columns; c_ab must not change (to round-off of the 6x6 algebra)."""
    R = small_cell.matrix
    d = np.array([0.3, -0.2, 0.5])
    S = np.eye(R.shape[0])
    S[6:9, 9:12] = -np.array([[0, -d[2], d[1]], [d[2], 0, -d[0]], [-d[1], d[0], 0]])
    scale = np.diag(np.tile([1.0, 1.0, 1.0, 2.5, 2.5, 2.5], R.shape[0] // 6))
    R2 = (S @ scale).T @ R @ (S @ scale)
    for a, b in ((0, 1), (1, 2), (2, 3)):
        c1, c2 = coupling(R, a, b), coupling(R2, a, b)
        assert abs(c1 - c2) < 1e-10 * c1
        assert abs(coupling(R, a, b) - coupling(R, b, a)) < 1e-10 * c1


def test_couplings_lie_in_zero_one_and_vanish_without_interactions(small_cell):
    c = couplings(small_cell.matrix)
    for v in vars(c).values():
        assert 0.0 < v < 1.0
    none = couplings(block_diagonal(small_cell.matrix))
    assert all(v == 0.0 for v in vars(none).values())


def test_rigid_cell_without_interactions_is_the_papers_sums():
    """Base on the surface (gap 0): the rigid-cell drags of the block-diagonal resistance
    are eqs. (53)-(54) (labels eq:96b, eq:96d) with the helix's constants: an independent
    route (6x6 transport) against the paper's closed sums."""
    N = 4
    iso = isolated_resistance(N, L, PITCH, AMP, A, body_points=200, per_turn=16, gap=0.0)
    normals, _ = polygon_geometry(N)
    refs = np.vstack([np.zeros(3), normals])
    rig = rigid_cell_resistance(iso, refs)
    f: FlagellumConstants = helix_constants(L, PITCH, AMP, A,
                                            segments=helix_segments(L, PITCH, AMP, 16))
    # the discretised sphere's own drag on each axis (isotropic only to about 1e-5)
    CD1, CD3, CR1, CR3 = iso[0, 0], iso[2, 2], iso[3, 3], iso[5, 5]
    expected = [CD1 + N / 2 * (f.K_C + f.k_C), CD3 + N * f.k_C,
                CR1 + N / 2 * (f.k_C + 2 * f.k_T + f.k_F + f.K_F),
                CR3 + N * (f.k_C + 2 * f.k_T + f.k_F)]
    got = [rig[0, 0], rig[2, 2], rig[3, 3], rig[5, 5]]
    assert relative_error(got, expected) < 1e-10


def test_shipped_matrices_are_recomputed():
    """N = 2 at the shipped settings, recomputed: agreement to a tolerance far above the
    LU round-off (relative to the matrix's largest entry) and far below every effect shown."""
    data = shipped_polygon_resistance()
    args = {k: v for k, v in data["settings"].items() if k != "preset"}
    R = polygon_resistance(2, **args).matrix
    assert relative_error(R, data["matrices"]["2"]) < 1e-8
    assert sorted(data["matrices"], key=int) == ["2", "4", "6"]


def test_bad_input(small_cell):
    R = small_cell.matrix
    with pytest.raises(ParameterError, match="different"):
        coupling(R, 1, 1)
    with pytest.raises(ParameterError, match="part"):
        coupling(R, 0, 1, part="rotation")
    with pytest.raises(ParameterError, match="b must be"):
        coupling(R, 0, 9)
    with pytest.raises(ParameterError, match="R must be"):
        couplings(R[:12, :12])
    with pytest.raises(ParameterError, match="N"):
        polygon_geometry(1)


@pytest.mark.parametrize("shape", [(12, 6), (7, 7), (0, 0), (12,)])
def test_block_diagonal_refuses_what_is_not_6x6_blocks(shape):
    with pytest.raises(ParameterError, match=r"R must be a square matrix of 6x6 blocks"):
        block_diagonal(np.ones(shape))
