"""The wheel: every module and every file the default scenario reads is in it, so an installed
``ehubsim run`` has its main job (``.ci/run`` also builds the wheel and runs it from outside the
repository)."""

import fnmatch
from pathlib import Path

import pytest

from ehubsim.cli import DEFAULT_SCENARIO
from ehubsim.scenario import load_scenario

tomllib = pytest.importorskip("tomllib")  # Python 3.11+
ROOT = Path(__file__).resolve().parent.parent
TOOL = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]


def _source_dir(package: str) -> Path:
    mapped = TOOL.get("package-dir", {})
    return ROOT / mapped.get(package, package.replace(".", "/"))


def test_every_subpackage_is_listed():
    on_disk = {".".join(p.parent.relative_to(ROOT).parts)
               for p in (ROOT / "ehubsim").rglob("__init__.py")}
    assert on_disk <= set(TOOL["packages"])


def test_the_default_scenario_is_package_data():
    scenario = load_scenario(DEFAULT_SCENARIO)
    shipped = []
    for package, globs in TOOL["package-data"].items():
        folder = _source_dir(package)
        shipped += [p.resolve() for g in globs for p in folder.glob(g)]
    needed = scenario.inputs()
    assert needed and all(p.is_file() for p in needed)
    missing = [p for p in needed if p.resolve() not in shipped]
    assert not missing, f"not in the wheel: {missing}"
    # its attribution travels with it
    dublin = _source_dir("ehubsim.sumo_scenarios.dublin_cc")
    assert any(fnmatch.fnmatch("README.md", g)
               for g in TOOL["package-data"]["ehubsim.sumo_scenarios.dublin_cc"])
    assert (dublin / "README.md").is_file()
