# SPDX-License-Identifier: GPL-3.0-or-later
"""`hairflow fit` and `hairflow layers` as a user runs them (issue 11 §4, §1).

    fit_check.py HAIRFLOW STYLES_DIR WORK_DIR CASE

CASE is one of: round_trip_hair, round_trip_vtp, hand_written, base, layers. Each runs the command
line in a fresh WORK_DIR/CASE folder and exits 0 when every check passes, 1 otherwise.
"""

import base64
import json
import math
import os
import shutil
import struct
import subprocess
import sys

HANG_GUARD_SECONDS = 600
CENTIMETRE_MM = 10.0


class CheckFailed(Exception):
    pass


def check(condition, message):
    if not condition:
        raise CheckFailed(message)


def run(command, cwd):
    result = subprocess.run(command, capture_output=True, text=True, cwd=cwd, timeout=HANG_GUARD_SECONDS)
    check(result.returncode == 0, f"{' '.join(command)}: status {result.returncode}, stderr {result.stderr!r}")
    return result


def load(path):
    with open(path, encoding="utf-8") as stream:
        return json.load(stream)


class Case:
    def __init__(self, hairflow, styles, folder):
        self.hairflow = hairflow
        self.styles = styles
        self.folder = folder

    def path(self, name):
        return os.path.join(self.folder, name)

    def hf(self, *args):
        return run([self.hairflow, *args], self.folder)

    def check_distances(self, report, guides):
        check(report["hairflow_fit_report"] == 1, "not a fit report")
        check(report["guides"] == guides, f"guides {report['guides']}, expected {guides}")
        curves = report["curves"]
        check(curves["straight"] + curves["curl"] == guides, f"curves by kind {curves} do not sum to {guides}")
        check(len(report["guide_strands"]) == guides, "one guide entry per guide")
        for way in ("input_to_grown", "grown_to_input"):
            d = report["distance"][way]
            check(d["points"] > 0, f"{way}: no point measured")
            check(0.0 <= d["mean_mm"] < CENTIMETRE_MM, f"{way}: mean {d['mean_mm']:.2f} mm, not under 1 cm")
            check(d["mean_mm"] <= d["p90_mm"] <= d["max_mm"], f"{way}: mean, p90, max out of order: {d}")
        for key in ("read", "fit", "grow", "measure"):
            check(report["seconds"][key] >= 0.0, f"seconds.{key} missing")

    # Our own output, exported, fitted and regrown: both distances under 1 cm per the report,
    # and the regrown document (its head named relative to the document's folder) runs again.
    def round_trip(self, extension):
        os.makedirs(self.path("heads"))
        os.makedirs(self.path("fitted"))
        self.hf("head", "--out", "heads/mannequin.obj")
        style = os.path.join(self.styles, "fig12_curly.json")
        self.hf("generate", style, "--wisps", "30", "--strands", "8", "--out", "hair" + extension)
        out = self.hf("fit", "hair" + extension, "--head", "heads/mannequin.obj", "--out", "fitted/doc.json",
                      "--guides", "30", "--report", "fitted/report.json")
        check("fitted 30 guides" in out.stdout and "input to grown mean" in out.stdout, f"summary {out.stdout!r}")
        report = load(self.path("fitted/report.json"))
        self.check_distances(report, 30)
        check(report["curves"]["curl"] > 0, f"no curl guide fitted to fig12_curly: {report['curves']}")
        check(report["input"]["strands"] == 240 and report["input"]["left_out"] == 0, f"input {report['input']}")
        document = load(self.path("fitted/doc.json"))
        check(document["head"]["mesh"] == "../heads/mannequin.obj", f"head.mesh {document['head']['mesh']!r}")
        check(len(document["curves"]) == 30 and document["wisps"]["count"] == 30, "30 curves, wisps.count 30")
        regrown = self.hf("generate", "fitted/doc.json", "--report", "fitted/regrown.json")
        check(load(self.path("fitted/regrown.json"))["wisps"] == 30, f"regrown: {regrown.stdout!r}")

    def round_trip_hair(self):
        self.round_trip(".hair")

    def round_trip_vtp(self):
        self.round_trip(".vtp")

    # Strands written by hand in centimetres (an .obj of l records) on the mannequin's scalp:
    # straight strands standing out from scalp vertices, fitted with --scale 0.01.
    def hand_written(self):
        self.hf("head", "--out", "mannequin.obj")
        vertices, scalp = [], set()
        group = None
        with open(self.path("mannequin.obj"), encoding="utf-8") as stream:
            for line in stream:
                words = line.split()
                if not words:
                    continue
                if words[0] == "v":
                    vertices.append(tuple(float(w) for w in words[1:4]))
                elif words[0] == "g":
                    group = words[1]
                elif words[0] == "f" and group == "scalp":
                    scalp.update(int(w.split("/")[0]) - 1 for w in words[1:])
        centre = [sum(v[a] for v in vertices) / len(vertices) for a in range(3)]
        roots = [vertices[i] for i in sorted(scalp)[:: max(1, len(scalp) // 40)]][:40]
        lines, count = [], 0
        for root in roots:
            out = [root[a] - centre[a] for a in range(3)]
            norm = math.sqrt(sum(o * o for o in out))
            out = [o / norm for o in out]
            # 10 cm straight out from the head's centre, one point every 5 mm; in centimetres.
            points = [[root[a] + 0.005 * k * out[a] for a in range(3)] for k in range(21)]
            first = count + 1
            lines += ["v %.5f %.5f %.5f" % tuple(100.0 * c for c in p) for p in points]
            count += len(points)
            lines.append("l " + " ".join(str(i) for i in range(first, count + 1)))
        with open(self.path("hand.obj"), "w", encoding="utf-8") as stream:
            stream.write("# hand-written strands, centimetres\n" + "\n".join(lines) + "\n")
        # Every strand a guide: the regrown hair lies on the input.
        self.hf("fit", "hand.obj", "--scale", "0.01", "--guides", str(len(roots)), "--out", "hand.json",
                "--report", "r.json")
        report = load(self.path("r.json"))
        self.check_distances(report, len(roots))
        check(report["input"]["strands"] == len(roots), f"input {report['input']}, expected {len(roots)} strands")
        check(report["curves"]["curl"] == 0, f"straight strands fitted as curls: {report['curves']}")
        # Fewer guides: each input strand belongs to exactly one guide.
        self.hf("fit", "hand.obj", "--scale", "0.01", "--guides", "12", "--out", "few.json", "--report", "few.json.r.json")
        few = load(self.path("few.json.r.json"))
        members = sum(g["members"] for g in few["guide_strands"])
        check(few["guides"] == 12 and members == len(roots), f"12 guides' members sum to {members}, not {len(roots)}")
        document = load(self.path("hand.json"))
        check(document["head"]["mesh"] == "", "no --head: the built-in mannequin (head.mesh empty)")
        check(all(c["type"] == "straight" for c in document["curves"]), "every curve straight")
        # The guide curves keep the strands' points, now in metres.
        for curve in document["curves"]:
            root = curve["points"][0]
            gap = min(math.dist(root, r) for r in roots)
            check(gap < 1e-3, f"a curve's root lies {gap * 1e3:.1f} mm from every hand-written root")

    # --base keeps a document's settings and head (its relative head path resolved against its
    # own folder, written relative to the fitted document's) and drops its curves and edits.
    def base(self):
        os.makedirs(self.path("styles"))
        os.makedirs(self.path("fitted"))
        self.hf("head", "--out", "styles/head.obj")
        base = load(os.path.join(self.styles, "fig13_cut.json"))
        check(len(base["edits"]) == 1, "fig13_cut.json has one edit")
        base["head"]["mesh"] = "head.obj"
        base["grid"]["cell"] = 0.01
        with open(self.path("styles/base.json"), "w", encoding="utf-8") as stream:
            json.dump(base, stream)
        self.hf("generate", os.path.join(self.styles, "fig14_five_straight.json"), "--wisps", "12", "--strands", "4",
                "--out", "hair.vtp")
        self.hf("fit", "hair.vtp", "--base", "styles/base.json", "--guides", "12", "--out", "fitted/doc.json",
                "--report", "fitted/r.json")
        document = load(self.path("fitted/doc.json"))
        check(document["head"]["mesh"] == "../styles/head.obj", f"head.mesh {document['head']['mesh']!r}")
        check(document["grid"]["cell"] == 0.01, f"grid {document['grid']}")
        check(document["edits"] == [] and len(document["curves"]) == 12, "the base's edits dropped, 12 curves")
        self.check_distances(load(self.path("fitted/r.json")), 12)
        self.hf("generate", "fitted/doc.json")

    # Layer 0 is the constrained nodes of the report, the layers together are the reached nodes,
    # and the field after layer 0 is nonzero only at constrained nodes.
    def layers(self):
        style = os.path.join(self.styles, "fig14_five_straight.json")
        self.hf("generate", style, "--wisps", "4", "--strands", "2", "--report", "report.json")
        grid = load(self.path("report.json"))["grid"]
        self.hf("layers", style, "--out", "layers.json", "layers.csv", "after0.vti", "--after", "0")
        layers = load(self.path("layers.json"))
        table = layers["layers"]
        check(table[0]["nodes"] == grid["constrained"], f"layer 0 {table[0]['nodes']}, constrained {grid['constrained']}")
        total = sum(layer["nodes"] for layer in table)
        check(total == grid["reached"], f"layers sum to {total} nodes, reached {grid['reached']}")
        check([layer["layer"] for layer in table] == list(range(len(table))), "layers numbered 0, 1, ...")
        sigma = layers["sigma"]
        for k in range(1, len(table)):
            # Equation (1): a node of layer k is at most σ times its strongest layer k - 1 neighbour.
            check(table[k]["max"] <= sigma * table[k - 1]["max"] + 1e-6, f"layer {k} max above σ times layer {k - 1}")
        with open(self.path("layers.csv"), encoding="utf-8") as stream:
            rows = stream.read().splitlines()
        check(rows[0] == "layer,nodes,mean,min,max" and len(rows) == len(table) + 1, "csv: header and one row per layer")
        check(rows[1].split(",")[1] == str(grid["constrained"]), f"csv layer 0: {rows[1]}")
        arrays = vti_arrays(self.path("after0.vti"))
        constrained = arrays["constrained"]
        nonzero = [i for i, m in enumerate(arrays["magnitude"]) if m != 0.0]
        check(len(nonzero) > 0 and all(constrained[i] == 1 for i in nonzero), "after layer 0: a free node is nonzero")
        check(sum(h == 0 for h in arrays["hops"]) == grid["constrained"], "after layer 0: hops 0 at constrained nodes")
        check(all(h in (0, -1, -2) for h in arrays["hops"]), "after layer 0: later layers are unreached (-1)")
        out = self.hf("layers", style)
        check(out.stdout.splitlines()[0].split()[0] == "layer" and len(out.stdout.splitlines()) == len(table) + 1,
              "the printed table: a header and one line per layer")


def vti_arrays(path):
    """The magnitude, constrained and hops arrays of a .vti hairflow wrote (inline binary, UInt64 header)."""
    kinds = {"Float32": "f", "UInt8": "B", "Int32": "i"}
    arrays = {}
    with open(path, encoding="ascii") as stream:
        lines = stream.read().splitlines()
    for i, line in enumerate(lines):
        if "<DataArray" not in line or 'Name="' not in line:
            continue
        name = line.split('Name="')[1].split('"')[0]
        kind = line.split('type="')[1].split('"')[0]
        if name not in ("magnitude", "constrained", "hops"):
            continue
        raw = base64.b64decode(lines[i + 1].strip())
        size = struct.unpack("<Q", raw[:8])[0]
        code = kinds[kind]
        arrays[name] = struct.unpack("<%d%s" % (size // struct.calcsize(code), code), raw[8:8 + size])
    return arrays


def main(argv):
    if len(argv) != 5:
        print(__doc__, file=sys.stderr)
        return 2
    hairflow, styles, work, case = argv[1:]
    styles = os.path.abspath(styles)
    folder = os.path.join(work, case)
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    try:
        getattr(Case(os.path.abspath(hairflow), styles, folder), case)()
    except CheckFailed as e:
        print(f"{case}: {e}", file=sys.stderr)
        return 1
    print(f"{case}: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
