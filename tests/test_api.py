"""The public Python API: a curated top level, one named submodule per C++ subsystem, each
bound name public in one place, one function per job."""
from __future__ import annotations

import hyperspring as hs
from hyperspring import _core, geometry, io, maps, method, planning, sim

SUBMODULES = {"geometry": geometry, "method": method, "planning": planning, "sim": sim, "io": io, "maps": maps}
# Building blocks of hyperspring.maps and hyperspring.planning.rasterize, which are the public forms.
CORE_ONLY = {"grid_from_ros_data", "map_image_path", "map_image_to_grid", "map_metadata", "load_ros_map", "read_pgm",
             "rasterize"}


def test_the_top_level_holds_what_users_call():
    for name in ("load_scenario", "run_scenario", "optimize_scenario", "correct_path", "certify_path", "plan_path",
                 "plan_se2", "Scene", "Simulator", "SimulationResult", "OptimizerSettings", "OptimizerResult",
                 "SpringPathOptimizer", "HyperellipticPotential", "Obstacles", "ScenarioError", "__version__"):
        assert name in hs.__all__, name
        assert getattr(hs, name) is not None
    assert len(hs.__all__) < 50
    assert not [n for n in hs.__all__ if n.startswith("_") and n != "__version__"]


def test_every_exported_name_resolves():
    for mod in [hs, *SUBMODULES.values()]:
        for name in mod.__all__:
            assert hasattr(mod, name), f"{mod.__name__}.{name}"


def test_every_bound_name_is_public_in_one_submodule_or_the_top_level():
    homes: dict[str, list[str]] = {}
    for sub, mod in SUBMODULES.items():
        for name in mod.__all__:
            if getattr(mod, name) is getattr(_core, name, None):
                homes.setdefault(name, []).append(sub)
    for name in [n for n in dir(_core) if not n.startswith("_")]:
        if name in CORE_ONLY:
            assert name not in hs.__all__ and not homes.get(name), name
            continue
        assert name in hs.__all__ or homes.get(name), f"_core.{name} is public nowhere"
        assert len(homes.get(name, [])) <= 1, f"_core.{name} is public in {homes[name]}"


def test_no_two_submodules_export_the_same_object():
    seen: dict[int, str] = {}
    for sub, mod in SUBMODULES.items():
        for name in mod.__all__:
            obj = getattr(mod, name)
            if isinstance(obj, (int, float, str, tuple)):
                continue
            assert seen.setdefault(id(obj), f"{sub}.{name}") == f"{sub}.{name}", f"{sub}.{name} is {seen[id(obj)]}"


def test_one_rasterize_and_one_load_ros_map():
    assert not hasattr(hs, "rasterize") and not hasattr(hs, "load_ros_map")
    assert "rasterize" not in hs.scenario.__all__
    assert [s for s, m in SUBMODULES.items() if "rasterize" in m.__all__] == ["planning"]
    assert [s for s, m in SUBMODULES.items() if "load_ros_map" in m.__all__] == ["maps"]


def test_rasterize_takes_an_obstacle_set_or_a_scenario_spec():
    sc = hs.load_scenario(hs.shipped.resolve("doorway"))
    from_spec = planning.rasterize(sc.prior_map, sc.workspace, 0.1)
    scene = sc.scene()
    from_set = planning.rasterize(scene.prior_map, scene.workspace, 0.1)
    assert from_spec.cells.shape == from_set.cells.shape and (from_spec.cells == from_set.cells).all()
    assert (from_spec.cells == 100).any()
