# SPDX-License-Identifier: GPL-3.0-or-later
"""`hairflow generate --field-method` (issue 11 §3), as a user runs it.

    field_method_check.py HAIRFLOW DOCUMENT WORK_DIR

Generates DOCUMENT with each method, writing the field (.vti) and the report, and checks that
the Laplace run reports its solve and writes a different field than the propagation run.
Exits 0 when every check passes, 1 otherwise.
"""

import json
import os
import subprocess
import sys

HANG_GUARD_SECONDS = 600


def main(argv):
    if len(argv) != 4:
        print(__doc__)
        return 2
    hairflow, document, work = argv[1:]
    os.makedirs(work, exist_ok=True)
    reports, fields = {}, {}
    for method in ("propagation", "laplace"):
        vti = os.path.join(work, f"{method}.vti")
        report = os.path.join(work, f"{method}.json")
        result = subprocess.run([hairflow, "generate", document, "--wisps", "12", "--strands", "3",
                                 "--field-method", method, "-o", vti, "--report", report],
                                capture_output=True, text=True, timeout=HANG_GUARD_SECONDS)
        if result.returncode != 0:
            print(f"FAIL: --field-method {method}: status {result.returncode}: {result.stderr}")
            return 1
        with open(report) as stream:
            reports[method] = json.load(stream)
        with open(vti, "rb") as stream:
            fields[method] = stream.read()
    failures = []
    if reports["propagation"]["field"] != {"method": "propagation"} or "laplace" in reports["propagation"]:
        failures.append(f"propagation report: field {reports['propagation']['field']}")
    laplace = reports["laplace"]
    if laplace["field"] != {"method": "laplace"}:
        failures.append(f"laplace report: field {laplace['field']}")
    solve = laplace.get("laplace", {})
    if sorted(solve) != ["converged", "iterations", "residual", "seconds", "unknowns"]:
        failures.append(f"laplace report: laplace {solve}")
    elif not (solve["iterations"] > 0 and solve["converged"] and 0.0 <= solve["residual"] <= 1e-6):
        failures.append(f"laplace report: laplace {solve}")
    elif solve["unknowns"] != laplace["grid"]["reached"] - laplace["grid"]["constrained"]:
        failures.append(f"laplace report: {solve['unknowns']} unknowns, grid {laplace['grid']}")
    if fields["propagation"] == fields["laplace"]:
        failures.append("the two .vti files are the same")
    if len(fields["propagation"]) != len(fields["laplace"]):
        failures.append("the two .vti files differ in size (same grid, same arrays expected)")
    for failure in failures:
        print(f"FAIL: {failure}")
    if not failures:
        print(f"ok: laplace {solve}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
