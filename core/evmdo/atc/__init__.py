"""ATC coordinators: nested (the thesis's) and augmented-Lagrangian (Tosserams et al. 2006)."""

from .nested import NestedATC, SubsystemLink, SystemEvaluation

__all__ = ["NestedATC", "SubsystemLink", "SystemEvaluation"]
