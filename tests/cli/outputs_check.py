# SPDX-License-Identifier: GPL-3.0-or-later
"""`hairflow generate` never clobbers the wrong thing (issue 8 §7), as a user runs it.

    outputs_check.py HAIRFLOW STYLES_DIR WORK_DIR CASE

CASE is one of: refused_targets, report, before_work, all_or_nothing, kill. Each runs the
command line in a fresh WORK_DIR/CASE folder and exits 0 when every check passes, 1 otherwise.
The timeouts only guard against hangs; nothing here depends on how fast anything runs.
"""

import json
import os
import resource
import shutil
import signal
import stat
import subprocess
import sys
import time

HANG_GUARD_SECONDS = 600


class CheckFailed(Exception):
    pass


def check(condition, message):
    if not condition:
        raise CheckFailed(message)


def run(command, **kwargs):
    return subprocess.run(command, capture_output=True, text=True, timeout=HANG_GUARD_SECONDS,
                          **kwargs)


def expect_error(result, line):
    """Status 1 and exactly `line` as the one line on stderr."""
    check(result.returncode == 1, f"status {result.returncode}, stderr {result.stderr!r}")
    check(result.stderr == line + "\n", f"stderr {result.stderr!r}, expected {line!r}")


def temporaries(folder):
    return sorted(name for name in os.listdir(folder) if ".tmp-" in name)


def read(path):
    with open(path, "rb") as stream:
        return stream.read()


def write(path, data=b"old"):
    with open(path, "wb") as stream:
        stream.write(data)


