"""The public names of massprop, each re-exported from the module that defines it: the
one list of them. ``__init__.py`` reads this file to import each name when it is first
used (and to make ``__all__``); type checkers read it as the package's interface. One
name per line, ``from .MODULE import NAME as NAME`` (so no import sorting here)."""

# ruff: noqa: I001

from ._core import CheckReport as CheckReport
from ._core import ErrorBounds as ErrorBounds
from ._core import InputSensitivity as InputSensitivity
from ._core import MassPropError as MassPropError
from ._core import MeshError as MeshError
from ._core import MeshFormatError as MeshFormatError
from ._core import Part as Part
from ._core import __version__ as __version__
from ._core import simd_path as simd_path
from ._core import Uncertainty as Uncertainty
from ._batch import batch as batch
from ._examples import example as example
from ._gradients import Gradients as Gradients
from ._gradients import Motions as Motions
from ._gradients import gradients as gradients
from ._gradients import moment_gradients as moment_gradients
from ._gradients import vjp as vjp
from ._mesh import Mesh as Mesh
from ._mesh import convex_hull as convex_hull
from ._mesh import load as load
from ._parts import mass_properties_per_part as mass_properties_per_part
from ._parts import split_parts as split_parts
from ._step.model import StepModel as StepModel
from ._step.model import read_step as read_step
from ._pictures.picture import Picture as Picture
from ._primitives import EquivalentBox as EquivalentBox
from ._primitives import EquivalentEllipsoid as EquivalentEllipsoid
from ._primitives import equivalent_box as equivalent_box
from ._primitives import equivalent_ellipsoid as equivalent_ellipsoid
from ._result import MassProperties as MassProperties
from ._result import PartProperties as PartProperties
from ._props import check as check
from ._props import mass_properties as mass_properties
from ._props import moments as moments
from ._props import view as view
from ._batch.results import read_results as read_results
from ._batch.results import write_batch as write_batch
from ._units import MATERIALS as MATERIALS
from .formats import save as save
