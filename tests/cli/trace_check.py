# SPDX-License-Identifier: GPL-3.0-or-later
"""`hairflow trace` (issue 11 §2), as a user runs it.

    trace_check.py HAIRFLOW STYLES_DIR WORK_DIR CASE

CASE is one of: steps, exports, errors. Each runs the command line in a fresh WORK_DIR/CASE
folder and exits 0 when every check passes, 1 otherwise.
"""

import base64
import json
import os
import re
import shutil
import struct
import sys

from outputs_check import CheckFailed, check, run  # the same folder

WEIGHT_SUM_TOL = 1e-12
VECTOR_TOL = 1e-12
STOP_NAMES = {"weak_field", "max_nodes", "left_grid", "collision"}


def trace(hairflow, doc, wisp, out, *extra):
    result = run([hairflow, "trace", doc, "--wisp", str(wisp), "--out", out, "--no-cache", *extra])
    check(result.returncode == 0, f"trace --wisp {wisp}: status {result.returncode}, stderr {result.stderr!r}")
    with open(out) as stream:
        return json.load(stream), result


def float32(x):
    return struct.unpack("<f", struct.pack("<f", x))[0]


def check_steps(data):
    """The file's own promises: weights >= 0 summing to 1, v their weighted sum of the node
    vectors, magnitude |v|, every step but the last at least s, a weak_field stop below s."""
    steps = data["steps"]
    check(len(steps) == data["nodes"] >= 1, f"{len(steps)} steps for {data['nodes']} nodes")
    check(data["stop"] in STOP_NAMES, f"stop {data['stop']!r}")
    for k, step in enumerate(steps):
        weights = step["weights"]
        check(1 <= len(weights) <= 8, f"step {k}: {len(weights)} weights")
        check(all(w >= 0 for _, w in weights), f"step {k}: a negative weight")
        check(abs(sum(w for _, w in weights) - 1) < WEIGHT_SUM_TOL, f"step {k}: weights sum to {sum(w for _, w in weights)}")
        v = [sum(w * nv[a] for (_, w), nv in zip(weights, step["node_vectors"])) for a in range(3)]
        check(max(abs(v[a] - step["v"][a]) for a in range(3)) < VECTOR_TOL, f"step {k}: v {step['v']} vs weighted {v}")
        check(abs(sum(c * c for c in step["v"]) ** 0.5 - step["magnitude"]) < VECTOR_TOL, f"step {k}: magnitude")
        check(len(step["node_positions"]) == len(weights), f"step {k}: positions")
        if k + 1 < len(steps):
            check(step["magnitude"] >= data["s"], f"step {k}: grew on below s")
            check("after" in step, f"step {k}: no direction")
        if step["projected"]:
            dot = sum(a * n for a, n in zip(step["after"], step["normal"]))
            check(abs(dot) < 1e-9, f"step {k}: projected direction . normal = {dot}")
    if data["stop"] == "weak_field":
        check(steps[-1]["magnitude"] < data["s"], f"weak_field stop at |v| {steps[-1]['magnitude']} >= s {data['s']}")


def case_steps(hairflow, styles, work):
    doc = os.path.join(styles, "fig14_five_straight.json")
    weak = 0
    for wisp in (0, 3, 7):
        data, result = trace(hairflow, doc, wisp, os.path.join(work, f"t{wisp}.json"))
        check(data["wisp"] == wisp, f"wisp {data['wisp']}")
        check(result.stdout == f"hairflow: wisp {wisp}: {data['nodes']} nodes, stopped: {data['stop']}; wrote "
              f"{os.path.join(work, f't{wisp}.json')}\n", f"summary {result.stdout!r}")
        check(not data["gathered"], "fig14 has no ponytail")
        check_steps(data)
        weak += data["stop"] == "weak_field"
    check(weak > 0, "fig14's masters mostly stop where the field fades")
    # To standard output, the summary on stderr; overrides as for generate.
    result = run([hairflow, "trace", doc, "--wisp", "2", "--out", "-", "--wisps", "12", "--no-cache"])
    check(result.returncode == 0, f"--out -: {result.stderr!r}")
    data = json.loads(result.stdout)
    check(data["wisps"] == 12 and data["wisp"] == 2, f"--wisps 12: wisps {data['wisps']}")
    check(result.stderr.startswith("hairflow: wisp 2: "), f"stderr {result.stderr!r}")
    check_steps(data)


