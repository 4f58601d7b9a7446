"""Placement: choose hub sites from candidates for an O-D set (``ehubsim place``)."""

from .problem import Labels, Objective, PlacementError, PlacementProblem
from .search import Placement, greedy, leave_one_out

__all__ = ["Labels", "Objective", "Placement", "PlacementError", "PlacementProblem", "greedy",
           "leave_one_out"]
