"""Every tuned behaviour of the closed loop is a policy: checked in the scenario, one frozen
object, a study factor; the defaults give today's ledger."""

from __future__ import annotations

import dataclasses

import pytest
import yaml

from ehubsim.errors import ScenarioError, StudyError
from ehubsim.policies import FIELDS, NAMES, Policies, parse_policies, reference
from ehubsim.study import load_study, run_study

from .conftest import ROOT

SCEN = ROOT / "tests" / "scenarios"
#: a car that stands 400 s on the road lane of x20, on the ride from A to B
BLOCKER = """<routes>
    <route id="blocked" edges="x20"/>
    <vehicle id="blocker" route="blocked" depart="1" departPos="79" departLane="1">
        <stop lane="x20_1" endPos="81" duration="400"/>
    </vehicle>
</routes>
"""


def test_every_field_is_documented_with_its_default_and_the_object_is_frozen():
    p = Policies()
    assert tuple(f.name for f in dataclasses.fields(Policies)) == NAMES
    for f in FIELDS:
        assert f.doc and f.unit and f"`{f.name}`" in reference()
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.dismount_s = 1.0  # type: ignore[misc]
    assert p.replace(dismount_s=60.0).dismount_s == 60.0 and p.dismount_s == 120.0


@pytest.mark.parametrize(("doc", "field"), [
    ({"dismount_s": -1}, "policies.dismount_s"),
    ({"speed_lag_s": "soon"}, "policies.speed_lag_s"),
    ({"reroute_share": 1.5}, "policies.reroute_share"),
    ({"max_replans_per_step": 2.5}, "policies.max_replans_per_step"),
    ({"dismount": 60}, "policies.dismount"),
    ({"cross_s": float("nan")}, "policies.cross_s"),
    ({"reservation": {"ebike": "maybe"}}, "policies.reservation.ebike"),
])
def test_a_bad_policy_names_its_field(doc, field):
    with pytest.raises(ScenarioError) as err:
        parse_policies(doc, "s.yaml", end_s=3600)
    assert err.value.field == field


def _blocked_scenario(tmp_path):
    (tmp_path / "blocker.rou.xml").write_text(BLOCKER)
    cfg = (SCEN / "grid.sumocfg").read_text().replace("../nets/grid.net.xml",
                                                      str(ROOT / "tests" / "nets" /
                                                          "grid.net.xml"))
    (tmp_path / "grid.sumocfg").write_text(cfg)
    hubs = [{"id": "A", "edge": "x00", "pos": 60,
             "modes": {"ebike": {"vehicles": 1, "docks": 1, "soc": 0.9}}},
            {"id": "B", "edge": "x30", "pos": 100, "modes": {"ebike": {"vehicles": 0,
                                                                       "docks": 1}}}]
    (tmp_path / "hubs.yaml").write_text(yaml.safe_dump({"hubs": hubs}))
    (tmp_path / "trips.csv").write_text("id,depart_s,from_edge,to_edge,from_pos,to_pos\n"
                                        "r1,1,x00,x30,55,120\n")
    doc = {"sumo": {"config": "grid.sumocfg", "end_s": 1200,
                    "args": ["--route-files", str(tmp_path / "blocker.rou.xml")]},
           "hubs": "hubs.yaml", "demand": {"trips": "trips.csv"},
           "profiles": [{"name": "rider", "share": 1.0, "alpha": {"walk": 3.0},
                         "ban": ["ecar", "escooter"]}],
           "seed": 7, "output": "plain"}
    path = tmp_path / "scenario.yaml"
    path.write_text(yaml.safe_dump(doc))
    return path


def test_a_study_varying_dismount_s_gives_different_ledgers_and_the_default_todays(tmp_path):
    from ehubsim.runner import run
    from ehubsim.scenario import load_scenario

    base = _blocked_scenario(tmp_path)
    plain = run(load_scenario(base))  # the base scenario: the default policies
    study = tmp_path / "study.yaml"
    study.write_text(yaml.safe_dump({
        "kind": "closed-loop", "base": str(base), "factors": {"dismount_s": [60, 120]},
        "seeds": [7], "output": "out"}))
    done = run_study(load_study(study), serial=True)
    assert not done.failed
    by_level = {r["levels"]["dismount_s"]: r for r in done.records}
    ledgers = {level: (tmp_path / "out" / "runs" / r["key"] / "ledger" / "trips.csv")
               .read_bytes() for level, r in by_level.items()}
    assert ledgers["60"] != ledgers["120"]
    assert ledgers["120"] == (plain.output / "trips.csv").read_bytes()
    times = {k: r["metrics"]["realised_time_median_s"] for k, r in by_level.items()}
    assert times["60"] < times["120"]  # the rider got off sooner and walked on


def test_a_policy_factor_is_checked_when_the_study_is_read(tmp_path):
    base = _blocked_scenario(tmp_path)
    study = tmp_path / "study.yaml"
    study.write_text(yaml.safe_dump({"kind": "closed-loop", "base": str(base),
                                     "factors": {"dismount_s": [60, -5]}}))
    with pytest.raises(StudyError) as err:
        load_study(study)
    assert err.value.field == "factors.dismount_s[1]" and err.value.value == -5
