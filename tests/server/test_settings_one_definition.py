"""One definition of a run's settings: the domain's dataclasses. The CLI's flags, the API's request schema, the
dashboards' forms (which read that schema) and the docs' tables must show the same defaults and bounds.

In-process and fast: the argparse parser, the app's OpenAPI document, the request models, and the dashboards'
own ``settings.js`` run under Node against that document.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
from pydantic import ValidationError

from demoshape.cli import build_parser
from demoshape.core.configs import AgentSettings, AnalysisSettings, LearningSettings, StudyConfig
from demoshape.core.settings_spec import SYMBOLS, Bounds, Spec, specs
from demoshape.core.transfer import CONDITION_KINDS, KINDS, ValueScale
from demoshape.server.api.job_schemas import AnalysisIn, RunIn
from demoshape.server.app import create_app
from demoshape.server.settings import Settings

ROOT = Path(__file__).resolve().parents[2]
DASHBOARD = ROOT / "web" / "dashboard"
CONFIGS = (StudyConfig, LearningSettings, ValueScale, AnalysisSettings, AgentSettings)
AGENT = tuple(specs(AgentSettings))
"""The agent space and L choices: flags of reproduce and analyze, fields of both requests."""

REPRODUCE = {
    "--maze": (StudyConfig, "maze"),
    "--runs": (LearningSettings, "runs"),
    "--episodes": (LearningSettings, "episodes"),
    "--demos": (StudyConfig, "demos"),
    "--radii": (StudyConfig, "radii"),
    "--conditions": (StudyConfig, "conditions"),
    "--seed": (LearningSettings, "seed"),
    "--alpha": (LearningSettings, "alpha"),
    "--gamma": (LearningSettings, "gamma"),
    "--epsilon": (LearningSettings, "epsilon"),
    "--scale": (ValueScale, "scale"),
    "--offset": (ValueScale, "offset"),
    "--beacon-seed": (StudyConfig, "beacon_seed"),
    "--beacon-draws": (StudyConfig, "beacon_draws"),
    "--baseline": (StudyConfig, "baseline"),
    **{"--" + name.replace("_", "-"): (AgentSettings, name) for name in AGENT},
}
"""The flags of ``demoshape reproduce`` that set a domain setting."""
ANALYZE = {
    "--beacon-seed": (AnalysisSettings, "beacon_seed"),
    **{"--" + name.replace("_", "-"): (AgentSettings, name) for name in AGENT},
}
"""``analyze``'s ``--radius`` is one item of ``AnalysisSettings.radii``: checked on its own."""
RUN_BODY = {
    "maze": (StudyConfig, "maze"),
    "conditions": (StudyConfig, "conditions"),
    "demos": (StudyConfig, "demos"),
    "radii": (StudyConfig, "radii"),
    "fig6_radius": (StudyConfig, "fig6_radius"),
    "fig7_demos": (StudyConfig, "fig7_demos"),
    "runs": (LearningSettings, "runs"),
    "episodes": (LearningSettings, "episodes"),
    "alpha": (LearningSettings, "alpha"),
    "gamma": (LearningSettings, "gamma"),
    "epsilon": (LearningSettings, "epsilon"),
    "scale": (ValueScale, "scale"),
    "offset": (ValueScale, "offset"),
    "seed": (LearningSettings, "seed"),
    "beacon_seed": (StudyConfig, "beacon_seed"),
    "beacon_draws": (StudyConfig, "beacon_draws"),
    "max_steps": (LearningSettings, "max_steps"),
    "baseline": (StudyConfig, "baseline"),
    **{name: (AgentSettings, name) for name in AGENT},
}
"""The fields of ``POST /api/runs`` that set a domain setting."""
DERIVED = {"demos", "radii", "fig6_radius", "fig7_demos"}
"""Run fields whose null default means "derived from the analysis" (docs/jobs.md)."""
ANALYSIS_BODY = {
    "radii": (AnalysisSettings, "radii"),
    "beacon_seed": (AnalysisSettings, "beacon_seed"),
    **{name: (AgentSettings, name) for name in AGENT},
}
RUN_FORM = {
    "runs": (LearningSettings, "runs"),
    "episodes": (LearningSettings, "episodes"),
    "alpha": (LearningSettings, "alpha"),
    "gamma": (LearningSettings, "gamma"),
    "epsilon": (LearningSettings, "epsilon"),
    "scale": (ValueScale, "scale"),
    "seed": (LearningSettings, "seed"),
    "beacon_draws": (StudyConfig, "beacon_draws"),
}
"""The number inputs of the dashboard's run form."""


