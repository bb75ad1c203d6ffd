"""Planning from Python: the registry's planners, plan() and Plan, verify(), errors and limits,
and the same plans as the command line."""

import json
import math
import threading
import time

import numpy as np
import pytest

import sensepath

# Planners of the comparison with the CLI, with options (a list is given to the CLI joined by
# commas); those not registered in this build are left out.
COMPARED = {"potential-single": {}, "potential-multi": {}, "branch-single": {}, "optimal": {},
            "nilrta": {}, "dubins-bracket": {}, "dubins-reduced": {},
            "linkage-bracket": {"order": [2, 0, 1]}}


def registered(names):
    known = {p.name for p in sensepath.planners()}
    return [n for n in names if n in known]


def without_stats(plan_dict):
    """A plan without what differs between two runs of it: its stats, and in its details the
    times (keys ending in _s, seconds) and whether a cached table was read from disk."""
    out = {k: v for k, v in plan_dict.items() if k != "stats"}
    if "details" in out:
        out["details"] = {k: v for k, v in out["details"].items()
                          if not k.endswith("_s") and k != "table_from_disk"}
    return out


def test_planners_are_the_registry_as_the_cli_lists_it(cli):
    listed = cli.json("planners", "--json")
    ours = sensepath.planners()
    assert [p.name for p in ours] == [p["name"] for p in listed]
    for p, q in zip(ours, listed):
        assert p.description == q["description"]
        assert p.capabilities == q["capabilities"]
        assert [o.key for o in p.options] == [o["key"] for o in q["options"]]
        for o, r in zip(p.options, q["options"]):
            assert (o.type, o.help, o.range) == (r["type"], r["help"], r["range"])
            # The typed default is the value of the CLI's text.
            if o.type in ("string", "choice"):
                assert o.default == r["default"]
            elif o.type == "bool":
                assert r["default"] == ("true" if o.default else "false")
            else:
                assert isinstance(o.default, float if o.type == "real" else int)
                assert json.loads(r["default"]) == o.default
        assert p.defaults == {o.key: o.default for o in p.options}


@pytest.mark.parametrize("planner", registered(COMPARED))
def test_python_and_the_cli_give_identical_plans(planner, cli, tmp_path):
    options = COMPARED[planner]
    opts = [x for k, v in options.items() for x in ("--opt", f"{k}={','.join(map(str, v))}")]
    for k, s in enumerate(sensepath.generate(3, 3, seed=5)):
        path = tmp_path / f"{k}.json"
        path.write_text(s.to_json())
        theirs = cli.json("plan", "--scenario", path, "--planner", planner, "--step", 300,
                          "--seed", 3, *opts, "--json")
        ours = sensepath.plan(s, planner, step=300, seed=3, **options)
        assert without_stats(ours.to_dict()) == without_stats(theirs), (planner, k)


def test_options_are_given_as_keywords_as_the_cli_takes_them(scenario, cli, tmp_path):
    path = tmp_path / "s.json"
    path.write_text(scenario.to_json())
    theirs = cli.json("plan", "--scenario", path, "--planner", "potential-single",
                      "--opt", "sensing=along", "--json")
    ours = sensepath.plan(scenario, "potential-single", sensing="along")
    assert without_stats(ours.to_dict()) == without_stats(theirs)


def test_plan_fields(scenario):
    p = sensepath.plan(scenario, "potential-single")
    d = p.to_dict()
    assert p.status == "ok" and p.ok and p.senses_all and p.closes and p.message == ""
    assert p.planner == "potential-single"
    assert p.length == d["length"] and p.length_rt == d["length_rt"]
    assert p.length_rt == pytest.approx(p.length / 1700.0, rel=1e-15)
    assert sorted(p.order) == [0, 1, 2] and p.order == d["order"]
    assert [(v.target, v.s, v.t) for v in p.visits] == [(v["target"], v["s"], v["t"]) for v in d["visits"]]
    assert p.stats.wall_s == d["stats"]["wall_s"] and p.stats.nodes_expanded == d["stats"]["nodes_expanded"]
    assert p.start == (300.0, 500.0, 0.35)
    assert sum(length for _, length in p.segments) == pytest.approx(p.length, rel=1e-12)
    assert isinstance(p.details, dict)
    assert json.loads(p.to_json()) == d


def test_sample_follows_the_flown_path(scenario):
    p = sensepath.plan(scenario, "optimal")
    ds = 50.0
    x, y, heading, s = p.sample(ds)
    assert x.dtype == np.float64 and len(x) == len(y) == len(heading) == len(s)
    assert (x[0], y[0], heading[0], s[0]) == (300.0, 500.0, 0.35, 0.0)
    assert s[-1] == pytest.approx(p.length, rel=1e-12)
    steps = np.diff(s)
    assert np.all(steps > 0) and np.all(steps <= ds * (1 + 1e-12))
    # Between two poses the vehicle flies a straight or an arc of the turn radius: the chord is
    # 2 R sin(ds / 2R), never longer than the arc, and the heading turns by ds / R at most.
    chord = np.hypot(np.diff(x), np.diff(y))
    r = scenario.turn_radius
    assert np.all(chord <= steps * (1 + 1e-9))
    assert np.all(chord >= 2 * r * np.sin(steps / (2 * r)) * (1 - 1e-9))
    turn = np.abs(np.angle(np.exp(1j * np.diff(heading))))
    assert np.all(turn <= steps / r * (1 + 1e-9) + 1e-12)
    # The ends of the segments, flown in closed form here, are among the samples.
    px, py, ph = p.start
    at = 0.0
    for kind, length in p.segments:
        if kind == "S":
            px, py = px + length * math.cos(ph), py + length * math.sin(ph)
        else:
            turn = (1 if kind == "L" else -1) * length / r
            px += (1 if kind == "L" else -1) * r * (math.sin(ph + turn) - math.sin(ph))
            py -= (1 if kind == "L" else -1) * r * (math.cos(ph + turn) - math.cos(ph))
            ph += turn
        at += length
        k = int(np.argmin(np.abs(s - at)))
        assert s[k] == pytest.approx(at, rel=1e-12)
        assert (x[k], y[k]) == (pytest.approx(px, abs=1e-6), pytest.approx(py, abs=1e-6))
    with pytest.raises(ValueError, match="ds must be a positive number"):
        p.sample(0.0)


