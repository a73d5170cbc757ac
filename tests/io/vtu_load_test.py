"""The DEM snapshots load in VTK itself (issue 7): every particles_NNNN.vtu of a run read by
vtkXMLUnstructuredGridReader, with one point per granule, the documented arrays, finite values,
and radii equal (to the 10 digits written) to the run's filled_bed.csv. Exit 77 (skipped) when
VTK's Python module is absent (Debian: python3-vtk9)."""
import csv
import math
import os
import subprocess
import sys
import tempfile


def values(array):
    return [array.GetComponent(i, c) for i in range(array.GetNumberOfTuples()) for c in range(array.GetNumberOfComponents())]


try:
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
except ImportError:
    print("VTK's Python module is not installed (apt-get install python3-vtk9): skipped")
    sys.exit(77)

granpress = sys.argv[1]
expected = {"radius_m": 1, "velocity_m_per_s": 3, "coordination_number": 1, "max_overlap_ratio": 1, "stress_Pa": 9}
with tempfile.TemporaryDirectory() as run:
    subprocess.run([granpress, "dem", "--material", "models/materials/mcc-granules.toml", "--scenario",
                    "tests/data/die-tiny.toml", "--threads", "1", "--out-dir", run], check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(run, "filled_bed.csv")) as f:
        radii = sorted(float(row["radius_m"]) for row in csv.DictReader(f))
    files = sorted(name for name in os.listdir(run) if name.startswith("particles_") and name.endswith(".vtu"))
    assert files, "no VTU snapshots written"
    for name in files:
        reader = vtkXMLUnstructuredGridReader()
        reader.SetFileName(os.path.join(run, name))
        reader.Update()
        grid = reader.GetOutput()
        assert grid.GetNumberOfPoints() == len(radii), f"{name}: {grid.GetNumberOfPoints()} points, {len(radii)} granules"
        assert grid.GetNumberOfCells() == len(radii), f"{name}: one vertex cell per granule"
        data = grid.GetPointData()
        for array, components in expected.items():
            a = data.GetArray(array)
            assert a is not None, f"{name}: no array {array}"
            assert a.GetNumberOfComponents() == components, f"{name}: {array} has {a.GetNumberOfComponents()} components"
            assert all(math.isfinite(v) for v in values(a)), f"{name}: {array} has a value that is not finite"
        vtk_radii = sorted(values(data.GetArray("radius_m")))
        worst = max(abs(a - b) / b for a, b in zip(vtk_radii, radii))
        assert worst < 1e-9, f"{name}: radii differ from filled_bed.csv by {worst:.3g} (relative)"
        density = grid.GetFieldData().GetArray("relative_density").GetValue(0)
        assert 0.3 < density < 1.2, f"{name}: relative density {density}"
    print(f"{len(files)} VTU snapshots of {len(radii)} granules load in VTK")