class Case:
    def __init__(self, hairflow, styles, folder):
        self.hairflow = hairflow
        self.small = [os.path.join(styles, "fig14_five_straight.json"), "--wisps", "4", "--strands", "2"]
        self.large = [os.path.join(styles, "fig10_straight.json")]
        self.folder = folder

    def path(self, name):
        return os.path.join(self.folder, name)

    def generate(self, document, *args, **kwargs):
        return run([self.hairflow, "generate", *document, *args], **kwargs)

    # Symbolic links, FIFOs and read-only files are refused in one line, before any work.
    def refused_targets(self):
        write(self.path("real.vtp"), b"real")
        os.symlink(self.path("real.vtp"), self.path("link.vtp"))
        os.mkfifo(self.path("pipe.obj"))
        write(self.path("frozen.hair"))
        os.chmod(self.path("frozen.hair"), 0o444)
        for name, reason in (("link.vtp", "is a symbolic link (not replaced)"),
                             ("pipe.obj", "is a FIFO (not replaced)"),
                             ("frozen.hair", "is read-only (not replaced)")):
            expect_error(self.generate(self.small, "--out", self.path(name)),
                         f"hairflow: {self.path(name)}: {reason}")
        check(read(self.path("real.vtp")) == b"real", "the link's target changed")
        check(os.path.islink(self.path("link.vtp")), "the link was replaced")
        check(stat.S_ISFIFO(os.lstat(self.path("pipe.obj")).st_mode), "the FIFO was replaced")
        check(read(self.path("frozen.hair")) == b"old", "the read-only file changed")
        check(not temporaries(self.folder), f"temporaries left: {temporaries(self.folder)}")

    # --report: .json only (so never /dev/null), refused special targets, '-' for stdout.
    def report(self):
        expect_error(self.generate(self.small, "--report", self.path("r.txt")),
                     f"hairflow: {self.path('r.txt')}: the report is JSON: give a .json file name, "
                     "or - for standard output")
        expect_error(self.generate(self.small, "--report", "/dev/null"),
                     "hairflow: /dev/null: the report is JSON: give a .json file name, or - for "
                     "standard output")
        os.symlink("/dev/null", self.path("null.json"))
        expect_error(self.generate(self.small, "--report", self.path("null.json")),
                     f"hairflow: {self.path('null.json')}: is a symbolic link (not replaced)")
        check(stat.S_ISCHR(os.stat("/dev/null").st_mode), "/dev/null is no longer a device")
        shutil.copy(self.small[0], self.path("doc.json"))
        expect_error(self.generate([self.path("doc.json"), *self.small[1:]], "--report",
                                   self.path("./doc.json")),
                     f"hairflow: {self.path('./doc.json')}: is the document itself (not replaced "
                     "by the report)")
        check(read(self.path("doc.json")) == read(self.small[0]), "the document was replaced")
        result = self.generate(self.small, "--report", "-", "--out", self.path("s.vtp"))
        check(result.returncode == 0, f"--report -: status {result.returncode}: {result.stderr}")
        report = json.loads(result.stdout)  # nothing but the report on stdout
        check(report["strands"] == 8, f"report: {report}")
        check("4 wisps, 8 strands" in result.stderr, f"summary not on stderr: {result.stderr!r}")
        check(not os.path.exists(self.path("-")), "a file named '-' was written")

    # Every --out and --report is checked before the document is even read.
    def before_work(self):
        missing = os.path.join(self.folder, "no", "such", "x.vtp")
        result = self.generate([self.path("no_such_document.json")], "--out", self.path("ok.vtp"),
                               "--out", missing)
        expect_error(result, f"hairflow: {missing}: folder {os.path.dirname(missing)} does not exist")
        result = self.generate([self.path("no_such_document.json")], "--out", self.path("ok.vtp"),
                               "--out", self.path("x.ply"))
        check("unknown output format '.ply'" in result.stderr, result.stderr)
        result = self.generate(self.small, "--out", "a\x01b\x7f.xyz")
        expect_error(result, "hairflow: a\\x01b\\x7f.xyz: unknown output format '.xyz' (expected "
                     ".vtp, .obj, .hair, .usda or .vti)")
        result = self.generate(self.small, "--out", self.path("a.vtp"), self.path("./a.vtp"))
        expect_error(result, f"hairflow: {self.path('./a.vtp')}: given twice to --out")
        check(not os.path.exists(self.path("ok.vtp")) and not os.path.exists(self.path("a.vtp")),
              "an output was written although a later one was refused")

    # A failure while writing the second output leaves the first as it was: every output goes to
    # its temporary first. The failure is the file-size limit (it binds root too).
    def all_or_nothing(self):
        write(self.path("s.vtp"))
        write(self.path("f.vti"))

        def limit_file_size():
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # EFBIG instead of the signal
            resource.setrlimit(resource.RLIMIT_FSIZE, (256 * 1024, resource.RLIM_INFINITY))

        result = self.generate(self.small, "--out", self.path("s.vtp"), self.path("f.vti"),
                               preexec_fn=limit_file_size)
        expect_error(result, f"hairflow: {self.path('f.vti')}: write failed: File too large")
        check(read(self.path("s.vtp")) == b"old", "s.vtp was replaced although f.vti failed")
        check(read(self.path("f.vti")) == b"old", "f.vti changed")
        check(not temporaries(self.folder), f"temporaries left: {temporaries(self.folder)}")
        # Without the limit both are written (the limit really was what failed).
        result = self.generate(self.small, "--out", self.path("s.vtp"), self.path("f.vti"))
        check(result.returncode == 0, result.stderr)
        check(os.path.getsize(self.path("f.vti")) > 256 * 1024, "f.vti fits the limit: no test")

    # SIGTERM while the outputs are being written: no temporary is left and every previous file
    # is intact. The process is frozen (SIGSTOP) as soon as a temporary appears; if it had
    # already replaced a file by then, the attempt does not count and is repeated.
    def kill(self):
        names = ["big.vtp", "big.obj", "big.usda", "big.hair"]
        for attempt in range(1, 6):
            for name in names:
                write(self.path(name))
            process = subprocess.Popen([self.hairflow, "generate", *self.large, "--out",
                                        *[self.path(n) for n in names]],
                                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
            seen = []
            while process.poll() is None and not seen:
                seen = temporaries(self.folder)
                if not seen:
                    time.sleep(0.002)
            if process.poll() is not None:
                print(f"attempt {attempt}: finished before a temporary was seen")
                continue
            process.send_signal(signal.SIGSTOP)
            frozen = temporaries(self.folder)
            untouched = all(read(self.path(n)) == b"old" for n in names)
            process.send_signal(signal.SIGTERM)
            process.send_signal(signal.SIGCONT)
            _, stderr = process.communicate(timeout=HANG_GUARD_SECONDS)
            if not frozen or not untouched:
                print(f"attempt {attempt}: stopped after the outputs were replaced")
                continue
            check(process.returncode == -signal.SIGTERM,
                  f"status {process.returncode}, expected death by SIGTERM; stderr {stderr!r}")
            check(not temporaries(self.folder), f"temporaries left: {temporaries(self.folder)}")
            for name in names:
                check(read(self.path(name)) == b"old", f"{name} changed")
            print(f"attempt {attempt}: SIGTERM with {frozen} on disk; all removed, old files intact")
            return
        raise CheckFailed("never caught the command while it was writing (5 attempts)")


def main(argv):
    if len(argv) != 5:
        print(__doc__)
        return 2
    hairflow, styles, work, case = argv[1:]
    folder = os.path.join(work, case)
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    runner = Case(hairflow, styles, folder)
    if not hasattr(runner, case) or case.startswith("_"):
        print(__doc__)
        return 2
    try:
        getattr(runner, case)()
    except CheckFailed as failure:
        print(f"FAIL: {failure}")
        return 1
    print("ok")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
