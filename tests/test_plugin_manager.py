"""Entry-point discovery, selection with EVMDO_PLUGINS, and reporting of broken plugins."""

import sys
import textwrap

import pytest

from evmdo.errors import PluginError
from evmdo.plugins import EvmdoPluginManager


@pytest.fixture
def fake_distributions(tmp_path, monkeypatch):
    """Two installed-looking distributions: a working plugin and one that fails to import."""
    (tmp_path / "evmdo_fake_good.py").write_text(textwrap.dedent("""
        from evmdo.hookspecs import hookimpl
        from evmdo_test_support.toy_plugin import Cylinder

        @hookimpl
        def evmdo_register_subsystems(register):
            register(Cylinder())
    """))
    (tmp_path / "evmdo_fake_bad.py").write_text("raise ImportError('needs libfoo 9')\n")
    for name, module in (("good", "evmdo_fake_good"), ("bad", "evmdo_fake_bad")):
        info = tmp_path / f"evmdo_fake_{name}-1.2.3.dist-info"
        info.mkdir()
        (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: evmdo-fake-{name}\nVersion: 1.2.3\n")
        (info / "entry_points.txt").write_text(f"[evmdo]\nfake_{name} = {module}\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    yield tmp_path
    for module in ("evmdo_fake_good", "evmdo_fake_bad"):
        sys.modules.pop(module, None)


def test_broken_plugin_is_reported_and_others_keep_working(fake_distributions, monkeypatch):
    monkeypatch.setenv("EVMDO_PLUGINS", "fake_good,fake_bad")
    manager = EvmdoPluginManager()
    assert "toy_cylinder" in manager.subsystems()
    infos = {info.name: info for info in manager.infos}
    assert infos["fake_good"].error is None
    assert infos["fake_good"].distribution == "evmdo-fake-good" and infos["fake_good"].version == "1.2.3"
    assert infos["fake_good"].kinds == ["subsystem"]
    assert "needs libfoo 9" in infos["fake_bad"].error


def test_selection_loads_only_named_plugins(fake_distributions, monkeypatch):
    monkeypatch.setenv("EVMDO_PLUGINS", "fake_bad")
    manager = EvmdoPluginManager()
    assert manager.subsystems() == {}
    with pytest.raises(PluginError, match="fake_bad.*needs libfoo 9"):
        manager.subsystem("toy_cylinder")


def test_empty_selection_loads_nothing(fake_distributions, monkeypatch):
    monkeypatch.setenv("EVMDO_PLUGINS", "")
    manager = EvmdoPluginManager()
    assert manager.subsystems() == {} and manager.infos == []


def test_discovery_is_lazy(fake_distributions, monkeypatch):
    monkeypatch.setenv("EVMDO_PLUGINS", "fake_good")
    manager = EvmdoPluginManager()
    assert "evmdo_fake_good" not in sys.modules
    manager.subsystems()
    assert "evmdo_fake_good" in sys.modules


def test_blocked_discovery_ignores_installed_plugins(fake_distributions):
    assert EvmdoPluginManager(discover=False).subsystems() == {}
