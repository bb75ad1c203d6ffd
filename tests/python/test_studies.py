"""Studies: landscapes as numpy views, experiment sweeps and their results as DataFrames."""

import json
import sqlite3

import numpy as np
import pandas
import pytest

import sensepath
from test_plan import without_stats


def two_targets():
    return sensepath.Scenario({"vehicle": {"x": 0.0, "y": 0.0, "heading": 0.0},
                               "targets": [[3000.0, 1000.0], [1500.0, 3500.0]]})


def test_landscape_of_720_by_720_points_is_returned_without_a_copy():
    land = sensepath.landscape(sensepath.generate(3, 1, seed=4)[0], "dubins", dims=(0, 1), points=720)
    values = land.values
    assert values.shape == (720, 720) and values.dtype == np.float64
    assert values.base is land and not values.flags.owndata
    assert land.axis0.base is land and land.axis1.base is land
    # The buffer protocol hands out the same memory.
    view = np.asarray(land)
    assert view.shape == (720, 720)
    assert view.__array_interface__["data"][0] == values.__array_interface__["data"][0]
    assert np.isfinite(values).all() and (values > 0).all()
    assert land.dims == (0, 1) and land.param == "dubins"


def test_landscape_is_the_cli_grid(cli, tmp_path):
    s = sensepath.generate(3, 1, seed=4)[0]
    (tmp_path / "s.json").write_text(s.to_json())
    done = cli.run("landscape", "--scenario", tmp_path / "s.json", "--param", "dubins",
                   "--dims", "0,1", "--points", 9, "--order", "2,0,1", "--base", "0.5,1.5")
    assert done.returncode == 0, done.stderr
    rows = np.loadtxt(done.stdout.splitlines()[1:], delimiter=",")
    land = sensepath.landscape(s, "dubins", dims=[0, 1], points=9, order=[2, 0, 1], base=[0.5, 1.5])
    assert land.to_csv() == done.stdout
    # CSV rows (10 significant digits) run over x0 fastest: values[j, i] is the length at
    # (axis0[i], axis1[j]).
    np.testing.assert_allclose(rows[:, 2].reshape(9, 9), land.values, rtol=1e-9)
    np.testing.assert_allclose(rows[:9, 0], land.axis0, rtol=1e-9)
    np.testing.assert_allclose(rows[::9, 1], land.axis1, rtol=1e-9)
    rough = land.roughness()
    assert f"roughness: {rough.lines} lines" in done.stderr
    one = sensepath.landscape(s, "dubins-reduced", points=16)
    assert one.values.shape == (16,) and one.axis1.shape == (0,)


def test_landscape_errors_are_the_library_messages():
    with pytest.raises(ValueError, match=r"unknown parameterization .headings. \(known: dubins, dubins-reduced, linkage\)"):
        sensepath.landscape(two_targets(), "headings")
    with pytest.raises(ValueError, match="dims takes one or two variables"):
        sensepath.landscape(two_targets(), dims=[0, 1, 2])
    with pytest.raises(ValueError):
        sensepath.landscape(two_targets(), order=[0, 0])
    with pytest.raises(ValueError, match="linkage: unknown option"):
        sensepath.landscape(two_targets(), colour=1)


CONFIG = {
    "scenarios": {"generate": {"targets": 3, "count": 4, "seed": 9}},
    "planners": ["potential-single", {"name": "optimal", "label": "exact"}],
    "steps_ft": [400],
    "time_limit_s": 10,
}


def test_run_experiment_and_load_runs(tmp_path):
    db = tmp_path / "study.sqlite"
    summary = sensepath.run_experiment(CONFIG, db, jobs=2)
    assert (summary.listed, summary.ran, summary.skipped, summary.not_ok) == (8, 8, 0, 0)
    # The same runs (the memory limit a run gets, its share of the default for 2 jobs, is part
    # of its key) are all skipped.
    again = sensepath.run_experiment(CONFIG, str(db), jobs=2)
    assert (again.ran, again.skipped) == (0, 8)
    runs = sensepath.load_runs(db)
    assert isinstance(runs, pandas.DataFrame) and len(runs) == 8
    assert set(runs["label"]) == {"potential-single", "exact"}
    assert set(runs["experiment"]) == {"study"}
    assert runs["length_rt"].dtype == np.float64 and runs["senses_all"].all()
    # Each run is the plan() of its scenario with the same settings.
    for row in runs.itertuples():
        s = sensepath.Scenario.from_json(row.scenario_json)
        p = sensepath.plan(s, row.planner, step_rad=row.step_rad, seed=row.seed, time_limit=10)
        assert p.length == row.length and p.status == row.status
        assert without_stats(json.loads(row.path_json)) == without_stats(p.to_dict())
    assert len(sensepath.load_runs(db, latest=True)) == 8
    # One column per column of the table, with its values, then the two derived from bounds
    # (none here: the config asks for no bound).
    with sqlite3.connect(db) as con:
        assert list(runs.columns) == [r[1] for r in con.execute("PRAGMA table_info(runs)")] + [
            "lower_bound", "gap"]
        lengths = dict(con.execute("SELECT run_key, length FROM runs"))
    assert dict(zip(runs["run_key"], runs["length"])) == lengths
    assert runs["gap"].isna().all()


def test_a_config_with_a_bound_gives_every_run_its_gap(tmp_path):
    db = tmp_path / "bound.sqlite"
    summary = sensepath.run_experiment({**CONFIG, "bound": {"time_limit_s": 1}}, db, jobs=2)
    assert (summary.bounds_ran, summary.bounds_skipped) == (4, 0)
    runs = sensepath.load_runs(db)
    with sqlite3.connect(db) as con:
        best = dict(con.execute("SELECT scenario_hash, max(lower_bound) FROM bounds "
                                "GROUP BY scenario_hash"))
    assert set(best) == set(runs["scenario_hash"])
    for row in runs.itertuples():
        assert row.lower_bound == best[row.scenario_hash]
        assert row.lower_bound <= row.length * (1 + 1e-9)
        assert row.gap == pytest.approx(row.length / row.lower_bound - 1, abs=1e-12)


def test_run_experiment_reads_config_files_and_gives_the_cli_errors(cli, tmp_path):
    good = tmp_path / "good.json"
    good.write_text(json.dumps(CONFIG))
    summary = sensepath.run_experiment(good, tmp_path / "good.sqlite")
    assert summary.ran == 8
    assert set(sensepath.load_runs(tmp_path / "good.sqlite")["experiment"]) == {"good"}
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({**CONFIG, "planners": ["no-such-planner"]}))
    expected = cli.error("experiment", bad, "--db", tmp_path / "bad.sqlite")
    with pytest.raises(ValueError) as raised:
        sensepath.run_experiment(bad, tmp_path / "bad.sqlite")
    assert str(raised.value) == expected
    with pytest.raises(ValueError, match=r"^db: '.*missing.sqlite': no such results database$"):
        sensepath.load_runs(tmp_path / "missing.sqlite")
    assert not (tmp_path / "missing.sqlite").exists()
    with pytest.raises(ValueError, match="jobs must be positive"):
        sensepath.run_experiment(CONFIG, tmp_path / "x.sqlite", jobs=0)
