"""The readers: one run directory, a sweep directory, fits.json, integrators.json."""
import json
import os
import tomllib
from dataclasses import dataclass, field

import pandas as pd

from . import units


def _json(path):
    with open(path) as f:
        return json.load(f)


@dataclass
class Run:
    """One finished run directory (an explicit scene, a bed or an impact)."""
    dir: str
    kind: str                     # "explicit", "bed" or "impact" (summary.json's kind)
    summary: dict
    provenance: dict
    scene: dict                   # the resolved scene (run.json), parsed; {} where there is no run.json
    series: pd.DataFrame          # series.csv or trajectory.csv, SI; .attrs["units"]
    files: list = field(default_factory=list)  # every file of the directory


def _series(path):
    """The CSV file at `path` with its columns' units from its CSVW metadata,
    PATH-metadata.json (docs/outputs.md, "CSV files"); a file written before
    impactdem wrote that metadata has no units ({})."""
    df = pd.read_csv(path)
    meta_path = path + "-metadata.json"
    columns = _json(meta_path)["tableSchema"]["columns"] if os.path.exists(meta_path) else []
    df.attrs["units"] = {c["name"]: c["schema:unitText"] for c in columns}
    return df


def read_run(directory):
    """The run in `directory`: summary.json, provenance.json, run.json's scene and
    the time series (impact and bed: series.csv; explicit: trajectory.csv).
    Raises FileNotFoundError when the directory holds no finished run."""
    summary_path = os.path.join(directory, "summary.json")
    if not os.path.exists(summary_path):
        raise FileNotFoundError(f"{directory}: no summary.json (not a finished run)")
    summary = _json(summary_path)
    kind = summary.get("kind") or ("impact" if "projectile" in summary else "explicit")
    prov_path = os.path.join(directory, "provenance.json")
    provenance = _json(prov_path) if os.path.exists(prov_path) else {}
    record_path = os.path.join(directory, "run.json")
    scene = tomllib.loads(_json(record_path)["scene_resolved"]) if os.path.exists(record_path) else {}
    if kind == "explicit":
        series = _series(os.path.join(directory, "trajectory.csv"))
    else:
        series = _series(os.path.join(directory, "series.csv"))
    return Run(directory, kind, summary, provenance, scene, series, sorted(os.listdir(directory)))


def _case_row(run_dir, name, cases):
    s = _json(os.path.join(run_dir, "summary.json"))
    if s.get("status") != "completed" or "projectile" not in s:
        return None
    record = os.path.join(run_dir, "run.json")
    scene = tomllib.loads(_json(record)["scene_resolved"]) if os.path.exists(record) else {}
    case = cases.get(name, {})
    p = s["projectile"]
    return {
        "id": name,
        "bed_id": case.get("bed"),
        "seed": s.get("bed_seed"),
        "grain_density": s.get("grain_density"),
        "projectile_density": p.get("density"),
        "projectile_mass": p.get("mass"),
        "projectile_diameter": p.get("diameter"),
        "speed": p.get("speed"),
        "dt": s.get("dt"),
        "contact_model": scene.get("contact", {}).get("model", "paper"),
        "tangential_update": scene.get("integrator", {}).get("tangential_update", "half_step"),
        "final_depth": s.get("final_depth"),
        "max_depth": s.get("max_depth"),
        "time_to_rest": s.get("time_to_rest"),
        "at_rest": s.get("at_rest"),
        "rest_rule": s.get("rest_rule"),
        "surface_height": s.get("surface_height"),
        "steps": s.get("steps"),
        "wall_seconds": s.get("wall_seconds"),
    }


def read_sweep(directory):
    """One row per finished impact case of a sweep (or reproduce) directory:
    its parameters (from the sweep's sweep-<file>.json where present, and the
    run's summary and resolved scene) and its results, sorted by id."""
    runs = os.path.join(directory, "runs")
    if not os.path.isdir(runs):
        raise FileNotFoundError(f"{directory}: no runs/ directory (not a sweep directory)")
    cases = {}
    for name in sorted(os.listdir(directory)):
        if name.startswith("sweep-") and name.endswith(".json"):
            for c in _json(os.path.join(directory, name)).get("cases", []):
                cases[c["id"]] = c
    rows = []
    for name in sorted(os.listdir(runs)):
        d = os.path.join(runs, name)
        if os.path.isdir(d) and os.path.exists(os.path.join(d, "summary.json")):
            row = _case_row(d, name, cases)
            if row:
                rows.append(row)
    df = pd.DataFrame(rows)
    df.attrs["units"] = {c: units.SWEEP.get(c, "") for c in df.columns}
    return df


def read_fits(path):
    """fits.json of `impactdem fit` / `reproduce` as a dict (docs/impact.md, "Fits and report");
    a directory is read as DIR/fits.json."""
    return _json(os.path.join(path, "fits.json") if os.path.isdir(path) else path)


def read_integrators(path):
    """integrators.json of `impactdem integrators` as a DataFrame, one row per
    (case, scheme, Δt or rtol) with an error column per observable; the
    schemes' summaries in df.attrs["schemes"]. A directory is read as
    DIR/integrators.json."""
    data = _json(os.path.join(path, "integrators.json") if os.path.isdir(path) else path)
    rows = []
    for r in data["runs"]:
        row = {k: v for k, v in r.items() if k != "errors"}
        for key, err in (r.get("errors") or {}).items():
            row["error_" + key] = err
        rows.append(row)
    df = pd.DataFrame(rows)
    df.attrs["schemes"] = data.get("schemes", [])
    df.attrs["units"] = {"dt": "s", "wall_seconds": "s"}
    return df
