# SPDX-License-Identifier: GPL-3.0-or-later
"""Reads HairFlow's exports back with other people's readers and checks they agree.

    check_exports.py MODE FOLDER

FOLDER holds what `hairflow generate` wrote: e.vtp e.obj e_segments.obj (--obj-segments)
e.hair e.usda e.vti and the report e.json. The reference counts are those of e.hair (parsed
here) and, when the report carries them, the report's "exported" counts. MODE is

    obj   the two OBJ files (plain Python)
    usda  e.usda with usd-core (pxr): counts, `s` primvar, extent, UsdValidation errors
    vtk   e.vtp and e.vti with VTK's XML readers (python3-vtk9)

Exit status 0 when every check passes, 1 on the first failure, 77 (ctest's SKIP_RETURN_CODE)
when the mode's library cannot be imported. usd-core comes from PyPI in a venv that also sees
Debian's python3-vtk9:
    /usr/bin/python3 -m venv --system-site-packages build/venv-usd
    build/venv-usd/bin/pip install usd-core
"""

import json
import os
import struct
import sys

SKIP = 77
WIDTH = 0.0001  # metres, the constant width every .usda curve has
FLOAT_TOLERANCE = 1e-6  # points are single precision, in metres


class CheckFailed(Exception):
    pass


def check(condition, message):
    if not condition:
        raise CheckFailed(message)


def hair_counts(path):
    """Cem Yuksel's .hair layout: 'HAIR', hair count, point count, flags, ... then arrays."""
    with open(path, "rb") as stream:
        data = stream.read()
    check(data[:4] == b"HAIR", f"{path}: no HAIR signature")
    strands, points, flags = struct.unpack_from("<III", data, 4)
    check(flags & 1, f"{path}: no segments array")
    segments = struct.unpack_from(f"<{strands}H", data, 128)
    check(min(segments, default=1) >= 1, f"{path}: a strand with 0 segments")
    check(sum(s + 1 for s in segments) == points, f"{path}: segments do not add up to the points")
    info = data[40:128].split(b"\0", 1)[0].decode()
    check("metres" in info and "+Y up" in info, f"{path}: info string '{info}' lacks units/axes")
    return strands, points


def reference(folder):
    expected = hair_counts(os.path.join(folder, "e.hair"))
    with open(os.path.join(folder, "e.json")) as stream:
        report = json.load(stream)
    exported = report.get("exported")
    if exported is not None:
        check((exported["strands"], exported["points"]) == expected,
              f"report exported {exported} but e.hair has {expected}")
    else:
        print("note: the report has no 'exported' counts yet; comparing with e.hair only")
    return expected


def check_obj(folder, expected):
    for name, segments in (("e.obj", False), ("e_segments.obj", True)):
        vertices = 0
        strands = 0
        indices = 0
        previous_end = None
        with open(os.path.join(folder, name)) as stream:
            for line in stream:
                if line.startswith("v "):
                    vertices += 1
                elif line.startswith("l "):
                    record = [int(field) for field in line.split()[1:]]
                    check(len(record) >= 2, f"{name}: a line record with one index: {line!r}")
                    if segments:
                        check(len(record) == 2, f"{name}: not a 2-index record: {line!r}")
                        if record[0] != previous_end:
                            strands += 1
                            indices += 1
                        indices += 1
                        previous_end = record[1]
                    else:
                        strands += 1
                        indices += len(record)
        check(indices == vertices, f"{name}: {indices} line indices for {vertices} vertices")
        check((strands, vertices) == expected, f"{name}: {(strands, vertices)} != {expected}")
        print(f"{name}: {strands} strands, {vertices} vertices")


