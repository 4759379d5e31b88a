r"""nflag: the N-flagella problem (Ishimoto & Lauga, arXiv:1904.01374) from first principles.

The physics is computed twice, independently, and the two routes are compared wherever
both apply.  Equations are cited by the numbers the paper prints.

Two routes
----------
:mod:`nflag.model`
    first principles, any configuration: resistive-force theory of one flagellum, a cell
    of flagella on elastic hooks, the nonlinear force and torque balance, its
    linearisation, the modes and the motion in time;
:mod:`nflag.polygon`
    the regular N-polygon analytically, by its symmetry, in O(N): the three axis blocks
    and the labelled spectrum, the growth and critical rates in closed form, the first
    onset, chirality (Section V) and the torque drive (Appendix B).

Where they meet
---------------
:class:`~nflag.polygon_cell.PolygonCell`
    one validated regular-polygon cell whose methods run both routes
    (``cell.modes()`` by first principles, ``cell.labelled_spectrum()``,
    ``cell.critical_rates()`` and ``cell.first_onset()`` analytically);
:mod:`nflag.paper`
    what the paper prints, every equation re-derived and checked against both routes;
:mod:`nflag.compare`
    the one definition of relative error that every comparison uses.

Entry points
------------
``nflag`` (imported with the package, cheap)
    :class:`PolygonCell`, :class:`FlagellumConstants` (the seven constants of eq. (25)),
    :class:`BodyDrag`, :class:`ParameterError` (what bad input raises); the
    resistive-force theory of :mod:`nflag.model.rft`: :func:`helix`, :func:`rod`,
    :func:`flagellum_constants`, :func:`rod_constants`, :class:`DragCoefficients`.
:mod:`nflag.model`
    :class:`cell.Cell <nflag.model.cell.Cell>` with a
    :class:`~nflag.model.cell.RotationDrive` or :class:`~nflag.model.cell.TorqueDrive`;
    :func:`balance.solve <nflag.model.balance.solve>`;
    :func:`linear.jacobian <nflag.model.linear.jacobian>`,
    :func:`linear.linear_system <nflag.model.linear.linear_system>`;
    :func:`modes.modes <nflag.model.modes.modes>`,
    :func:`modes.cell_modes <nflag.model.modes.cell_modes>`;
    :func:`dynamics.simulate <nflag.model.dynamics.simulate>`,
    :func:`dynamics.steady_state <nflag.model.dynamics.steady_state>`;
    :func:`unequal.thresholds <nflag.model.unequal.thresholds>`.
:mod:`nflag.polygon`
    :func:`symmetry.labelled_spectrum <nflag.polygon.symmetry.labelled_spectrum>`,
    :func:`symmetry.reduced_matrices <nflag.polygon.symmetry.reduced_matrices>`;
    :func:`closed_form.critical_rates <nflag.polygon.closed_form.critical_rates>`,
    :func:`closed_form.growth_rates <nflag.polygon.closed_form.growth_rates>`;
    :func:`onset.first_onset <nflag.polygon.onset.first_onset>`;
    :func:`perturbation.first_order <nflag.polygon.perturbation.first_order>`;
    :func:`torque.torque_spectrum <nflag.polygon.torque.torque_spectrum>`;
    :func:`rods.ratio_r <nflag.polygon.rods.ratio_r>`.
:mod:`nflag.paper`
    :func:`ledger.ledger <nflag.paper.ledger.ledger>` (a verdict for every printed
    equation); :func:`errata.registry <nflag.paper.errata.registry>` (the errata, each with
    its evidence); :func:`numbering.name <nflag.paper.numbering.name>` and
    :func:`numbering.cite <nflag.paper.numbering.cite>` (a LaTeX label as the number the
    paper prints); :func:`polygon_blocks.printed_pairs
    <nflag.paper.polygon_blocks.printed_pairs>` and :func:`polygon_blocks.verified_pairs
    <nflag.paper.polygon_blocks.verified_pairs>`.
:mod:`nflag.physical`
    :func:`presets.get <nflag.physical.presets.get>` (named *E. coli* parameter sets with
    their sources); :func:`cellfile.load <nflag.physical.cellfile.load>` (a cell in SI
    units from a TOML file); :func:`species.predict <nflag.physical.species.predict>`;
    :func:`estimate.frequencies <nflag.physical.estimate.frequencies>` (critical
    frequencies in Hz); :class:`units.Scales <nflag.physical.units.Scales>`;
    :func:`wall.wall_body <nflag.physical.wall.wall_body>`.
:mod:`nflag.population`
    :func:`random_cells.draw <nflag.population.random_cells.draw>`,
    :func:`random_cells.outcome <nflag.population.random_cells.outcome>`;
    :func:`sweeps.random_cell_sweep <nflag.population.sweeps.random_cell_sweep>`.
:mod:`nflag.stokeslets`
    :func:`~nflag.stokeslets.helix_constants`, :func:`~nflag.stokeslets.cell_resistance`;
    :func:`stability.critical_rates <nflag.stokeslets.stability.critical_rates>`,
    :func:`stability.first_onset <nflag.stokeslets.stability.first_onset>`.
:mod:`nflag.plot`
    :func:`figures.use_style <nflag.plot.figures.use_style>`,
    :func:`figures.save <nflag.plot.figures.save>`;
    :func:`drawing.draw_cell <nflag.plot.drawing.draw_cell>`,
    :func:`drawing.draw_mode <nflag.plot.drawing.draw_mode>`;
    :func:`numbers.number_text <nflag.plot.numbers.number_text>`.
:mod:`nflag.pencil`
    :func:`~nflag.pencil.first_onset` of any Jacobian affine in the drive.
:mod:`nflag.cli`
    the command line, ``nflag`` or ``python -m nflag``.

Each subpackage's docstring lists all its modules.  ``import nflag`` loads only the
names of the first entry above (and what they import); the subpackages and
:mod:`nflag.compare`, :mod:`nflag.pencil` are attributes of ``nflag`` that load on first
use (PEP 562, :mod:`nflag._lazy`), and each subpackage loads its own modules the same
way, so a chapter's cache key lists only the modules it used.
"""

from importlib.metadata import PackageNotFoundError, version

from nflag._lazy import submodules
from nflag.constants import BodyDrag, FlagellumConstants
from nflag.model.rft import DragCoefficients, flagellum_constants, helix, rod, rod_constants
from nflag.polygon_cell import PolygonCell
from nflag.validation import ParameterError

try:
    __version__ = version("nflag")
except PackageNotFoundError:  # running from a source tree without installation
    __version__ = "0+unknown"

#: Subpackages and shared modules reachable as attributes of ``nflag``, imported on first
#: use: ``import nflag`` must load no more modules than the names above need, because
#: the book's cache keys list the modules each chapter's kernel imported.
_SUBMODULES = ["compare", "model", "paper", "pencil", "physical", "plot", "polygon",
               "population", "stokeslets"]
__getattr__, _dir_submodules = submodules(__name__, _SUBMODULES)


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_dir_submodules()))


__all__ = [
    "BodyDrag",
    "DragCoefficients",
    "FlagellumConstants",
    "ParameterError",
    "PolygonCell",
    "__version__",
    "compare",
    "flagellum_constants",
    "helix",
    "model",
    "paper",
    "pencil",
    "physical",
    "plot",
    "polygon",
    "population",
    "rod",
    "rod_constants",
    "stokeslets",
]
