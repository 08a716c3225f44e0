"""System and local optimizers shared by the core and the plugins."""

from .nomad import NomadResult, nomad_minimize

__all__ = ["NomadResult", "nomad_minimize"]
