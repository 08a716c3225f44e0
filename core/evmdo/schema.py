"""JSON schemas of the public contracts, generated from the pydantic models (one source of truth)."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel

from . import contracts


def contract_models() -> dict[str, type[BaseModel]]:
    """Every public contract model by name."""
    models = {
        name: obj for name, obj in vars(contracts).items()
        if isinstance(obj, type) and issubclass(obj, BaseModel) and obj is not contracts.Contract
    }
    try:
        from .study.config import StudyConfig
        models["StudyConfig"] = StudyConfig
    except ImportError:  # the study module is optional at import time
        pass
    return dict(sorted(models.items()))


def json_schemas(names: list[str] | None = None) -> dict[str, Any]:
    """JSON schemas keyed by model name (all contracts when ``names`` is empty)."""
    models = contract_models()
    wanted = names or list(models)
    unknown = [n for n in wanted if n not in models]
    if unknown:
        from .errors import InputError
        raise InputError(f"unknown contract {unknown[0]!r}; known: {', '.join(models)}", key="schema", value=unknown[0])
    return {name: models[name].model_json_schema() for name in wanted}