def spec_of(where: tuple[type, str]) -> Spec:
    return specs(where[0])[where[1]]


@pytest.fixture(scope="module")
def openapi(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    return create_app(Settings(data_dir=tmp_path_factory.mktemp("openapi"))).openapi()


def _cases(bounds: Bounds, integer: bool) -> list[tuple[float, bool]]:
    """Values at and just beyond each bound, with whether they are allowed."""

    def past(b: float, up: bool) -> float:
        return b + (1 if up else -1) if integer else math.nextafter(b, math.inf if up else -math.inf)

    out: list[tuple[float, bool]] = []
    if bounds.ge is not None:
        out += [(bounds.ge, True), (past(bounds.ge, False), False)]
    if bounds.gt is not None:
        out += [(bounds.gt, False), (past(bounds.gt, True), True)]
    if bounds.le is not None:
        out += [(bounds.le, True), (past(bounds.le, True), False)]
    if bounds.lt is not None:
        out += [(bounds.lt, False), (past(bounds.lt, False), True)]
    return out


def _text(value: float, integer: bool) -> str:
    return str(int(value)) if integer else repr(float(value))


# --- the domain ----------------------------------------------------------------------------------------------


def test_every_setting_has_help_and_a_default_inside_all_its_bounds() -> None:
    for cls in CONFIGS:
        for spec in specs(cls).values():
            assert spec.help, f"{cls.__name__}.{spec.name} has no docstring"
            assert spec.problem(spec.default) is None, f"{cls.__name__}.{spec.name}: default out of bounds"
            for item in spec.default if spec.is_tuple else (spec.default,):
                if isinstance(item, int | float):
                    assert spec.server_bounds.violation(item) is None, f"{spec.name}: default over the server's limit"
    assert specs(StudyConfig)["radii"].default == specs(AnalysisSettings)["radii"].default
    assert specs(StudyConfig)["beacon_seed"] == specs(AnalysisSettings)["beacon_seed"]
    assert specs(StudyConfig)["conditions"].default == KINDS == tuple(k.name for k in CONDITION_KINDS)


def test_the_dataclasses_refuse_values_outside_their_bounds() -> None:
    for cls in CONFIGS:
        for spec in specs(cls).values():
            integer = spec.item_type is int
            for value, allowed in _cases(spec.bounds, integer):
                given = (int(value) if integer else value,) if spec.is_tuple else int(value) if integer else value
                kwargs: dict[str, Any] = {spec.name: given}
                if allowed:
                    cls(**kwargs)
                else:
                    with pytest.raises(ValueError, match=spec.name):
                        cls(**kwargs)
    with pytest.raises(ValueError, match="conditions"):
        StudyConfig(conditions=("none", "nope"))
    with pytest.raises(ValueError, match="radii"):
        StudyConfig(radii=())


# --- the CLI -------------------------------------------------------------------------------------------------


def _subparser(command: str) -> argparse.ArgumentParser:
    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    return sub.choices[command]


def _accepts(argv: list[str]) -> argparse.Namespace | None:
    try:
        return build_parser().parse_args(argv)
    except SystemExit:
        return None


def test_cli_flags_parse_to_the_domain_defaults_and_check_its_bounds(capsys: pytest.CaptureFixture[str]) -> None:
    base = ["reproduce", "--out", "o"]
    defaults = build_parser().parse_args(base)
    for flag, where in REPRODUCE.items():
        spec = spec_of(where)
        dest = flag[2:].replace("-", "_")
        assert getattr(defaults, dest) == spec.default, flag
        assert _subparser("reproduce")._option_string_actions[flag].dest == dest
        integer = spec.item_type is int
        for value, allowed in _cases(spec.bounds, integer):
            parsed = _accepts([*base, flag, _text(value, integer)])
            assert (parsed is not None) == allowed, f"{flag} {value}: {capsys.readouterr().err}"
        for value, allowed in _cases(spec.server, integer):
            if allowed is False and spec.bounds.violation(value) is None:  # the server's limit is not the CLI's
                assert _accepts([*base, flag, _text(value, integer)]) is not None, flag
    assert _accepts([*base, "--conditions", "none,nope"]) is None
    assert _accepts([*base, "--demos", "5,0"]) is None
    analyze = ["analyze", "--demos-file", "d", "--out", "o"]
    for flag, where in ANALYZE.items():
        assert getattr(build_parser().parse_args([*analyze, "--radius", "2"]), flag[2:].replace("-", "_")) == (
            spec_of(where).default
        )
    radius = specs(AnalysisSettings)["radii"].bounds
    for value, allowed in _cases(radius, False):
        assert (_accepts([*analyze, "--radius", repr(value)]) is not None) == allowed, value
    assert _accepts(analyze) is None  # --radius is required


def test_the_generated_flags_keep_the_command_light() -> None:
    """Flags come from demoshape.core.configs, which loads neither numba nor scipy: ``demoshape --help`` stays
    instant (the kernels and the statistics load when a command runs)."""
    code = "import sys, demoshape.cli; print(sorted(m for m in ('numba', 'scipy') if m in sys.modules))"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60, check=True)
    assert done.stdout.strip() == "[]"