def check_usda(folder, expected):
    try:
        import numpy
        from pxr import Usd, UsdGeom
    except ImportError as error:
        print(f"SKIP: usd-core (pxr) and numpy are needed and cannot be imported ({error}); "
              "see this script's docstring")
        return SKIP
    path = os.path.join(folder, "e.usda")
    stage = Usd.Stage.Open(path)
    check(stage is not None, f"{path}: usd-core cannot open it")
    check(UsdGeom.GetStageUpAxis(stage) == UsdGeom.Tokens.y, "upAxis is not Y")
    check(UsdGeom.GetStageMetersPerUnit(stage) == 1.0, "metersPerUnit is not 1")
    curves = UsdGeom.BasisCurves(stage.GetDefaultPrim())
    check(curves, "the default prim is not a BasisCurves")
    counts = list(curves.GetCurveVertexCountsAttr().Get())
    points = curves.GetPointsAttr().Get()
    check((len(counts), sum(counts)) == expected, f"usda curves {(len(counts), sum(counts))} != {expected}")
    check(len(points) == sum(counts), f"usda has {len(points)} points for {sum(counts)} vertices")
    check(min(counts, default=2) >= 2, "a linear curve with fewer than two vertices")

    s = UsdGeom.PrimvarsAPI(curves.GetPrim()).GetPrimvar("s")
    check(s and s.GetInterpolation() == UsdGeom.Tokens.vertex, "no vertex primvar s")
    values = numpy.asarray(s.Get())
    check(len(values) == len(points), f"primvar s has {len(values)} values for {len(points)} points")
    ends = numpy.cumsum(counts)
    check(len(counts) == 0 or (numpy.all(values[ends - numpy.asarray(counts)] == 0.0) and
                               numpy.all(values[ends - 1] == 1.0)), "s does not run from 0 to 1")
    for name in ("wisp", "master", "stop"):
        primvar = UsdGeom.PrimvarsAPI(curves.GetPrim()).GetPrimvar(name)
        check(primvar.GetInterpolation() == UsdGeom.Tokens.uniform, f"primvar {name} not uniform")
        check(len(primvar.Get()) == len(counts), f"primvar {name} is not one per curve")

    widths = curves.GetWidthsAttr().Get()
    check(len(widths) == 1 and abs(widths[0] - WIDTH) < 1e-9, f"widths {list(widths)}")
    lo, hi = (numpy.asarray(corner, dtype=float) for corner in curves.GetExtentAttr().Get())
    xyz = numpy.asarray(points, dtype=float).reshape(-1, 3)
    half = WIDTH / 2
    check(numpy.all(xyz - half >= lo - FLOAT_TOLERANCE) and numpy.all(xyz + half <= hi + FLOAT_TOLERANCE),
          f"a point with its half width is outside the extent {lo}, {hi}")
    # The authored extent is what usd-core computes from points and widths.
    computed = UsdGeom.Boundable.ComputeExtentFromPlugins(curves, Usd.TimeCode.Default())
    if computed:
        check(numpy.allclose(numpy.asarray(computed, dtype=float), numpy.stack([lo, hi]),
                             atol=FLOAT_TOLERANCE),
              f"extent {lo}, {hi} differs from usd-core's {computed[0]}, {computed[1]}")

    errors = validation_errors(stage, path)
    check(not errors, "usd validation: " + "; ".join(errors))
    print(f"e.usda: {len(counts)} curves, {len(points)} points, extent {lo} .. {hi}, "
          f"0 validation errors")
    return 0


def validation_errors(stage, path):
    """UsdValidation (usd-core 24.11 and later), else the older UsdUtils.ComplianceChecker."""
    try:
        from pxr import UsdValidation
    except ImportError:
        UsdValidation = None
    if UsdValidation is not None:
        validators = UsdValidation.ValidationRegistry().GetOrLoadAllValidators()
        found = UsdValidation.ValidationContext(validators).Validate(stage)
        return [f"{e.GetName()}: {e.GetMessage()}" for e in found
                if e.GetType() == UsdValidation.ValidationErrorType.Error]
    from pxr import UsdUtils
    if not hasattr(UsdUtils, "ComplianceChecker"):
        print("note: this usd-core has neither UsdValidation nor ComplianceChecker")
        return []
    checker = UsdUtils.ComplianceChecker()
    checker.CheckCompliance(path)
    return list(checker.GetErrors()) + list(checker.GetFailedChecks())