def test_verify_accepts_plans_and_their_json_and_finds_a_wrong_length(scenario, cli, tmp_path):
    p = sensepath.plan(scenario, "potential-single")
    for form in (p, p.to_dict(), p.to_json(), sensepath.Plan.from_json(p.to_json())):
        v = sensepath.verify(scenario, form)
        assert v and v.valid and v.problem == ""
        assert v.reflown.length == pytest.approx(p.length, rel=1e-12)
    wrong = p.to_dict()
    wrong["length"] *= 1.01
    v = sensepath.verify(scenario, wrong)
    assert not v and not v.valid
    (tmp_path / "s.json").write_text(scenario.to_json())
    (tmp_path / "p.json").write_text(json.dumps(wrong))
    done = cli.run("verify", "--scenario", tmp_path / "s.json", "--plan", tmp_path / "p.json")
    assert done.returncode == 1 and done.stdout.strip() == "invalid: " + v.problem
    with pytest.raises(ValueError, match="plan.schema"):
        sensepath.verify(scenario, {"status": "ok"})
    with pytest.raises(ValueError, match="malformed JSON"):
        sensepath.verify(scenario, "{")


def test_bad_input_raises_the_cli_message(scenario, cli, tmp_path):
    path = tmp_path / "s.json"
    path.write_text(scenario.to_json())
    cases = [
        (dict(planner="no-such-planner"), ["--planner", "no-such-planner"]),
        (dict(planner="potential-single", sensing="sideways"),
         ["--planner", "potential-single", "--opt", "sensing=sideways"]),
        (dict(planner="potential-single", no_such_option=1),
         ["--planner", "potential-single", "--opt", "no_such_option=1"]),
        (dict(planner="optimal", step_rad=4.0), ["--planner", "optimal", "--step-rad", "4"]),
    ]
    for kwargs, args in cases:
        expected = cli.error("plan", "--scenario", path, *args)
        with pytest.raises(ValueError) as raised:
            sensepath.plan(scenario, **kwargs)
        assert str(raised.value) == expected, kwargs
    closed = sensepath.Scenario({**scenario.to_dict(), "tour": "closed"})
    (tmp_path / "c.json").write_text(closed.to_json())
    expected = cli.error("plan", "--scenario", tmp_path / "c.json", "--planner", "potential-single")
    with pytest.raises(ValueError) as raised:
        sensepath.plan(closed, "potential-single")
    assert str(raised.value) == expected
    for kwargs in (dict(step=100, step_rad=0.1), dict(step=-1), dict(time_limit=0),
                   dict(node_limit=-1), dict(memory_limit=-1)):
        with pytest.raises(ValueError):
            sensepath.plan(scenario, "optimal", **kwargs)


def test_limits_give_a_plan_with_the_limit_status(scenario):
    p = sensepath.plan(scenario, "optimal", step_rad=0.05, node_limit=200)
    assert p.status == "node_limit" and not p.ok and p.message
    p = sensepath.plan(scenario, "lrta", step_rad=0.05, time_limit=0.05)
    assert p.status == "time_limit" and not p.ok


def test_threads_plan_in_parallel_and_give_the_sequential_plans(scenario):
    # A plan that holds the GIL would run alone: every plan would start after the one before it
    # ended. With the GIL released, the threads' plans are all in flight at once.
    spans = [None] * 3

    def held_to_its_limit(k):
        start = time.monotonic()
        p = sensepath.plan(scenario, "lrta", step_rad=0.05, time_limit=0.3)
        spans[k] = (start, time.monotonic(), p.status)

    threads = [threading.Thread(target=held_to_its_limit, args=(k,)) for k in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(status == "time_limit" for _, _, status in spans)
    assert max(start for start, _, _ in spans) < min(end for _, end, _ in spans)

    scenarios = sensepath.generate(3, 8, seed=2)
    sequential = [sensepath.plan(s, "optimal").to_dict() for s in scenarios]
    parallel = [None] * len(scenarios)

    def worker(k):
        parallel[k] = sensepath.plan(scenarios[k], "optimal").to_dict()

    threads = [threading.Thread(target=worker, args=(k,)) for k in range(len(scenarios))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert [without_stats(p) for p in parallel] == [without_stats(p) for p in sequential]


def test_help_documents_the_module():
    assert "Plans `scenario`" in sensepath.plan.__doc__
    assert sensepath.Plan.__module__ == "sensepath"
    assert "step_rad" in sensepath.plan.__doc__
