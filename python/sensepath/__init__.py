"""sensepath: the shortest flyable path along which an aircraft's sensor footprint passes over
every target of a group of closely spaced, known targets (Howlett 2003), for scripted studies.

The module calls the same C++ library as the ``sensepath`` command line, so both give the same
plans and, for bad input, the same one-line messages (raised as ValueError).

Scenarios:   Scenario(dict), Scenario.from_json / from_file / from_targets_txt, load_scenarios,
             generate (the seeded thesis distribution)
Planning:    planners() (descriptions, options, defaults, capabilities), plan() -> Plan
             (status, length, length_rt, order, visits, stats, details, sample(ds)), verify()
Studies:     landscape() -> Landscape (numpy views, no copy), run_experiment(), load_runs()
             -> pandas.DataFrame
"""

from __future__ import annotations

import os
from typing import TYPE_CHECKING, Union

from . import _sensepath
from ._sensepath import (
    Landscape,
    OptionInfo,
    Plan,
    PlannerInfo,
    Roughness,
    RunSummary,
    Samples,
    Scenario,
    Stats,
    Verification,
    Visit,
    generate,
    landscape,
    load_scenarios,
    plan,
    planners,
    run_experiment,
    verify,
)

if TYPE_CHECKING:
    import pandas

__all__ = [
    "Landscape", "OptionInfo", "Plan", "PlannerInfo", "Roughness", "RunSummary", "Samples", "Scenario",
    "Stats", "Verification", "Visit", "generate", "landscape", "load_runs", "load_scenarios",
    "plan", "planners", "run_experiment", "verify",
]

for _name in __all__:
    _obj = globals().get(_name)
    if isinstance(_obj, type):
        _obj.__module__ = __name__  # help() and repr name sensepath.Plan, not the extension


def load_runs(db: Union[str, os.PathLike], latest: bool = False) -> "pandas.DataFrame":
    """The table ``runs`` of a results database (run_experiment, ``sensepath experiment``) as a
    pandas DataFrame, one row per run, one column per field (experiments/configs/README.md),
    then ``lower_bound`` and ``gap`` from the table ``bounds`` (NaN when no bound of the run's
    scenario is stored; docs/formats.md).

    latest: of the runs of one label, scenario, step and seed stored again under another run key
    (other options), keep only the last, as ``sensepath report`` counts them.
    """
    import pandas

    return pandas.DataFrame(_sensepath._runs(os.fspath(db), latest))