def vtp_arrays(path):
    """name -> list of values of every binary DataArray of a HairFlow .vtp."""
    text = open(path).read()
    arrays = {}
    formats = {"Float32": "f", "Int32": "i", "UInt8": "B", "Int64": "q"}
    for kind, name, payload in re.findall(r'<DataArray type="(\w+)" Name="([^"]+)"[^>]*>\s*(\S+)\s*</DataArray>', text):
        if kind not in formats:
            continue  # the field data's strings
        raw = base64.b64decode(payload)
        (size,) = struct.unpack("<Q", raw[:8])
        code = formats[kind]
        arrays[name] = list(struct.unpack("<%d%s" % (size // struct.calcsize(code), code), raw[8:8 + size]))
    return arrays


def obj_polylines(path):
    vertices, lines = [], []
    for line in open(path):
        if line.startswith("v "):
            vertices.append(tuple(float32(float(x)) for x in line.split()[1:]))  # written in single precision
        elif line.startswith("l "):
            lines.append([vertices[int(i) - 1] for i in line.split()[1:]])
    return lines


def case_exports(hairflow, styles, work):
    """The steps' p are the master of the same document in its .vtp and .obj (single precision)."""
    doc = os.path.join(styles, "fig14_five_straight.json")
    vtp, obj = os.path.join(work, "s.vtp"), os.path.join(work, "s.obj")
    result = run([hairflow, "generate", doc, "--out", vtp, obj, "--no-cache"])
    check(result.returncode == 0, f"generate: {result.stderr!r}")
    arrays = vtp_arrays(vtp)
    points = [tuple(arrays["Points"][3 * i:3 * i + 3]) for i in range(len(arrays["Points"]) // 3)]
    ends = arrays["offsets"]
    starts = [0] + ends[:-1]
    polylines = obj_polylines(obj)
    checked = 0
    for wisp in (0, 3, 7, 11):
        data, _ = trace(hairflow, doc, wisp, os.path.join(work, f"t{wisp}.json"))
        p = [tuple(float32(c) for c in step["p"]) for step in data["steps"]]
        cells = [c for c in range(len(ends)) if arrays["master"][c] == 1 and arrays["wisp"][c] == wisp]
        if len(p) == 1:
            check(not cells, f"wisp {wisp}: a root-only master is left out of the exports")
            continue
        check(len(cells) == 1, f"wisp {wisp}: {len(cells)} master cells in the .vtp")
        cell = cells[0]
        check(points[starts[cell]:ends[cell]] == p, f"wisp {wisp}: the .vtp master differs from the trace")
        check(arrays["stop"][cell] == ["weak_field", "max_nodes", "left_grid", "collision"].index(data["stop"]),
              f"wisp {wisp}: stop {arrays['stop'][cell]} vs {data['stop']}")
        check(polylines[cell] == p, f"wisp {wisp}: the .obj master differs from the trace")
        checked += 1
    check(checked >= 3, f"only {checked} masters compared")


def expect_error(result, pattern):
    check(result.returncode == 1, f"status {result.returncode}, stderr {result.stderr!r}")
    check(result.stderr.count("\n") == 1 and re.fullmatch(pattern, result.stderr.rstrip("\n")),
          f"stderr {result.stderr!r}, expected {pattern!r}")


def case_errors(hairflow, styles, work):
    doc = os.path.join(styles, "fig14_five_straight.json")
    out = os.path.join(work, "t.json")
    expect_error(run([hairflow, "trace", doc, "--wisp", "100", "--out", out, "--no-cache"]),
                 r"hairflow: --wisp: 100 is not a wisp of .*fig14_five_straight\.json \(0 to 99\)")
    expect_error(run([hairflow, "trace", doc, "--wisp", "5", "--wisps", "5", "--out", out, "--no-cache"]),
                 r"hairflow: --wisp: 5 is not a wisp of .*fig14_five_straight\.json \(0 to 4\)")
    expect_error(run([hairflow, "trace", doc, "--wisp", "-1", "--out", out]),
                 r"hairflow: --wisp: expected a wisp index from 0, got -1")
    expect_error(run([hairflow, "trace", doc, "--out", out]), r"hairflow: --wisp is required.*")
    expect_error(run([hairflow, "trace", doc, "--wisp", "1", "--out", os.path.join(work, "t.vtp")]),
                 r"hairflow: .*t\.vtp: the trace is JSON: give a \.json file name, or - for standard output")
    expect_error(run([hairflow, "trace", "no_such.json", "--wisp", "1", "--out", out]),
                 r"hairflow: no_such\.json: cannot open \(no such file\)")
    check(not os.path.exists(out), "a failed trace wrote its file")
    check(not [n for n in os.listdir(work) if ".tmp-" in n], "a temporary was left behind")


CASES = {"steps": case_steps, "exports": case_exports, "errors": case_errors}


def main():
    hairflow, styles, work, case = sys.argv[1:5]
    folder = os.path.join(work, case)
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    try:
        CASES[case](hairflow, styles, folder)
    except CheckFailed as failure:
        print(f"FAILED {case}: {failure}")
        return 1
    print(f"passed {case}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
