#!/usr/bin/python3
"""Open every .vtp and .pvd of an impactdem run with VTK's own XML readers
(Debian python3-vtk9) and check what a ParaView user would see: the point
count, the point arrays and their components — exactly those of the table in
docs/visualisation.md, "Point arrays" — the TIME field, the .pvd's
time values against the files' own TIME and against step x dt. (.pvd is
ParaView's collection format, which VTK 9.1 has no reader class for: it is
read with VTK's own XML parser, vtkXMLDataParser, as ParaView's reader does.)

usage: check_vtk.py RUN_DIR GRAINS DT     exit 0 ok, 1 mismatch, 77 no VTK
"""
import glob
import os
import re
import sys

try:
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    from vtkmodules.vtkIOXMLParser import vtkXMLDataParser
    from vtkmodules.util.numpy_support import vtk_to_numpy
except ImportError as e:  # the CTest test is marked skipped (SKIP_RETURN_CODE 77)
    print(f"SKIP: VTK's Python module is not installed ({e}); scripts/setup-deps.sh installs python3-vtk9")
    sys.exit(77)

run_dir, grains, dt = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
failures = []


def documented_arrays():
    """The table of docs/visualisation.md, "Point arrays": {name: components}."""
    doc = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "docs", "visualisation.md")
    with open(doc) as f:
        text = f.read()
    section = text.split("## Point arrays", 1)[1].split("\n## ", 1)[0]
    rows = re.findall(r"^\| `(\w+)` \| (\d+) \|", section, flags=re.M)
    if not rows:
        sys.exit(f"{doc}: no table of point arrays")
    return {name: int(comps) for name, comps in rows}


ARRAYS = documented_arrays()


def check(ok, what):
    if not ok:
        failures.append(what)


def read_vtp(path):
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    check(r.GetErrorCode() == 0, f"{path}: reader error {r.GetErrorCode()}")
    return r.GetOutput()


def check_vtp(path, points):
    pd = read_vtp(path)
    check(pd.GetNumberOfPoints() == points, f"{path}: {pd.GetNumberOfPoints()} points, expected {points}")
    check(pd.GetNumberOfVerts() == points, f"{path}: {pd.GetNumberOfVerts()} vertices, expected {points}")
    names = {pd.GetPointData().GetArrayName(k) for k in range(pd.GetPointData().GetNumberOfArrays())}
    check(names == set(ARRAYS), f"{path}: point arrays {sorted(names)}, docs/visualisation.md lists {sorted(ARRAYS)}")
    for name, comps in ARRAYS.items():
        a = pd.GetPointData().GetArray(name)
        check(a is not None, f"{path}: no point array '{name}'")
        if a is not None:
            check(a.GetNumberOfComponents() == comps and a.GetNumberOfTuples() == points,
                  f"{path}: '{name}' has {a.GetNumberOfTuples()} x {a.GetNumberOfComponents()}")
    ids = vtk_to_numpy(pd.GetPointData().GetArray("id"))
    check(sorted(ids.tolist()) == list(range(points)), f"{path}: ids are not 0..{points - 1}")
    radius = vtk_to_numpy(pd.GetPointData().GetArray("radius"))
    check(bool((radius >= 0).all()), f"{path}: a negative radius")  # 0 only at the start of growth
    t = pd.GetFieldData().GetArray("TIME")
    check(t is not None and t.GetNumberOfTuples() == 1, f"{path}: no TIME field")
    return t.GetValue(0) if t is not None else None


def check_pvd(pvd, points):
    p = vtkXMLDataParser()
    p.SetFileName(pvd)
    check(p.Parse() == 1, f"{pvd}: VTK's XML parser refused it")
    root = p.GetRootElement()
    check(root is not None and root.GetName() == "VTKFile" and root.GetAttribute("type") == "Collection",
          f"{pvd}: not a VTKFile of type Collection")
    coll = root.GetNestedElement(0) if root is not None and root.GetNumberOfNestedElements() else None
    check(coll is not None and coll.GetName() == "Collection", f"{pvd}: no Collection element")
    sets = [coll.GetNestedElement(k) for k in range(coll.GetNumberOfNestedElements())] if coll else []
    times = [float(e.GetAttribute("timestep")) for e in sets]
    files = [e.GetAttribute("file") for e in sets]
    check(len(files) > 0, f"{pvd}: an empty collection")
    check(times == sorted(times), f"{pvd}: times not increasing: {times}")
    base = os.path.dirname(pvd)
    for t, f in zip(times, files):
        path = os.path.join(base, f)
        check(os.path.exists(path), f"{pvd}: lists {f}, which does not exist")
        if not os.path.exists(path):
            continue
        file_time = check_vtp(path, points)
        check(file_time is not None and abs(file_time - t) <= 1e-12 * max(1.0, abs(t)),
              f"{pvd}: {f} has TIME {file_time}, the collection says {t}")
        step = int(re.search(r"_(\d+)\.vtp$", f).group(1))
        check(abs(t - step * dt) <= 1e-9 * max(step * dt, dt), f"{pvd}: {f} at t = {t}, expected step x dt = {step * dt}")
    return len(files)


seen = 0
pvds = sorted(glob.glob(os.path.join(run_dir, "**", "*.pvd"), recursive=True))
check(len(pvds) > 0, f"{run_dir}: no .pvd file")
listed = set()
for pvd in pvds:
    points = 1 if os.path.basename(pvd).startswith("projectile") else grains
    seen += check_pvd(pvd, points)
# every .vtp on disk belongs to a collection
vtps = glob.glob(os.path.join(run_dir, "**", "*.vtp"), recursive=True)
check(len(vtps) == seen, f"{len(vtps)} .vtp files on disk, {seen} listed in the .pvd files")
if failures:
    print("\n".join(failures))
    sys.exit(1)
print(f"ok: {len(pvds)} .pvd and {seen} .vtp files read by VTK {__import__('vtkmodules').__version__}")
