"""The planner's ROS parameters: enumerated from the bound settings types (no field list typed),
with descriptions and ranges; a Nav2-style params YAML is checked and applied."""
from __future__ import annotations

import pytest

from hyperspring import _core
from hyperspring.ros import params
from hyperspring.ros.planner_node import planner_groups
from hyperspring.scenario import load_scenario
from hyperspring.shipped import resolve


@pytest.fixture(scope="module")
def groups():
    return planner_groups(load_scenario(resolve("doorway")), "adaptive")


def test_every_scalar_field_of_the_bound_settings_is_a_parameter(groups):
    plist = {q.name: q for q in params.settings_parameters(groups)}
    # every writable scalar property of OptimizerSettings appears, whatever its name
    for key, prop in vars(_core.OptimizerSettings).items():
        if isinstance(prop, property) and not key.startswith("_"):
            value = getattr(groups["optimizer"], key)
            if isinstance(value, (bool, int, float)):
                assert f"optimizer.{key}" in plist, key
    assert plist["optimizer.adaptive.time_budget"].value == groups["optimizer"].adaptive.time_budget
    assert plist["controller.replan_rate"].value == groups["controller"].replan_rate
    n = plist["potential.n"]
    assert n.lo == 1.0 and n.hi is None and "shape exponent" in n.description
    assert plist["potential.B"].lo == 0.0
    assert plist["optimizer.model"].value == "adaptive"  # enums by name
    assert not any(name.endswith("candidates") for name in plist)  # lists are not parameters


def test_ranges_are_read_from_the_descriptions():
    assert params._range("chance of no return per beam, in [0, 1)") == (0.0, 1.0)
    assert params._range("[m], > 0") == (0.0, None)
    assert params._range("cut-off of d (Eq. 4), >= d_max") == (None, None)
    assert params._range("[Hz], > 0, <= simulation.physics_rate") == (0.0, None)


def test_params_file_is_checked_and_applied(tmp_path, groups):
    plist = params.settings_parameters(groups)
    good = tmp_path / "good.yaml"
    good.write_text("hyperspring_planner:\n  ros__parameters:\n    use_sim_time: true\n    potential:\n      n: 6.0\n"
                    "    optimizer.adaptive.max_attempts: 3\n")
    values = params.load_params_file(str(good), "hyperspring_planner", plist)
    assert values == {"use_sim_time": True, "potential.n": 6.0, "optimizer.adaptive.max_attempts": 3}
    params.apply_values(groups, values)
    assert groups["potential"].n == 6.0 and groups["optimizer"].adaptive.max_attempts == 3
    for body, match in (("potential.nn: 1.0", "unknown parameter 'potential.nn'"),
                        ("potential.n: 0.5", "outside"), ("potential.n: fast", "expected float"),
                        ("optimizer.adaptive.max_attempts: 2.5", "expected int")):
        bad = tmp_path / "bad.yaml"
        bad.write_text(f"hyperspring_planner:\n  ros__parameters:\n    {body}\n")
        with pytest.raises(ValueError, match=match):
            params.load_params_file(str(bad), "hyperspring_planner", plist)
    with pytest.raises(ValueError, match="does not exist"):
        params.load_params_file(str(tmp_path / "none.yaml"), "hyperspring_planner", plist)
    with pytest.raises(ValueError, match="expected one of"):
        params.apply_values(groups, {"optimizer.model": "magic"})


def test_params_command_prints_a_loadable_file(tmp_path, capsys):
    from hyperspring import cli

    assert cli.main(["ros", "params", "doorway"]) == 0
    text = capsys.readouterr().out
    f = tmp_path / "p.yaml"
    f.write_text(text)
    plist = params.settings_parameters(planner_groups(load_scenario(resolve("doorway")), "adaptive"))
    values = params.load_params_file(str(f), "hyperspring_planner", plist)
    assert set(values) == {q.name for q in plist}


def test_bad_node_arguments_are_usage_errors(tmp_path, capsys):
    from hyperspring import cli

    for argv, match in ((["ros", "launch", "doorway", "--timeout", "-1"], "seconds > 0"),
                        (["ros", "sim", "doorway", "--domain-id", "0"], "domain id in [1, 100]"),
                        (["ros", "planner", "doorway", "--method", "magic"], "unknown method 'magic'"),
                        (["ros", "planner", "doorway", "--params-file", str(tmp_path / "no.yaml")], "does not exist")):
        try:
            rc = cli.main(argv)
        except SystemExit as e:  # argparse's usage errors
            rc = e.code
        assert rc == 2, argv
        assert match in capsys.readouterr().err, argv