# --- the API -------------------------------------------------------------------------------------------------


def _body_schema(openapi: dict[str, Any], path: str) -> dict[str, Any]:
    ref = openapi["paths"][path]["post"]["requestBody"]["content"]["application/json"]["schema"]["$ref"]
    return openapi["components"]["schemas"][ref.split("/")[-1]]["properties"]


def _branch(prop: dict[str, Any]) -> dict[str, Any]:
    """The non-null alternative of a nullable property."""
    return next((s for s in prop.get("anyOf", []) if s.get("type") != "null"), prop)


def _schema_bounds(schema: dict[str, Any]) -> Bounds:
    names = {"minimum": "ge", "exclusiveMinimum": "gt", "maximum": "le", "exclusiveMaximum": "lt"}
    return Bounds(**{names[k]: v for k, v in schema.items() if k in names})


def _expect_schema(name: str, prop: dict[str, Any], spec: Spec, nullable: bool) -> None:
    assert prop.get("default") == (None if nullable else list(spec.default) if spec.is_tuple else spec.default), name
    branch = _branch(prop)
    one = branch["items"] if spec.is_tuple else branch
    assert _schema_bounds(one) == spec.server_bounds, name
    if spec.is_tuple:
        assert branch.get("minItems") == spec.min_items and branch.get("maxItems") == spec.server_max_items, name
    if spec.choices:
        assert tuple(one["enum"]) == spec.choices, name


def test_the_request_schemas_show_the_domain_defaults_and_bounds(openapi: dict[str, Any]) -> None:
    runs, analyses = _body_schema(openapi, "/api/runs"), _body_schema(openapi, "/api/analyses")
    for name, where in RUN_BODY.items():
        _expect_schema(name, runs[name], spec_of(where), nullable=name in DERIVED)
    for name, where in ANALYSIS_BODY.items():
        _expect_schema(name, analyses[name], spec_of(where), nullable=False)
    kinds = runs["conditions"]["items"]
    assert kinds["x-enum-descriptions"] == [k.description for k in CONDITION_KINDS]
    assert runs["maze"]["default"] == specs(StudyConfig)["maze"].default


def test_the_request_models_enforce_the_bounds_they_show() -> None:
    for model, fields in ((RunIn, RUN_BODY), (AnalysisIn, ANALYSIS_BODY)):
        assert model.model_validate({}).model_dump(include=set(fields) - DERIVED) == {
            name: list(spec_of(w).default) if spec_of(w).is_tuple else spec_of(w).default
            for name, w in fields.items()
            if name not in DERIVED
        }
        for name, where in fields.items():
            spec = spec_of(where)
            integer = spec.item_type is int
            for value, allowed in _cases(spec.server_bounds, integer):
                given = int(value) if integer else value
                body = {name: [given] if spec.is_tuple else given}
                if allowed:
                    model.model_validate(body)
                else:
                    with pytest.raises(ValidationError):
                        model.model_validate(body)


# --- the dashboards ------------------------------------------------------------------------------------------

NODE_MAIN = """
import { readFileSync } from "node:fs";
const settings = await import(process.argv[1]);
const doc = JSON.parse(readFileSync(0, "utf8"));
const groups = Object.fromEntries(["/api/runs", "/api/analyses"].map((path) => {
  const form = settings.groupForm(doc, path, settings.AGENT_GROUP);
  return [path, { form, defaults: settings.groupValues(form, {}) }];
}));
console.log(JSON.stringify({ run: settings.runForm(doc), analysis: settings.analysisForm(doc), groups }));
"""


