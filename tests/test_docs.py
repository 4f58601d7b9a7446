"""The documentation site's generated references cover what the code accepts: every scenario
key, policy and mode parameter, every command (docs/hooks.py; CI builds the site strict)."""

from __future__ import annotations

import dataclasses
import importlib.util

import pytest

from .conftest import ROOT

pytest.importorskip("mkdocs")


def hooks():
    spec = importlib.util.spec_from_file_location("docs_hooks", ROOT / "docs" / "hooks.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_scenario_reference_names_every_key_policy_and_mode_parameter():
    from ehubsim import scenario
    from ehubsim.modes import ModeParams
    from ehubsim.policies import FIELDS

    text = hooks().scenario_reference()
    for keys in (scenario._TOP, scenario._SUMO, scenario._DEMAND, scenario._ROUTER):
        for key in keys:
            assert f"`{key}`" in text, key
    for f in FIELDS:
        assert f"| `{f.name}` | {f.unit.replace('|', chr(92) + '|')} |" in text, f.name
    for f in dataclasses.fields(ModeParams):
        assert f"| `{f.name}` |" in text, f.name


def test_the_cli_reference_has_every_command_with_its_options():
    from ehubsim.cli import _parser

    text = hooks().cli_reference()
    sub = next(a for a in _parser()._actions if a.dest == "command")
    for name, parser in sub.choices.items():
        assert f"## ehubsim {name}\n" in text, name
        for action in parser._actions:
            for opt in action.option_strings:
                assert opt in text, (name, opt)
