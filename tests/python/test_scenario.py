"""Scenarios: every reader, the round trip through to_dict, and errors as the CLI words them."""

import pickle

import numpy as np
import pytest

import sensepath
from conftest import THESIS_SCENARIO


def test_from_dict_fills_the_thesis_defaults(scenario):
    assert scenario.start == (300.0, 500.0, 0.35)
    assert scenario.turn_radius == 1700.0 and scenario.speed == 394.0
    np.testing.assert_array_equal(scenario.targets, np.array(THESIS_SCENARIO["targets"]))
    d = scenario.to_dict()
    assert d["sensor"] == {"type": "rectangle", "along_track": 820.0, "cross_track": 2000.0}
    assert not scenario.closed and not scenario.free_start


def test_every_reader_gives_the_same_scenario(scenario, tmp_path):
    assert sensepath.Scenario.from_dict(scenario.to_dict()) == scenario
    assert sensepath.Scenario.from_json(scenario.to_json()) == scenario
    path = tmp_path / "s.json"
    path.write_text(scenario.to_json())
    assert sensepath.Scenario.from_file(path) == scenario
    assert sensepath.Scenario.from_file(str(path), format="json") == scenario
    assert pickle.loads(pickle.dumps(scenario)) == scenario


def test_targets_txt_is_the_thesis_format(tmp_path):
    text = "300,500,0.35\n3\n2600,1900\n3400,800\n1700,3300\n7\n"
    s = sensepath.Scenario.from_targets_txt(text)
    assert s.id == "7" and s.start == (300.0, 500.0, 0.35)
    np.testing.assert_array_equal(s.targets, [[2600, 1900], [3400, 800], [1700, 3300]])
    (tmp_path / "targets.txt").write_text(text + text.replace("\n7\n", "\n8\n"))
    both = sensepath.load_scenarios(tmp_path / "targets.txt")
    assert [x.id for x in both] == ["7", "8"]
    with pytest.raises(ValueError, match="holds 2 scenarios; one is expected here"):
        sensepath.Scenario.from_file(tmp_path / "targets.txt")


def test_closed_tours_regions_and_disk_sensors_as_the_model_has_them():
    s = sensepath.Scenario({"tour": "closed", "vehicle": {"turn_radius": 0.5},
                            "sensor": {"type": "disk", "radius": 0.2},
                            "targets": [[4.0, 0.0, 0.5], [1.0, 3.0], [2.0, 1.0, 0.25]]})
    assert s.closed and s.free_start and s.start is None
    assert s.regions == [0.5, 0.0, 0.25]
    d = s.to_dict()
    assert d["tour"] == "closed" and d["targets"][0] == [4.0, 0.0, 0.5]
    assert "x" not in d["vehicle"]
    assert sensepath.Scenario(d) == s


def test_dtspn_instance_needs_its_turn_radius(tmp_path):
    path = tmp_path / "i.txt"
    path.write_text("4.86392 0.149846 0.25\n1.46245 3.64452 0.25\n")
    s = sensepath.Scenario.from_file(path, format="dtspn", turn_radius=0.5)
    assert s.closed and s.free_start and s.turn_radius == 0.5 and s.regions == [0.25, 0.25]


def test_numpy_values_are_read_as_their_numbers(scenario):
    d = scenario.to_dict()
    d["targets"] = np.array(d["targets"])
    d["vehicle"]["heading"] = np.float32(0.25)
    s = sensepath.Scenario(d)
    np.testing.assert_array_equal(s.targets, scenario.targets)
    assert s.start[2] == 0.25


@pytest.mark.parametrize("text", [
    '{"vehicle": {"x": 0, "y": 0, "heading": 0}, "targets": []}',
    '{"vehicle": {"x": 0, "y": 0, "heading": 0, "turn_radius": -1}, "targets": [[1, 2]]}',
    '{"vehicle": {"x": 0, "y": 0}, "targets": [[1, 2]]}',
    '{"vehicle": {"x": 0, "y": 0, "heading": 0}, "targets": [[1, 2, -3]]}',
    '{"vehicle": {"x": 0, "y": 0, "heading": 0}, "targets": [[1, 2]], "colour": 1}',
    '{"vehicle": {"x": 0, "y": 0, "heading": 0}, "targets": [[1, 2]',
])
def test_bad_scenarios_raise_the_cli_message(text, cli, tmp_path):
    path = tmp_path / "bad.json"
    path.write_text(text)
    expected = cli.error("plan", "--scenario", path, "--planner", "potential-single")
    with pytest.raises(ValueError) as raised:
        sensepath.Scenario.from_file(path)
    assert str(raised.value) == expected


def test_a_dict_with_a_non_json_value_names_the_field(scenario):
    d = scenario.to_dict()
    d["vehicle"]["heading"] = object()
    with pytest.raises(ValueError, match=r"^scenario\.vehicle\.heading: object is not a JSON value$"):
        sensepath.Scenario(d)


def test_generate_gives_the_cli_set(cli):
    ours = sensepath.generate(3, 5, seed=11)
    done = cli.run("generate", "--targets", 3, "--count", 5, "--seed", 11)
    assert done.returncode == 0
    assert "".join(s.to_json() + "\n" for s in ours) == done.stdout
    assert sensepath.generate(3, 5, 11)[4] == ours[4]
    with pytest.raises(ValueError) as raised:
        sensepath.generate(0, 5, 11)
    assert str(raised.value) == cli.error("generate", "--targets", 0)


def test_the_type_stubs_name_what_the_module_has():
    import ast
    import os

    from sensepath import _sensepath
    stubs = ast.parse(open(os.path.join(os.path.dirname(sensepath.__file__), "_sensepath.pyi")).read())
    stubbed = {}
    for node in stubs.body:
        if isinstance(node, ast.ClassDef):
            stubbed[node.name] = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
        elif isinstance(node, ast.FunctionDef):
            stubbed[node.name] = None
    public = {n for n in dir(_sensepath) if not n.startswith("__")}
    assert set(stubbed) == public
    for name, members in stubbed.items():
        if members is None or name == "Samples":
            continue
        runtime = {n for n in dir(getattr(_sensepath, name)) if not n.startswith("_")}
        assert members - {"__init__", "__eq__", "__bool__"} == runtime, name
    assert set(sensepath.__all__) == (public - {"_runs"}) | {"load_runs"}