def _dashboard_forms(openapi: dict[str, Any]) -> dict[str, Any]:
    """What the dashboards' own settings.js makes of the app's schema."""
    node = shutil.which("node")
    if node is None:
        pytest.fail("Node.js is not installed: run scripts/test, which installs Debian's nodejs")
    script = (DASHBOARD / "settings.js").as_uri()
    done = subprocess.run(
        [node, "--input-type=module", "-e", NODE_MAIN, script],
        input=json.dumps(openapi),
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def _expect_input(name: str, attrs: dict[str, str], spec: Spec) -> None:
    assert float(attrs["value"]) == spec.default, name
    bounds = spec.server_bounds
    low, high = bounds.ge if bounds.ge is not None else bounds.gt, bounds.le if bounds.le is not None else bounds.lt
    assert (float(attrs["min"]) if "min" in attrs else None) == low, name
    assert (float(attrs["max"]) if "max" in attrs else None) == high, name
    assert attrs["step"] == ("1" if spec.item_type is int else "any"), name


def test_the_dashboard_forms_use_the_domain_defaults_and_bounds(openapi: dict[str, Any]) -> None:
    forms = _dashboard_forms(openapi)
    run, analysis = forms["run"], forms["analysis"]
    for name, where in RUN_FORM.items():
        _expect_input(name, run[name], spec_of(where))
    assert run["maze"] == specs(StudyConfig)["maze"].default
    conditions = specs(StudyConfig)["conditions"]
    assert [(c["value"], c["description"]) for c in run["conditions"]] == [
        (k.name, k.description) for k in CONDITION_KINDS
    ]
    assert [c["value"] for c in run["conditions"] if c["checked"]] == list(conditions.default)
    radii = specs(AnalysisSettings)["radii"]
    assert [float(r) for r in analysis["radii"].split(",")] == list(radii.default)
    assert analysis["radiiHint"] == f"comma separated, {radii.server_bounds.ge:g}-{radii.server_bounds.le:g}"
    _expect_input("beacon_seed", analysis["beacon_seed"], specs(AnalysisSettings)["beacon_seed"])
    assert analysis["min_length"] == {"step": "1", "min": "0", "max": "2147483647"}  # the filter's, from the schema
    for path, group in forms["groups"].items():  # the agent fieldset of both forms, built from the schema alone
        assert [f["name"] for f in group["form"]] == list(AGENT), path
        assert group["defaults"] == AgentSettings().to_dict(), path
        for f in group["form"]:
            spec = specs(AgentSettings)[f["name"]]
            if f["kind"] == "number":
                _expect_input(f["name"], f["attrs"], spec)
            elif f["kind"] == "choice":
                assert (tuple(f["options"]), f["value"]) == (spec.choices, spec.default), f["name"]


def test_no_dashboard_form_writes_a_setting_default_of_its_own() -> None:
    """Second line of defence (the behavioural check is above): the forms' scripts hold no such literal."""
    kinds = re.compile("|".join(f'"{re.escape(k)}"' for k in KINDS if k != "none"))
    for path in sorted(DASHBOARD.glob("*.js")):
        text = path.read_text()
        assert not kinds.search(text), f"{path.name} lists condition kinds itself"
        assert "0, 2, 5, 10" not in text, f"{path.name} writes the default radii"
    for path in (DASHBOARD / "runs.js", DASHBOARD / "analyses.js"):
        literal = re.search(r'(value|min|max): "-?[0-9][0-9.e]*"', path.read_text())
        assert literal is None, f"{path.name} writes a number into a form: {literal and literal.group(0)}"


# --- the docs ------------------------------------------------------------------------------------------------

DOC_ROWS = [
    (StudyConfig, "maze", "`--maze`", "`maze` (a shipped one)"),
    (StudyConfig, "conditions", "`--conditions`", "`conditions`"),
    (StudyConfig, "demos", "`--demos`", "`demos` (null: derived)"),
    (StudyConfig, "radii", "`--radii`", "`radii` (null: derived)"),
    (StudyConfig, "fig6_radius", "", "`fig6_radius` (null: derived)"),
    (StudyConfig, "fig7_demos", "", "`fig7_demos`"),
    (LearningSettings, "runs", "`--runs`", "`runs`"),
    (LearningSettings, "episodes", "`--episodes`", "`episodes`"),
    (LearningSettings, "alpha", "`--alpha`", "`alpha`"),
    (LearningSettings, "gamma", "`--gamma`", "`gamma`"),
    (LearningSettings, "epsilon", "`--epsilon`", "`epsilon`"),
    (LearningSettings, "max_steps", "", "`max_steps`"),
    (LearningSettings, "seed", "`--seed`", "`seed`"),
    (ValueScale, "scale", "`--scale`", "`scale`"),
    (ValueScale, "offset", "`--offset`", "`offset`"),
    (StudyConfig, "beacon_seed", "`--beacon-seed`", "`beacon_seed`"),
    (StudyConfig, "beacon_draws", "`--beacon-draws`", "`beacon_draws`"),
    (StudyConfig, "baseline", "`--baseline`", "`baseline`"),
    (AnalysisSettings, "radii", "`analyze --radius` (one)", "analyses: `radii`"),
    (AnalysisSettings, "beacon_seed", "`analyze --beacon-seed`", "analyses: `beacon_seed`"),
    *(
        (AgentSettings, name, f"`--{name.replace('_', '-')}` (reproduce, analyze)", f"`{name}` (runs, analyses)")
        for name in AGENT
    ),
]


def _shown(value: Any) -> str:
    if value == ():
        return "empty"
    if isinstance(value, tuple):
        return ", ".join(_shown(v) for v in value)
    if isinstance(value, float) and value.is_integer():
        value = int(value)
    if isinstance(value, int):
        return f"{value:,}".replace(",", " ")
    if value == "":
        return "empty"
    return f"{value:g}" if isinstance(value, float) else f"`{value}`"


def _limits(bounds: Bounds) -> str:
    return ", ".join(f"{SYMBOLS[k]} {_shown(v)}" for k, v in bounds.as_dict().items()) or "-"


def settings_table() -> list[str]:
    rows = [
        "| setting | flag | request field | default | bounds | server limit | meaning |",
        "|---|---|---|---|---|---|---|",
    ]
    for cls, name, flag, field in DOC_ROWS:
        s = specs(cls)[name]
        bounds = _limits(s.bounds) + (f", at least {s.min_items} item" if s.min_items else "")
        server = _limits(s.server) + (f", at most {s.server_max_items} items" if s.server_max_items else "")
        rows.append(
            f"| `{cls.__name__}.{name}` | {flag or '-'} | {field} | {_shown(s.default)} | "
            f"{bounds.removeprefix('-, ')} | {server.removeprefix('-, ')} | {s.help.replace('``', '`')} |"
        )
    return rows


def kinds_table() -> list[str]:
    return ["| kind | what learning starts with |", "|---|---|"] + [
        f"| `{k.name}` | {k.description} |" for k in CONDITION_KINDS
    ]


def test_the_docs_tables_are_the_domain_definitions() -> None:
    text = (ROOT / "docs" / "jobs.md").read_text().splitlines()
    for table in (settings_table(), kinds_table()):
        assert all(row in text for row in table), "docs/jobs.md drifted; its table should read:\n" + "\n".join(table)


# --- the agent space and L choices round-trip ----------------------------------------------------------------

CHOSEN = AgentSettings(
    distance_unit=12.5,
    source_beacons=(10.0, -20.0, 40.0, 0.0, 70.5, 30.0, 5.0, 90.0),
    count_target="log1p",
    l_model="nnls",
    ridge_penalty=0.25,
    cv_folds=3,
    cv_seed=8,
)
"""Every agent setting away from its default."""


def _agent_flags(agent: AgentSettings) -> list[str]:
    out: list[str] = []
    for name, value in agent.to_dict().items():
        text = ",".join(map(repr, value)) if isinstance(value, list) else str(value)
        out.append(f"--{name.replace('_', '-')}={text}")
    return out


def test_the_agent_choices_round_trip_through_the_cli_and_the_api() -> None:
    from demoshape.cli import setting_flags
    from demoshape.server.api.run_config import run_config

    for argv in (["reproduce", "--out", "o"], ["analyze", "--demos-file", "d", "--out", "o", "--radius", "2"]):
        args = build_parser().parse_args([*argv, *_agent_flags(CHOSEN)])
        assert AgentSettings(**setting_flags.values(args, AgentSettings)) == CHOSEN, argv[0]
        assert AgentSettings(**setting_flags.values(build_parser().parse_args(argv), AgentSettings)) == AgentSettings()
    body = RunIn.model_validate(CHOSEN.to_dict())
    config, _ = run_config(body, None)  # type: ignore[arg-type]  # no analysis_id: the database is not read
    assert config.agent == CHOSEN
    assert StudyConfig.from_dict(config.to_dict()).agent == CHOSEN
    assert run_config(RunIn.model_validate({}), None)[0].agent == AgentSettings()  # type: ignore[arg-type]
    analysis = AnalysisIn.model_validate(CHOSEN.to_dict())
    assert AgentSettings.from_dict({n: getattr(analysis, n) for n in specs(AgentSettings)}) == CHOSEN
    with pytest.raises(ValidationError):
        RunIn.model_validate({"l_model": "lasso"})
    with pytest.raises(ValidationError):
        AnalysisIn.model_validate({"source_beacons": [0.0] * 9})
