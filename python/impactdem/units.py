"""The units (SI) of the columns of read_sweep's DataFrame, which gathers
fields of several files. The files name their own: a JSON file its "units"
field, a CSV file its columns' "schema:unitText" in FILE.csv-metadata.json
(docs/outputs.md)."""

# the columns of read_sweep's DataFrame
SWEEP = {
    "grain_density": "kg/m^3", "projectile_density": "kg/m^3", "projectile_mass": "kg", "projectile_diameter": "m",
    "speed": "m/s", "dt": "s", "final_depth": "m", "max_depth": "m", "time_to_rest": "s", "surface_height": "m",
    "wall_seconds": "s", "steps": "",
}
