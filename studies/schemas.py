"""Every configuration format affectlab reads, by name, with its JSON Schema and a
Markdown reference generated from the models (``docs/configuration.md``)."""
from __future__ import annotations

import json
from importlib import import_module

#: the formats that are no study type's: name -> (module, model, what the file is); the
#: session's study definition comes first, the study types' formats after it
#: (:func:`schemas`), then the others
STUDY = {"study": ("studies.config", "Study", "a session's study definition (the runner reads it)")}
FORMATS = {
    "stimulus-set": ("stimuli.stimulus_set", "StimulusSetSpec", "a stimulus set for 'affectlab stimuli render'"),
    "display": ("studies.config", "Display", "the session window (a study's 'display' key)"),
    "monitor": ("studies.config", "Monitor", "the monitor profile (a display's 'monitor' key)"),
    "trial-design": ("studies.session.design", "TrialDesign",
                     "the trial design: fixation, interval, minimum viewing time, deadline (a study's or a "
                     "block's 'design' key)"),
    "consent-values": ("consent.forms", "ConsentValues", "a consent form's placeholder values"),
    "autopilot-plan": ("studies.autopilot", "AutopilotPlan", "what the autopilot answers in a session"),
    "feature-set": ("motion_core.style.rbf", "FeatureSetFile", "a style feature set (RBFs per DOF, chapter 7)"),
    "joint-map": ("motion_core.families", "JointMapFile", "a skeleton's joint map (semantic joints to names)"),
    "published-values": ("studies.reproduce.published", "Published",
                         "the thesis's published numbers, figures and errata ('affectlab reproduce')"),
}


def formats_of(kind) -> dict:
    """The configuration formats of a study type: schema name -> what the file is (its
    ``schemas``, or its study YAML under its name when it lists none).

    Parameters
    ----------
    kind : studies.study_types.StudyType
        A study type, registered or about to be.
    """
    return dict(kind.schemas) or {kind.name: kind.help}


def schemas() -> dict:
    """Every configuration format by name -> what the file is: the session's study
    definition, each registered study type's (in the registry's order), then the others.
    No model is imported."""
    from studies.study_types import get, names

    out = {name: what for name, (_, _, what) in STUDY.items()}
    for kind in map(get, names()):
        out.update(formats_of(kind))
    return out | {name: what for name, (_, _, what) in FORMATS.items()}


def model(name: str):
    """The model class of a schema name: a study type's (from its
    :meth:`~studies.study_types.StudyType.schema_model`) or one of :data:`FORMATS`.

    Parameters
    ----------
    name : str
        A key of :func:`schemas` (``"study"``, ``"additivity"``, ...).

    Raises
    ------
    ParameterError
        If ``name`` is not one, listing them.
    """
    from motion_core._checks import check_option
    from studies.study_types import get, names

    check_option("schema", name, schemas())
    fixed = STUDY | FORMATS
    if name in fixed:
        module, cls, _ = fixed[name]
        return getattr(import_module(module), cls)
    kind = next(get(n) for n in names() if name in formats_of(get(n)))
    return kind.schema_model(name)


def json_schema(name: str) -> str:
    """The JSON Schema of one format, as indented JSON.

    Parameters
    ----------
    name : str
        A key of :func:`schemas`.
    """
    return json.dumps(model(name).model_json_schema(), indent=2)


def _type(prop, defs: dict) -> str:
    if not isinstance(prop, dict):
        return "any"
    if "$ref" in prop:
        return prop["$ref"].split("/")[-1]
    if "enum" in prop:
        return " | ".join(json.dumps(v) for v in prop["enum"])
    if "const" in prop:
        return json.dumps(prop["const"])
    for key in ("anyOf", "oneOf"):
        if key in prop:
            return " or ".join(_type(p, defs) for p in prop[key])
    kind = prop.get("type", "any")
    if kind == "array":
        if "prefixItems" in prop:
            return "[" + ", ".join(_type(p, defs) for p in prop["prefixItems"]) + "]"
        return f"list of {_type(prop.get('items', {}), defs)}"
    if kind == "object" and isinstance(prop.get("additionalProperties"), dict):
        return f"mapping of names to {_type(prop['additionalProperties'], defs)}"
    limits = [f"{sym} {prop[k]}" for k, sym in (("minimum", "≥"), ("exclusiveMinimum", ">"), ("maximum", "≤"),
                                                 ("exclusiveMaximum", "<")) if k in prop]
    return kind + (f" ({', '.join(limits)})" if limits else "")


def _table(title: str, schema: dict, defs: dict) -> list[str]:
    lines = [f"### {title}", ""]
    if schema.get("description"):
        lines += [" ".join(schema["description"].split()), ""]
    lines += ["| key | type | default |", "|---|---|---|"]
    required = set(schema.get("required", ()))
    for key, prop in schema.get("properties", {}).items():
        default = "required" if key in required else f"`{json.dumps(prop.get('default'))}`"
        lines.append(f"| `{key}` | {_type(prop, defs).replace('|', '&#124;')} | {default} |")
    return lines + [""]


def reference_markdown() -> str:
    """The configuration reference: one section per format, one table per model."""
    out = ["# Configuration reference", "",
           "Generated from the schemas by `affectlab schema --markdown` (do not edit by hand). Every",
           "file is validated against its schema before anything runs: unknown keys, wrong types and",
           "out-of-range values are refused with the file, line and key path. Relative paths are read",
           "from the YAML file's folder. `affectlab schema NAME` prints the JSON Schema of a format.", ""]
    for name, what in schemas().items():
        schema = model(name).model_json_schema()
        defs = schema.get("$defs", {})
        out += [f"## `{name}`: {what}", ""]
        out += _table(schema.get("title", name), schema, defs)
        for def_name, sub in defs.items():
            if sub.get("properties"):
                out += _table(def_name, sub, defs)
    return "\n".join(out).rstrip() + "\n"