def field_strings(data):
    field = data.GetFieldData()
    strings = {}
    for i in range(field.GetNumberOfArrays()):
        array = field.GetAbstractArray(i)
        if array.GetNumberOfValues() == 1 and array.GetDataTypeAsString() == "string":
            strings[array.GetName()] = array.GetValue(0)
    return strings


def check_vtk(folder, expected):
    try:
        from vtkmodules.vtkCommonCore import vtkCommand
        from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLPolyDataReader
    except ImportError as error:
        print(f"SKIP: VTK's Python modules cannot be imported ({error}); "
              "install python3-vtk9 and run with /usr/bin/python3 or the venv")
        return SKIP

    def read(reader_type, name):
        errors = []
        reader = reader_type()
        reader.AddObserver(vtkCommand.ErrorEvent, lambda *args: errors.append(str(args)))
        reader.SetFileName(os.path.join(folder, name))
        reader.Update()
        check(not errors, f"{name}: VTK reported {errors}")
        return reader.GetOutput()

    poly = read(vtkXMLPolyDataReader, "e.vtp")
    got = (poly.GetNumberOfLines(), poly.GetNumberOfPoints())
    check(got == expected, f"e.vtp: {got} != {expected}")
    strings = field_strings(poly)
    check(strings.get("units") == "metres", f"e.vtp field data units: {strings}")
    check(strings.get("axes") == "right-handed, +Y up", f"e.vtp field data axes: {strings}")
    s = poly.GetPointData().GetArray("s")
    lines = poly.GetLines()
    offsets = lines.GetOffsetsArray()
    connectivity = lines.GetConnectivityArray()
    for cell in range(poly.GetNumberOfLines()):
        start, end = int(offsets.GetValue(cell)), int(offsets.GetValue(cell + 1))
        check(end - start >= 2, f"e.vtp: line {cell} has {end - start} points")
        check(s.GetValue(int(connectivity.GetValue(start))) == 0.0 and
              s.GetValue(int(connectivity.GetValue(end - 1))) == 1.0,
              f"e.vtp: s of line {cell} does not run from 0 to 1")
    for name in ("wisp", "master", "stop"):
        check(poly.GetCellData().GetArray(name).GetNumberOfTuples() == got[0], f"e.vtp {name}")

    image = read(vtkXMLImageDataReader, "e.vti")
    strings = field_strings(image)
    check(strings.get("units") == "metres", f"e.vti field data units: {strings}")
    check("-2 inside the head" in strings.get("hops_legend", ""), f"e.vti hops legend: {strings}")
    check("-1" in strings.get("curve_legend", ""), f"e.vti curve legend: {strings}")
    hops = image.GetPointData().GetArray("hops").GetRange()
    curve = image.GetPointData().GetArray("curve").GetRange()
    check(hops[0] >= -2 and curve[0] >= -1, f"e.vti sentinels out of range: hops {hops}, curve {curve}")
    check(image.GetPointData().GetArray("vectors").GetNumberOfComponents() == 3, "e.vti vectors")
    print(f"e.vtp: {got[0]} lines, {got[1]} points; e.vti: dims {image.GetDimensions()}, "
          f"hops {hops}, curve {curve}")
    return 0


def main(argv):
    if len(argv) != 3 or argv[1] not in ("obj", "usda", "vtk"):
        print(__doc__)
        return 2
    mode, folder = argv[1], argv[2]
    try:
        expected = reference(folder)
        print(f"e.hair: {expected[0]} strands, {expected[1]} points")
        if mode == "obj":
            check_obj(folder, expected)
            return 0
        return check_usda(folder, expected) if mode == "usda" else check_vtk(folder, expected)
    except CheckFailed as failure:
        print(f"FAIL: {failure}")
        return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
