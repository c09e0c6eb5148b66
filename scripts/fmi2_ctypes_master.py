#!/usr/bin/env python3
"""A minimal FMI 2.0 co-simulation master on ctypes and the standard library
alone (Python 3.5+, nothing to install), so that the FMU can be run by a
system's own Python: scripts/check-debian11.sh runs it inside a Debian 11
root and on the host and compares the outputs.

    python3 scripts/fmi2_ctypes_master.py FMU OUT.txt --stop 0.05 --step 2e-5 \\
        --set unbalance.mass=0 --read resonator1.ay,pedestal1.ay

unpacks FMU, loads binaries/linux64/<modelIdentifier>.so, instantiates it
with a logger callback, sets up the experiment, sets the --set parameters,
enters and exits initialization, calls fmi2DoStep from 0 to --stop and
writes one row per communication point to OUT.txt: the time and the --read
outputs, each as float.hex (exact, so two runs compare bit for bit). It
prints the row count, the last row, each output's largest magnitude and a
SHA-256 of OUT.txt. Any status
other than fmi2OK fails the run.
"""

import argparse
import ctypes
import hashlib
import os
import platform
import shutil
import sys
import tempfile
import xml.etree.ElementTree as ElementTree
import zipfile

fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending = range(6)
STATUS = ["fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending"]
fmi2CoSimulation = 1

# The logger is variadic in C; the fixed arguments are all a master needs
# (the message is printed with its printf placeholders unexpanded).
LOGGER = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int,
                          ctypes.c_char_p, ctypes.c_char_p)
ALLOCATE = ctypes.CFUNCTYPE(ctypes.c_void_p, ctypes.c_size_t, ctypes.c_size_t)
FREE = ctypes.CFUNCTYPE(None, ctypes.c_void_p)
STEP_FINISHED = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_int)


class CallbackFunctions(ctypes.Structure):
    _fields_ = [("logger", LOGGER), ("allocateMemory", ALLOCATE), ("freeMemory", FREE),
                ("stepFinished", STEP_FINISHED), ("componentEnvironment", ctypes.c_void_p)]


def log_message(environment, instance, status, category, message):
    print("[%s] %s %s: %s" % (STATUS[status] if 0 <= status < 6 else status,
                              (instance or b"").decode(), (category or b"").decode(),
                              (message or b"").decode(errors="replace")), file=sys.stderr)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("fmu")
    parser.add_argument("out")
    parser.add_argument("--stop", type=float, required=True)
    parser.add_argument("--step", type=float, required=True)
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE")
    parser.add_argument("--read", required=True, metavar="NAME,NAME")
    args = parser.parse_args()

    work = tempfile.mkdtemp(prefix="fmi2-ctypes-")
    try:
        with zipfile.ZipFile(args.fmu) as archive:
            archive.extractall(work)
        root = ElementTree.parse(os.path.join(work, "modelDescription.xml")).getroot()
        guid = root.get("guid")
        identifier = root.find("CoSimulation").get("modelIdentifier")
        references = {}
        for variable in root.iter("ScalarVariable"):
            if variable.find("Real") is not None:
                references[variable.get("name")] = int(variable.get("valueReference"))
        library_path = os.path.join(work, "binaries", "linux64", identifier + ".so")
        library = ctypes.CDLL(library_path)
        run(library, identifier, guid, references, work, args)
    finally:
        shutil.rmtree(work, ignore_errors=True)


def run(library, identifier, guid, references, work, args):
    def check(status, call):
        if status != fmi2OK:
            raise SystemExit("%s returned %s" % (call, STATUS[status] if 0 <= status < 6 else status))

    library.fmi2GetVersion.restype = ctypes.c_char_p
    library.fmi2Instantiate.restype = ctypes.c_void_p
    library.fmi2Instantiate.argtypes = [ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p,
                                        ctypes.c_char_p, ctypes.POINTER(CallbackFunctions),
                                        ctypes.c_int, ctypes.c_int]
    library.fmi2SetupExperiment.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_double,
                                            ctypes.c_double, ctypes.c_int, ctypes.c_double]
    for name in ["fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate"]:
        getattr(library, name).argtypes = [ctypes.c_void_p]
    library.fmi2FreeInstance.argtypes = [ctypes.c_void_p]
    library.fmi2FreeInstance.restype = None
    real_array = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_uint), ctypes.c_size_t,
                  ctypes.POINTER(ctypes.c_double)]
    library.fmi2SetReal.argtypes = real_array
    library.fmi2GetReal.argtypes = real_array
    library.fmi2DoStep.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]

    libc = ctypes.CDLL(None)
    libc.calloc.restype = ctypes.c_void_p
    libc.calloc.argtypes = [ctypes.c_size_t, ctypes.c_size_t]
    libc.free.argtypes = [ctypes.c_void_p]
    callbacks = CallbackFunctions(LOGGER(log_message),
                                  ALLOCATE(lambda n, size: libc.calloc(n, size)),
                                  FREE(lambda pointer: libc.free(pointer)),
                                  STEP_FINISHED(), None)

    print("%s: fmi2GetVersion %s, Python %s, %s %s" % (
        identifier, library.fmi2GetVersion().decode(), platform.python_version(),
        *platform.libc_ver()))
    resources = "file://" + os.path.join(work, "resources")
    component = library.fmi2Instantiate(b"ctypes", fmi2CoSimulation, guid.encode(),
                                        resources.encode(), ctypes.byref(callbacks), 0, 0)
    if not component:
        raise SystemExit("fmi2Instantiate returned NULL")
    try:
        check(library.fmi2SetupExperiment(component, 0, 0.0, 0.0, 1, args.stop),
              "fmi2SetupExperiment")
        for assignment in args.set:
            name, value = assignment.split("=", 1)
            vr = (ctypes.c_uint * 1)(references[name])
            check(library.fmi2SetReal(component, vr, 1, (ctypes.c_double * 1)(float(value))),
                  "fmi2SetReal(%s)" % name)
        check(library.fmi2EnterInitializationMode(component), "fmi2EnterInitializationMode")
        check(library.fmi2ExitInitializationMode(component), "fmi2ExitInitializationMode")
        names = args.read.split(",")
        vrs = (ctypes.c_uint * len(names))(*[references[n] for n in names])
        values = (ctypes.c_double * len(names))()

        rows = []

        def record(time):
            check(library.fmi2GetReal(component, vrs, len(names), values), "fmi2GetReal")
            rows.append(" ".join(float(x).hex() for x in [time] + list(values)))

        steps = int(round(args.stop / args.step))
        record(0.0)
        for k in range(steps):
            time = k * args.step
            check(library.fmi2DoStep(component, time, args.step, 1), "fmi2DoStep(%r)" % time)
            record((k + 1) * args.step)
        check(library.fmi2Terminate(component), "fmi2Terminate")
    finally:
        library.fmi2FreeInstance(component)

    text = "time " + " ".join(names) + "\n" + "\n".join(rows) + "\n"
    with open(args.out, "w") as out:
        out.write(text)
    table = [[float.fromhex(x) for x in row.split()] for row in rows]
    print("%d rows, last: %s" % (len(rows), ", ".join(
        "%s = %r" % (n, v) for n, v in zip(["time"] + names, table[-1]))))
    print("largest magnitude: %s" % ", ".join(
        "%s %r" % (n, max(abs(row[1 + i]) for row in table)) for i, n in enumerate(names)))
    print("sha256 %s" % hashlib.sha256(text.encode()).hexdigest())


if __name__ == "__main__":
    main()
