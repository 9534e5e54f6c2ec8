#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Mutation fuzzer for the hairflow command line (issue 8, section 6).

Mutates the documents in data/styles/*.json and a set of broken meshes it writes itself, runs
`hairflow generate DOC --out x.vtp x.obj x.hair x.usda f.vti --report r.json` on each under a
timeout and a memory limit, and classifies every result:

  ok          exit 0, and no output file holds a non-finite number;
  user-error  exit 1 with exactly one line on stderr, starting with "hairflow: ";

and the failures:

  crash       a signal, a sanitizer report or an exit status other than 0 and 1;
  hang        the run outlived --timeout;
  memory      killed by the memory limit, or the "out of memory" message;
  internal    exit 1 with hairflow's "internal error" message (an exception core did not type);
  message     exit 1 whose stderr is not one "hairflow: " line (several lines, or none);
  non-finite  exit 0, but an output holds NaN or infinity (or cannot be parsed).

Every failing input is kept in --work (run-NNNNN/ with doc.json, its meshes, stderr.txt and
repro.sh); passing ones are deleted unless --keep. The last line is "N passed, M failed"; the
exit status is 1 when anything failed. Only the Python standard library is used.

Short run (the ctest):   scripts/fuzz.py --runs 60 --hairflow build/h/app/hairflow --work /tmp/fz
Long run (sanitizers):   see docs/fuzzing.md
"""

import argparse
import base64
import json
import math
import os
import random
import re
import resource
import shutil
import signal
import struct
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
OUTPUTS = ["x.vtp", "x.obj", "x.hair", "x.usda", "f.vti"]
FAILURES = ["crash", "hang", "memory", "internal", "message", "non-finite"]

# === Broken meshes


def tetra_obj(group="scalp"):
    return ("v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\ng %s\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
            % group)


def sphere_obj(radius=0.1, centre=(0.0, 0.2, 0.0), rings=12, segments=16, flip=False,
               degenerate=0, open_top=False):
    """A UV sphere whose upper half is the group "scalp": a head the pipeline can grow on."""
    verts = [(centre[0], centre[1] + radius, centre[2])]
    for r in range(1, rings):
        theta = math.pi * r / rings
        for k in range(segments):
            phi = 2 * math.pi * k / segments
            verts.append((centre[0] + radius * math.sin(theta) * math.cos(phi),
                          centre[1] + radius * math.cos(theta),
                          centre[2] + radius * math.sin(theta) * math.sin(phi)))
    verts.append((centre[0], centre[1] - radius, centre[2]))
    faces = {"scalp": [], "skin": []}

    def ring(r, k):
        return 2 + (r - 1) * segments + k % segments

    for k in range(segments):
        if not open_top:
            faces["scalp"].append((1, ring(1, k + 1), ring(1, k)))
        faces["skin"].append((len(verts), ring(rings - 1, k), ring(rings - 1, k + 1)))
    for r in range(1, rings - 1):
        group = "scalp" if r < rings // 2 else "skin"
        for k in range(segments):
            faces[group].append((ring(r, k), ring(r, k + 1), ring(r + 1, k + 1)))
            faces[group].append((ring(r, k), ring(r + 1, k + 1), ring(r + 1, k)))
    lines = ["v %r %r %r" % v for v in verts]
    for group, tris in faces.items():
        lines.append("g " + group)
        for n, (a, b, c) in enumerate(tris):
            if n < degenerate:
                b = c = a
            lines.append("f %d %d %d" % ((a, c, b) if flip else (a, b, c)))
    return ("\n".join(lines) + "\n").encode()


def binary_stl(triangles, claimed):
    out = bytearray(b"HairFlow fuzz binary STL".ljust(80, b" "))
    out += struct.pack("<I", claimed)
    for tri in triangles:
        out += struct.pack("<3f", 0.0, 0.0, 1.0)
        for v in tri:
            out += struct.pack("<3f", *v)
        out += b"\0\0"
    return bytes(out)


TRI = [(0.0, 0.0, 0.0), (0.1, 0.0, 0.0), (0.0, 0.1, 0.0)]
TRI2 = [(0.0, 0.0, 0.1), (0.1, 0.0, 0.1), (0.0, 0.1, 0.1)]


def broken_meshes():
    """name -> bytes: meshes with lying headers, NaN, bad indices, empty and degenerate ones."""
    m = {}
    m["ok_tetra.obj"] = tetra_obj().encode()
    m["sphere.obj"] = sphere_obj()
    m["sphere_flipped.obj"] = sphere_obj(flip=True)
    m["sphere_degenerate.obj"] = sphere_obj(degenerate=20)
    m["sphere_open.obj"] = sphere_obj(open_top=True)
    m["sphere_tiny.obj"] = sphere_obj(radius=1e-4)
    m["sphere_huge.obj"] = sphere_obj(radius=50.0, centre=(0.0, 0.0, 0.0))
    m["sphere_far.obj"] = sphere_obj(centre=(500.0, -300.0, 800.0))
    m["nan_vertex.obj"] = b"v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
    m["inf_vertex.obj"] = b"v inf 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
    m["index_range.obj"] = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999\n"
    m["index_negative.obj"] = b"v 0 0 0\nf -1 -2 -3\n"
    m["empty.obj"] = b""
    m["no_faces.obj"] = b"v 0 0 0\nv 1 0 0\nv 0 1 0\n"
    m["degenerate.obj"] = b"v 0 0 0\nv 0 0 0\nv 0 0 0\ng scalp\nf 1 2 3\nf 1 2 3\n"
    m["collinear.obj"] = b"v 0 0 0\nv 1 0 0\nv 2 0 0\ng scalp\nf 1 2 3\n"
    tetra_faces = b"g scalp\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n"
    m["huge_coords.obj"] = b"v 1e300 0 0\nv 0 1e300 0\nv 0 0 1e300\nv 0 0 0\n" + tetra_faces
    m["tiny_coords.obj"] = b"v 1e-300 0 0\nv 0 1e-300 0\nv 0 0 1e-300\nv 0 0 0\n" + tetra_faces
    m["garbage.obj"] = bytes(range(256)) * 4
    m["newline\nname.obj"] = tetra_obj().encode()
    m["off_lying.off"] = b"OFF\n3000000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
    m["off_lying_faces.off"] = b"OFF\n3 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
    m["off_negative.off"] = b"OFF\n-3 -1 0\n"
    m["off_nan.off"] = b"OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
    m["off_index.off"] = b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"
    m["off_bigpoly.off"] = b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n"
    m["off_empty.off"] = b""
    m["off_header_only.off"] = b"OFF\n"
    def ascii_ply(vertices, body):
        return (b"ply\nformat ascii 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
                b"property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                b"end_header\n" % vertices) + body
    m["ply_lying.ply"] = ascii_ply(4000000000, b"0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
    m["ply_binary_lying.ply"] = (b"ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
                                 b"property float x\nproperty float y\nproperty float z\n"
                                 b"element face 900000000\nproperty list uchar int vertex_indices\n"
                                 b"end_header\n" + struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
                                 + b"\x03" + struct.pack("<3i", 0, 1, 2))
    m["ply_index.ply"] = ascii_ply(3, b"0 0 0\n1 0 0\n0 1 0\n3 0 1 -5\n")
    m["ply_nan.ply"] = ascii_ply(3, b"nan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
    m["ply_truncated.ply"] = b"ply\nformat ascii 1.0\nelement vertex 3\n"
    m["stl_fewer.stl"] = binary_stl([TRI, TRI2], 1)
    m["stl_more.stl"] = binary_stl([TRI], 1000000000)
    m["stl_zero.stl"] = binary_stl([TRI], 0)
    m["stl_nan.stl"] = binary_stl([[(math.nan, 0.0, 0.0), TRI[1], TRI[2]]], 1)
    m["stl_degenerate.stl"] = binary_stl([[TRI[0], TRI[0], TRI[0]]], 1)
    m["stl_ascii_broken.stl"] = b"solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0\nendloop\n"
    m["stl_short.stl"] = b"solid"
    return m


# === Document mutations

EXTREMES = [1e300, -1e300, 0, -0.0, 1e-300, -1, 1e50, 2**31, 2**63, 10**20, -(2**63), 3.5,
            "NaN", "Infinity", "", "\n", True, False, None, [], {}, [1e300] * 3, "x" * 1000]
LINE_BREAKERS = ["a\nb", "line\r\nbreak", "tab\tand\x01ctl", "\u2028sep", "\u00e9\u00e8\u4e2d",
                 "bad\x7fdel", "\n"]


def paths(value, prefix=()):
    """Every (path, value) in the JSON tree, the root included."""
    yield prefix, value
    if isinstance(value, dict):
        for k, v in value.items():
            yield from paths(v, prefix + (k,))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from paths(v, prefix + (i,))


def get(root, path):
    for p in path:
        root = root[p]
    return root


def put(root, path, value):
    if not path:
        return value
    get(root, path[:-1])[path[-1]] = value
    return root


def random_path(rng, doc, want=None):
    items = [p for p, v in paths(doc) if p and (want is None or want(v))]
    return rng.choice(items) if items else None


def mutate_value(rng, doc):
    path = random_path(rng, doc)
    if path is not None:
        doc = put(doc, path, rng.choice(EXTREMES))
    return doc


def mutate_number(rng, doc):
    path = random_path(rng, doc, lambda v: isinstance(v, (int, float)) and not isinstance(v, bool))
    if path is None:
        return doc
    old = get(doc, path)
    choices = [old * 1e6, old * -1, old * 1e-9, old + 1e9, 1e300, -1e300, 5e-324, 0, -0.0,
               float(2**53 + 1), 1e308, -1e308]
    return put(doc, path, rng.choice(choices))


def swap_type(rng, doc):
    path = random_path(rng, doc)
    if path is None:
        return doc
    v = get(doc, path)
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        new = rng.choice([str(v), [v], {"v": v}, bool(v)])
    elif isinstance(v, str):
        new = rng.choice([len(v), [v], None])
    elif isinstance(v, list):
        new = rng.choice([{"0": v[0]} if v else {}, len(v), "list"])
    elif isinstance(v, dict):
        new = rng.choice([list(v.values()), len(v), "object"])
    else:
        new = rng.choice([0, "null", []])
    return put(doc, path, new)


def delete_key(rng, doc):
    path = random_path(rng, doc, lambda v: True)
    if path is None:
        return doc
    parent = get(doc, path[:-1])
    if isinstance(parent, dict):
        del parent[path[-1]]
    elif isinstance(parent, list) and parent:
        del parent[path[-1]]
    return doc


def long_array(rng, doc):
    # Point lists, knot tables and edit lists; a fixed-size [x, y, z] only says "wrong size".
    path = random_path(rng, doc, lambda v: isinstance(v, list) and v and
                       (len(v) > 3 or isinstance(v[0], (list, dict))))
    if path is None:
        return doc
    v = get(doc, path)
    n = rng.choice([1000, 10000, 100000])
    return put(doc, path, [v[i % len(v)] for i in range(n)])


def weird_string(rng, doc):
    kind = rng.randrange(3)
    if kind == 0:  # a key with a line break
        path = random_path(rng, doc, lambda v: isinstance(v, dict))
        target = get(doc, path) if path is not None else doc
        target[rng.choice(LINE_BREAKERS)] = 1
        return doc
    if kind == 1:  # a mesh path with a line break (the file does not exist)
        doc.setdefault("head", {})["mesh"] = "no\nsuch" + rng.choice(["", ".obj", ".off"])
        return doc
    path = random_path(rng, doc, lambda v: isinstance(v, str))
    if path is None:
        return doc
    return put(doc, path, rng.choice(LINE_BREAKERS))


def curves_of(doc):
    c = doc.get("curves")
    return c if isinstance(c, list) else []


def far_curve(rng, doc):
    """A straight curve far from the head, long, or enormous."""
    kind = rng.randrange(4)
    if kind == 0:
        pts = [[0.0, 2.0, 0.0], [0.0, 2.3, 0.1]]  # 2 m above the head: no constraint
    elif kind == 1:
        pts = [[0.0, 0.25, 0.0], [0.0, 0.25, rng.choice([100.0, 1e4, 1e7])]]
    elif kind == 2:
        pts = [[rng.choice([1e300, -1e300, 1e20]), 0.0, 0.0], [0.0, 0.0, 0.0]]
    else:
        pts = [[0.0, 0.25, 0.0]] + [[0.0, 0.25 + 1e-3 * i, 0.0] for i in range(1, 100000)]
    doc.setdefault("curves", [])
    if not isinstance(doc["curves"], list):
        doc["curves"] = []
    doc["curves"].append({"type": rng.choice(["straight", "curl", "ponytail"]), "points": pts,
                          "circle": [[0.0, 0.3, 0.0], [0.01, 0.3, 0.0], [0.0, 0.3, 0.01]]})
    if doc["curves"][-1]["type"] != "ponytail":
        del doc["curves"][-1]["circle"]
    return doc


STROKE = {"camera": {"position": [0.0, 0.25, 1.0], "focal_point": [0.0, 0.2, 0.0],
                     "view_up": [0.0, 1.0, 0.0], "view_angle": 30.0, "width": 1200,
                     "height": 900},
          "points": [[600.0 + 20 * i, 300.0 + (40 if i % 2 else -40)] for i in range(12)]}


def extreme_edit(rng, doc):
    kind = rng.choice(["drag", "curl", "cut", "regenerate"])
    big = rng.choice([1e50, 1e300, 1e6, -1e20, 1e-300, 100.0])
    edit = {"type": kind, "wisps": rng.choice([[0], [0, 1, 2], list(range(50)), [99999]])}
    if rng.random() < 0.3:  # where the chosen hair is: bad shapes, counts and numbers
        edit["roots"] = rng.choice([[[0.0, 0.2, -0.1]] * len(edit["wisps"]),
                                    [[big, 0.0, 0.0]] * len(edit["wisps"]),
                                    [[0.0, 0.2]], [[0.0, 0.2, 0.0, 1.0]], [[0.0, 0.2, 0.0]] * 3,
                                    [[float("nan"), 0.0, 0.0]], {"x": 0.0}, "roots"])
    if kind == "drag":
        if rng.random() < 0.5:
            edit["node"] = rng.choice([0, 1, 5, 100000])
        else:
            edit["grab"] = rng.choice([0.0, 0.5, 1.0, 2.0, -1.0, big])
        edit["translation"] = [big, 0.0, rng.choice([0.0, big])]
    else:
        stroke = json.loads(json.dumps(STROKE))
        scale = rng.choice([1.0, 1e3, 1e6, 1e12, 1e300, 1e-9])
        stroke["points"] = [[x * scale, y * scale if rng.random() < 0.5 else y]
                            for x, y in stroke["points"]]
        if rng.random() < 0.3:
            stroke["camera"]["width"] = rng.choice([1, 2**31 - 1])
        if kind == "regenerate":
            edit["curves"] = [{"type": "straight",
                               "points": [[0.0, 2.0, 0.0], [0.0, 2.0 + big, 0.0]]}]
        else:
            edit["stroke"] = stroke
    if not isinstance(doc.get("edits"), list):
        doc["edits"] = []
    doc["edits"].append(edit)
    return doc


def extreme_key(rng, doc):
    """The keys the issue names, at the values that broke them."""
    choices = [
        ("wisps", "deviation", [[0.0, 1e300], [1.0, 1e300]]),
        ("wisps", "deviation", [[0.0, 0.0], [0.5, 1e9], [1.0, 0.0]]),
        ("wisps", "deviation", [[i / 999.0, 1e6 * (i % 2)] for i in range(1000)]),
        ("wisps", "deviation", {"a": 1e300, "b": 1e300}),
        ("wisps", "twist", rng.choice([1e300, -1e308, 1e18, 7.2e5])),
        ("growth", "step", rng.choice([1e-300, 1e-12, 1e-7, 1e3, 5e-324])),
        ("growth", "stop", rng.choice([1e300, 0.0, 5e-324])),
        ("growth", "max_nodes", rng.choice([1, 100000, 65536])),
        ("field", "tie_offset", rng.choice([1e6, 1e300, 100.0, 0.0])),
        ("field", "sigma", rng.choice([5e-324, 1.0, 1e-300])),
        ("field", "method", rng.choice(["laplace", "Laplace", "", "propagation\n", 1, None, ["laplace"]])),
        ("grid", "cell", rng.choice([1e-300, 1e-4, 1e300, 5.0])),
        ("grid", "padding", rng.choice([1e300, 1e6, 100.0, 0.0])),
        ("head", "scale", rng.choice([1e300, 1e-300, 1e-3, 1e3])),
        ("wisps", "length_spread", rng.choice([2**31 - 1, 0, 100000])),
        ("wisps", "density", rng.choice([5e-324, 1e-9, 1.0])),
    ]
    a, b, v = rng.choice(choices)
    if not isinstance(doc.get(a), dict):
        doc[a] = {}
    doc[a][b] = v
    if rng.random() < 0.3 and isinstance(doc.get("field"), dict):
        doc["field"].setdefault("method", "laplace")  # the extreme key under the Laplace solve too
    if rng.random() < 0.3:  # a curl curve makes the tiny-step and twist cases bite
        doc = far_curve(rng, doc) if rng.random() < 0.2 else doc
        for c in curves_of(doc):
            if isinstance(c, dict) and rng.random() < 0.5:
                c["type"] = "curl"
    return doc


def use_mesh(rng, doc, meshes):
    # Half the time a head the pipeline can grow on, so the later stages meet odd heads too.
    spheres = sorted(n for n in meshes if n.startswith("sphere"))
    name = rng.choice(spheres if rng.random() < 0.5 else sorted(meshes))
    head = doc.get("head") if isinstance(doc.get("head"), dict) else {}
    head["mesh"] = name
    if rng.random() < 0.5:
        head.setdefault("scalp", {})
        if isinstance(head["scalp"], dict):
            head["scalp"]["mesh"] = rng.choice(sorted(meshes))
    doc["head"] = head
    return doc


def boundary_value(rng, doc):
    """A key at the edge of what the document allows: accepted, so the pipeline must cope."""
    choices = [
        ("wisps", "deviation", [[0.0, 100.0], [1.0, 100.0]]),
        ("wisps", "deviation", [[i / 99999.0, 100.0 * (i % 2)] for i in range(0, 100000, 7)]),
        ("wisps", "twist", rng.choice([3600.0, -3600.0])),
        ("growth", "step", 1e-5),
        ("growth", "stop", rng.choice([0.0, 1.0])),
        ("growth", "max_nodes", 100000),
        ("field", "tie_offset", 1.0),
        ("field", "sigma", rng.choice([1e-300, 1.0])),
        ("grid", "padding", rng.choice([0.0, 2.0])),
        ("head", "scale", rng.choice([1e-3, 50.0])),
        ("wisps", "density", 5e-324),
    ]
    a, b, v = rng.choice(choices)
    if not isinstance(doc.get(a), dict):
        doc[a] = {}
    doc[a][b] = v
    kind = rng.randrange(3)
    if kind == 0:  # a curve at the coordinate limit, or a stroke at the pixel limit
        doc.setdefault("curves", [])
        if isinstance(doc["curves"], list):
            doc["curves"].append({"type": rng.choice(["straight", "curl"]),
                                  "points": rng.choice([[[0.0, 0.25, 0.0], [250.0, 0.0, 0.0]],
                                                        [[999.0, 999.0, 999.0], [999.0, 999.0, 998.0]]])})
    elif kind == 1:
        edit = {"type": "drag", "wisps": [0, 1, 2, 3], "node": rng.choice([0, 3, 100000]),
                "translation": rng.choice([[10.0, 0.0, 0.0], [0.0, -7.0, 7.0], [1e-300, 0, 0]])}
        if not isinstance(doc.get("edits"), list):
            doc["edits"] = []
        doc["edits"].append(edit)
    else:
        stroke = json.loads(json.dumps(STROKE))
        stroke["points"] = [[x * rng.choice([1.0, 3e3]), y] for x, y in stroke["points"]]
        if not isinstance(doc.get("edits"), list):
            doc["edits"] = []
        doc["edits"].append({"type": rng.choice(["curl", "cut"]), "wisps": list(range(10)),
                             "stroke": stroke})
    return doc


TREE_MUTATIONS = [boundary_value, boundary_value, boundary_value, mutate_value, mutate_number, swap_type, delete_key, long_array, weird_string,
                  far_curve, extreme_edit, extreme_key, extreme_key, extreme_edit]


def text_mutation(rng, text):
    kind = rng.randrange(6)
    if kind == 0:  # truncation
        return text[: rng.randrange(len(text) + 1)]
    if kind == 1:  # random bytes
        chars = list(text)
        for _ in range(rng.randint(1, 8)):
            pos = rng.randrange(len(chars) + 1)
            chars.insert(pos, chr(rng.randrange(0, 256)))
        return "".join(chars)
    if kind == 2:  # deep nesting
        depth = rng.choice([1000, 100000, 1000000])
        return text.replace('"seed": ', '"seed": ' + "[" * depth + "1" + "]" * depth, 1)
    if kind == 3:  # a duplicated key
        m = re.search(r'"(cell|step|count|seed|twist)": [^,\n}]*', text)
        if m:
            dup = '"%s": %s' % (m.group(1), rng.choice(["1e300", "-1", "0", '"x"']))
            return text[: m.end()] + ", " + dup + text[m.end():]
        return text
    if kind == 4:  # a number spelled out of JSON
        return re.sub(r"(?<=: )-?[0-9.]+(e-?[0-9]+)?", rng.choice(["NaN", "1e999", "-1e999",
                                                                   "0x10", "1.", "+1", "Infinity"]),
                      text, count=1)
    # invalid UTF-8
    return text + "\udcff" if rng.random() < 0.5 else text.replace("{", "{\"\\ud800\": 1,", 1)


MAX_TEXT = 32 * 1024 * 1024


def make_case(rng, styles, meshes, cell=0.0):
    """One mutated document as bytes, and a short description of what was done."""
    base = rng.choice(styles)
    doc = json.loads(base.read_text())
    done = [base.name]
    if cell and isinstance(doc.get("grid"), dict):
        doc["grid"]["cell"] = max(cell, doc["grid"].get("cell", 0.0))
    if rng.random() < 0.25:
        doc = use_mesh(rng, doc, meshes)
        done.append("mesh=" + repr(doc["head"]["mesh"]))
    for _ in range(rng.choice([1, 1, 1, 2, 3])):
        mutation = rng.choice(TREE_MUTATIONS)
        try:
            doc = mutation(rng, doc)
        except (KeyError, IndexError, TypeError, AttributeError):
            pass
        done.append(mutation.__name__)
    # Long arrays of long arrays share their elements, so the text can be far larger than the
    # tree (1e5 curves of 1e5 points): it is cut at MAX_TEXT, which makes it a truncated document.
    text, size = [], 0
    for chunk in json.JSONEncoder(indent=1, allow_nan=True).iterencode(doc):
        text.append(chunk)
        size += len(chunk)
        if size > MAX_TEXT:
            done.append("cut")
            break
    text = "".join(text)
    if rng.random() < 0.12:
        text = text_mutation(rng, text)
        done.append("text")
    return text.encode("utf-8", errors="surrogateescape"), done


# === Output checks


def finite_floats(data, fmt):
    size = struct.calcsize("<" + fmt)
    count = len(data) // size
    for value in struct.unpack("<%d%s" % (count, fmt), data[: count * size]):
        if not math.isfinite(value):
            return False
    return True


def check_vtk_xml(path):
    text = path.read_text()
    arrays = re.findall(r'<DataArray type="(\w+)"[^>]*format="(\w+)"[^>]*>\s*(.*?)\s*</DataArray>',
                        text, re.S)
    if not arrays:
        return "no DataArray"
    for kind, fmt, body in arrays:
        if fmt == "binary":
            raw = base64.b64decode(body)[8:]
        elif fmt == "ascii":
            if re.search(r"nan|inf", body, re.I):
                return "non-finite ascii value"
            continue
        else:
            return "unknown format " + fmt
        if kind in ("Float32", "Float64") and not finite_floats(raw, "f" if kind == "Float32" else "d"):
            return "non-finite %s in %s" % (kind, path.name)
    for attr in re.findall(r'(?:Origin|Spacing)="([^"]*)"', text):
        if not all(math.isfinite(float(x)) for x in attr.split()):
            return "non-finite Origin/Spacing"
    return None


def check_text_numbers(path):
    text = path.read_text(errors="replace")
    if re.search(r"(?<![A-Za-z_])(nan|inf|infinity)(?![A-Za-z_])", text, re.I):
        return "non-finite text in %s" % path.name
    return None


def check_hair(path):
    data = path.read_bytes()
    if len(data) < 128 or data[:4] != b"HAIR":
        return "bad .hair header"
    strands, points, flags = struct.unpack("<III", data[4:16])
    offset = 128
    if flags & 1:
        offset += 2 * strands
    if flags & 2:
        raw = data[offset: offset + 12 * points]
        if len(raw) != 12 * points:
            return ".hair shorter than its header says"
        if not finite_floats(raw, "f"):
            return "non-finite point in x.hair"
    return None


def check_report(path):
    def refuse(name):
        raise ValueError(name)
    try:
        report = json.loads(path.read_text(), parse_constant=refuse)
    except ValueError as e:
        return "report: " + str(e)[:60]
    for _, v in paths(report):
        if isinstance(v, float) and not math.isfinite(v):
            return "non-finite report number"
    return None


def check_outputs(run_dir):
    checks = {"x.vtp": check_vtk_xml, "f.vti": check_vtk_xml, "x.obj": check_text_numbers,
              "x.usda": check_text_numbers, "x.hair": check_hair, "r.json": check_report}
    for name, check in checks.items():
        path = run_dir / name
        if not path.exists():
            return name + " was not written"
        try:
            problem = check(path)
        except Exception as e:  # noqa: BLE001 - any parse failure is a finding
            problem = "%s unreadable: %s" % (name, e)
        if problem:
            return problem
    return None


# === Running


def limit_memory(megabytes):
    def apply():
        limit = megabytes * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    return apply


def is_sanitized(binary):
    try:
        return b"__asan_init" in Path(binary).read_bytes()
    except OSError:
        return False


SANITIZER = re.compile(r"ERROR: (Address|Leak|Undefined)Sanitizer|runtime error:|"
                       r"SUMMARY: (Address|Undefined)Sanitizer")
MEMORY = re.compile(r"out of memory|hard rss limit|allocation-size-too-big|"
                    r"requested allocation size|std::bad_alloc|out-of-memory", re.I)


def classify(returncode, stderr, timed_out, run_dir):
    lines = stderr.splitlines()
    if timed_out:
        return "hang", "no answer within the timeout"
    if MEMORY.search(stderr):
        return "memory", (lines[0] if lines else "")[:200]
    if SANITIZER.search(stderr):
        first = next((l for l in lines if SANITIZER.search(l)), "")
        return "crash", first[:200]
    if returncode < 0:
        return "crash", "signal %s" % signal.Signals(-returncode).name
    if returncode == 0:
        problem = check_outputs(run_dir)
        return ("non-finite", problem) if problem else ("ok", "")
    if returncode != 1:
        return "crash", "exit status %d" % returncode
    if len(lines) != 1 or not lines[0].startswith("hairflow: "):
        return "message", "%d lines: %r" % (len(lines), stderr[:200])
    if "internal error" in lines[0]:
        return "internal", lines[0][:200]
    return "user-error", lines[0][:200]


def run_case(index, args, meshes, styles, sanitized):
    rng = random.Random("%d-%d" % (args.seed, index))
    data, done = make_case(rng, styles, meshes, args.cell)
    run_dir = Path(args.work) / ("run-%05d" % index)
    shutil.rmtree(run_dir, ignore_errors=True)
    run_dir.mkdir(parents=True)
    for name, content in meshes.items():
        (run_dir / name).write_bytes(content)
    (run_dir / "doc.json").write_bytes(data)
    command = [str(Path(args.hairflow).resolve()), "generate", "doc.json", "--out"] + OUTPUTS + \
        ["--report", "r.json"]
    if args.wisps:
        command += ["--wisps", str(args.wisps)]
    if args.strands:
        command += ["--strands", str(args.strands)]
    env = dict(os.environ)
    env.setdefault("UBSAN_OPTIONS", "halt_on_error=1:print_stacktrace=1")
    if sanitized:
        # ASan reserves terabytes of address space, so RLIMIT_AS cannot apply: its own limits do.
        env.setdefault("ASAN_OPTIONS", "detect_leaks=0:allocator_may_return_null=1:"
                       "hard_rss_limit_mb=%d:max_allocation_size_mb=%d"
                       % (args.memory_mb, args.memory_mb))
    start = time.monotonic()
    timed_out = False
    try:
        proc = subprocess.run(command, cwd=run_dir, env=env, capture_output=True,
                              timeout=args.timeout,
                              preexec_fn=None if sanitized else limit_memory(args.memory_mb))
        returncode, stderr = proc.returncode, proc.stderr.decode("utf-8", "replace")
    except subprocess.TimeoutExpired as e:
        timed_out = True
        returncode = None
        stderr = (e.stderr or b"").decode("utf-8", "replace")
    seconds = time.monotonic() - start
    kind, detail = classify(returncode, stderr, timed_out, run_dir)
    if kind in FAILURES:
        (run_dir / "stderr.txt").write_text(stderr)
        (run_dir / "what.txt").write_text("%s: %s\n%s\n" % (kind, detail, " ".join(done)))
        (run_dir / "repro.sh").write_text("#!/bin/sh\ncd \"$(dirname \"$0\")\" && %s\n" % " ".join(
            "'%s'" % c for c in command))
    elif not args.keep:
        shutil.rmtree(run_dir, ignore_errors=True)
    return index, kind, detail, seconds, done


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=60, help="number of mutated documents")
    parser.add_argument("--seed", type=int, default=8, help="seed of the mutations")
    parser.add_argument("--first", type=int, default=0,
                        help="number of the first run (a long run can go in chunks)")
    parser.add_argument("--hairflow", required=True, help="the hairflow binary")
    parser.add_argument("--work", required=True, help="folder for the runs (failures are kept)")
    parser.add_argument("--timeout", type=float, default=20.0, help="seconds per run")
    parser.add_argument("--memory-mb", type=int, default=4096, help="address-space limit per run")
    parser.add_argument("--wisps", type=int, default=20, help="--wisps override (0: none)")
    parser.add_argument("--strands", type=int, default=5, help="--strands override (0: none)")
    parser.add_argument("--cell", type=float, default=0.0,
                        help="coarsen every document's grid.cell to at least this (0: keep)")
    parser.add_argument("--jobs", "-j", type=int, default=1, help="runs at a time")
    parser.add_argument("--only", type=int, nargs="*", help="rerun just these run numbers")
    parser.add_argument("--keep", action="store_true", help="keep passing runs too")
    parser.add_argument("--verbose", "-v", action="store_true", help="print every run")
    parser.add_argument("--styles", default=str(REPO / "data" / "styles"))
    args = parser.parse_args()

    styles = sorted(Path(args.styles).glob("*.json"))
    if not styles:
        sys.exit("fuzz.py: no documents in " + args.styles)
    if not os.access(args.hairflow, os.X_OK):
        sys.exit("fuzz.py: %s is not an executable" % args.hairflow)
    Path(args.work).mkdir(parents=True, exist_ok=True)
    meshes = broken_meshes()
    sanitized = is_sanitized(args.hairflow)
    indices = args.only if args.only else range(args.first, args.first + args.runs)
    counts = {}
    failures = []
    slowest = (0.0, -1)
    completed = 0
    interrupted = False

    def stop(signum, frame):
        raise KeyboardInterrupt

    # SIGTERM (a scheduler's time limit) ends the run like Ctrl-C: with the summary so far.
    signal.signal(signal.SIGTERM, stop)
    results = open(Path(args.work) / "results.tsv", "a")
    pool = ThreadPoolExecutor(max_workers=max(1, args.jobs))
    try:
        futures = [pool.submit(run_case, i, args, meshes, styles, sanitized) for i in indices]
        for future in futures:
            index, kind, detail, seconds, done = future.result()
            completed += 1
            counts[kind] = counts.get(kind, 0) + 1
            slowest = max(slowest, (seconds, index))
            results.write("%d\t%s\t%.2f\t%s\n" % (index, kind, seconds, detail.replace("\t", " ")))
            results.flush()
            if kind in FAILURES:
                failures.append((index, kind, detail, done))
            if kind in FAILURES or args.verbose:
                print("run-%05d %s %.1fs: %s [%s]" % (index, kind, seconds, detail, " ".join(done)),
                      flush=True)
    except KeyboardInterrupt:
        interrupted = True
        pool.shutdown(wait=False, cancel_futures=True)
    else:
        pool.shutdown()
    results.close()
    print("fuzz.py: %d runs%s (seed %d, %s%s): %s; slowest run-%05d %.1f s" % (
        completed, " (interrupted, of %d)" % len(indices) if interrupted else "", args.seed,
        Path(args.hairflow).name, " sanitized" if sanitized else "",
        ", ".join("%s %d" % (k, counts[k]) for k in sorted(counts)), slowest[1], slowest[0]))
    failed = len(failures)
    print("%d passed, %d failed" % (completed - failed, failed), flush=True)
    return 1 if failed or interrupted else 0


if __name__ == "__main__":
    sys.exit(main())
