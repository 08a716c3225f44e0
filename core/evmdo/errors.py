"""Errors the CLI turns into one clear line and exit code 2."""


class EvmdoError(Exception):
    """Base of every error evmdo reports to a user."""


class InputError(EvmdoError, ValueError):
    """Bad user input: names the file, the key and the value."""

    def __init__(self, message: str, *, source: str | None = None, key: str | None = None, value: object = None):
        self.source, self.key, self.value = source, key, value
        parts = [p for p in (source, key and f"key '{key}'") if p]
        prefix = ": ".join(parts)
        super().__init__(f"{prefix}: {message}" if prefix else message)


class PluginError(EvmdoError):
    """A plugin is missing, failed to load, or raised."""
