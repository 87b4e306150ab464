"""The FMI 2.0 C API of the packaged FMUs through ctypes, without fmpy in between.

fmpy checks arguments and states itself before it calls the binary; the robustness tests must
reach the binary with exactly the arguments (NULLs included) and in exactly the states they
choose, so they call the exported functions directly.

The logger: the FMU calls the host's variadic `logger(env, instanceName, status, category,
format, ...)` always with format "%s" and the message as the single vararg. On x86-64 SysV a
variadic call passes its arguments like a fixed one (plus %al, which a fixed-argument callee
ignores), so a ctypes callback with six fixed arguments receives the message as its 6th. The
format itself is recorded too: a test checks that it is "%s", which is what makes this valid.
"""

import ctypes
import os
import threading
import xml.etree.ElementTree as ET
import zipfile
from ctypes import (
    CFUNCTYPE,
    POINTER,
    Structure,
    byref,
    c_char_p,
    c_double,
    c_int,
    c_size_t,
    c_uint,
    c_void_p,
)
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = REPO_ROOT / "target" / "fmu"

# fmi2Status
OK, WARNING, DISCARD, ERROR, FATAL, PENDING = range(6)
STATUS_NAMES = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]
CO_SIMULATION = 1

fmi2Component = c_void_p
fmi2FMUstate = c_void_p
fmi2ValueReference = c_uint
fmi2Real = c_double
fmi2Integer = c_int
fmi2Boolean = c_int
fmi2String = c_char_p
fmi2Status = c_int
VR_ARRAY = POINTER(fmi2ValueReference)

LOGGER_TYPE = CFUNCTYPE(None, c_void_p, c_char_p, c_int, c_char_p, c_char_p, c_char_p)
ALLOCATE_TYPE = CFUNCTYPE(c_void_p, c_size_t, c_size_t)
FREE_TYPE = CFUNCTYPE(None, c_void_p)
STEP_FINISHED_TYPE = CFUNCTYPE(None, c_void_p, c_int)


class CallbackFunctions(Structure):
    _fields_ = [
        ("logger", LOGGER_TYPE),
        ("allocateMemory", ALLOCATE_TYPE),
        ("freeMemory", FREE_TYPE),
        ("stepFinished", STEP_FINISHED_TYPE),
        ("componentEnvironment", c_void_p),
    ]


# Every exported fmi2 function: name -> (restype, argtypes).
SIGNATURES = {
    "fmi2GetTypesPlatform": (c_char_p, []),
    "fmi2GetVersion": (c_char_p, []),
    "fmi2SetDebugLogging": (fmi2Status, [fmi2Component, fmi2Boolean, c_size_t, POINTER(c_char_p)]),
    "fmi2Instantiate": (
        fmi2Component,
        [fmi2String, c_int, fmi2String, fmi2String, POINTER(CallbackFunctions), fmi2Boolean,
         fmi2Boolean],
    ),
    "fmi2FreeInstance": (None, [fmi2Component]),
    "fmi2SetupExperiment": (
        fmi2Status,
        [fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real],
    ),
    "fmi2EnterInitializationMode": (fmi2Status, [fmi2Component]),
    "fmi2ExitInitializationMode": (fmi2Status, [fmi2Component]),
    "fmi2Terminate": (fmi2Status, [fmi2Component]),
    "fmi2Reset": (fmi2Status, [fmi2Component]),
    "fmi2GetReal": (fmi2Status, [fmi2Component, VR_ARRAY, c_size_t, POINTER(fmi2Real)]),
    "fmi2GetInteger": (fmi2Status, [fmi2Component, VR_ARRAY, c_size_t, POINTER(fmi2Integer)]),
    "fmi2GetBoolean": (fmi2Status, [fmi2Component, VR_ARRAY, c_size_t, POINTER(fmi2Boolean)]),
    "fmi2GetString": (fmi2Status, [fmi2Component, VR_ARRAY, c_size_t, POINTER(fmi2String)]),
    "fmi2SetReal": (fmi2Status, [fmi2Component, VR_ARRAY, c_size_t, POINTER(fmi2Real)]),
    "fmi2SetInteger": (fmi2Status, [fmi2Component, VR_ARRAY, c_size_t, POINTER(fmi2Integer)]),
    "fmi2SetBoolean": (fmi2Status, [fmi2Component, VR_ARRAY, c_size_t, POINTER(fmi2Boolean)]),
    "fmi2SetString": (fmi2Status, [fmi2Component, VR_ARRAY, c_size_t, POINTER(fmi2String)]),
    "fmi2GetFMUstate": (fmi2Status, [fmi2Component, POINTER(fmi2FMUstate)]),
    "fmi2SetFMUstate": (fmi2Status, [fmi2Component, fmi2FMUstate]),
    "fmi2FreeFMUstate": (fmi2Status, [fmi2Component, POINTER(fmi2FMUstate)]),
    "fmi2SerializedFMUstateSize": (fmi2Status, [fmi2Component, fmi2FMUstate, POINTER(c_size_t)]),
    "fmi2SerializeFMUstate": (fmi2Status, [fmi2Component, fmi2FMUstate, c_void_p, c_size_t]),
    "fmi2DeSerializeFMUstate": (
        fmi2Status,
        [fmi2Component, c_void_p, c_size_t, POINTER(fmi2FMUstate)],
    ),
    "fmi2GetDirectionalDerivative": (
        fmi2Status,
        [fmi2Component, VR_ARRAY, c_size_t, VR_ARRAY, c_size_t, POINTER(fmi2Real),
         POINTER(fmi2Real)],
    ),
    "fmi2SetRealInputDerivatives": (
        fmi2Status,
        [fmi2Component, VR_ARRAY, c_size_t, POINTER(fmi2Integer), POINTER(fmi2Real)],
    ),
    "fmi2GetRealOutputDerivatives": (
        fmi2Status,
        [fmi2Component, VR_ARRAY, c_size_t, POINTER(fmi2Integer), POINTER(fmi2Real)],
    ),
    "fmi2DoStep": (fmi2Status, [fmi2Component, fmi2Real, fmi2Real, fmi2Boolean]),
    "fmi2CancelStep": (fmi2Status, [fmi2Component]),
    "fmi2GetStatus": (fmi2Status, [fmi2Component, c_int, POINTER(c_int)]),
    "fmi2GetRealStatus": (fmi2Status, [fmi2Component, c_int, POINTER(fmi2Real)]),
    "fmi2GetIntegerStatus": (fmi2Status, [fmi2Component, c_int, POINTER(fmi2Integer)]),
    "fmi2GetBooleanStatus": (fmi2Status, [fmi2Component, c_int, POINTER(fmi2Boolean)]),
    "fmi2GetStringStatus": (fmi2Status, [fmi2Component, c_int, POINTER(fmi2String)]),
}


def vr_array(refs):
    return (fmi2ValueReference * len(refs))(*refs)


def real_array(values):
    return (fmi2Real * len(values))(*values)


def int_array(values):
    return (fmi2Integer * len(values))(*values)


class Log:
    """Every logger call of every instance that uses `self.callbacks`, thread-safe."""

    def __init__(self):
        self.records = []  # (instance name, status, category, format, message)
        self._lock = threading.Lock()
        # Kept as attributes: the thunks must outlive every call the FMU makes.
        self._thunk = LOGGER_TYPE(self._log)
        self.callbacks = CallbackFunctions()
        self.callbacks.logger = self._thunk
        # allocateMemory/freeMemory stay NULL: the FMUs declare
        # canNotUseMemoryManagementFunctions and must not call them.

    def _log(self, env, name, status, category, fmt, message):
        record = (
            name.decode("utf-8", "replace") if name else None,
            status,
            category.decode() if category else None,
            fmt.decode() if fmt else None,
            message.decode("utf-8", "replace") if message else None,
        )
        with self._lock:
            self.records.append(record)

    def of(self, name):
        with self._lock:
            return [r for r in self.records if r[0] == name]

    def errors_of(self, name):
        return [r for r in self.of(name) if r[1] >= ERROR]

    def clear(self):
        with self._lock:
            self.records.clear()


def extract(model, target_dir):
    """Unzips target/fmu/<model>.fmu into target_dir; returns the directory."""
    fmu = FMU_DIR / f"{model}.fmu"
    if not fmu.is_file():
        raise FileNotFoundError(
            f"{fmu} does not exist: build it first with "
            "`cargo run --release -p fmu-build -- package`"
        )
    target = Path(target_dir)
    with zipfile.ZipFile(fmu) as archive:
        archive.extractall(target)
    return target


class Model:
    """The modelDescription.xml facts the tests use, plus the loaded binary."""

    def __init__(self, unzip_dir, library_path=None):
        self.dir = Path(unzip_dir)
        root = ET.parse(self.dir / "modelDescription.xml").getroot()
        self.guid = root.get("guid")
        cs = root.find("CoSimulation")
        self.identifier = cs.get("modelIdentifier")
        self.can_interpolate_inputs = cs.get("canInterpolateInputs") == "true"
        self.max_output_derivative_order = int(cs.get("maxOutputDerivativeOrder", "0"))
        self.variables = {}  # name -> (vr, type, causality, variability)
        for sv in root.find("ModelVariables"):
            kind = next(child.tag for child in sv
                        if child.tag in ("Real", "Integer", "Enumeration", "Boolean", "String"))
            self.variables[sv.get("name")] = (
                int(sv.get("valueReference")),
                kind,
                sv.get("causality"),
                sv.get("variability"),
            )
        self.resource_uri = (self.dir / "resources").resolve().as_uri()
        self.library_path = library_path or (
            self.dir / "binaries" / "linux64" / f"{self.identifier}.so")
        self.lib = load_library(self.library_path)

    def vr(self, name):
        return self.variables[name][0]

    def names(self, causality=None, kind=None):
        return [
            n
            for n, (_, t, c, _) in self.variables.items()
            if (causality is None or c == causality) and (kind is None or t == kind)
        ]


def load_library(path):
    lib = ctypes.CDLL(str(path))
    for name, (restype, argtypes) in SIGNATURES.items():
        function = getattr(lib, name)
        function.restype = restype
        function.argtypes = argtypes
    return lib


class Instance:
    """One fmi2Component with small conveniences; every call returns the raw fmi2Status."""

    def __init__(self, model, log, name, logging_on=False):
        self.model = model
        self.lib = model.lib
        self.log = log
        self.name = name
        self.time = 0.0
        self.c = self.lib.fmi2Instantiate(
            name.encode(),
            CO_SIMULATION,
            model.guid.encode(),
            model.resource_uri.encode(),
            byref(log.callbacks),
            0,
            1 if logging_on else 0,
        )
        if not self.c:
            raise RuntimeError(f"fmi2Instantiate returned NULL: {log.of(name)}")

    def free(self):
        if self.c:
            self.lib.fmi2FreeInstance(self.c)
            self.c = None

    def setup(self, start=0.0, stop=None):
        self.time = start
        return self.lib.fmi2SetupExperiment(
            self.c, 0, 0.0, start, 0 if stop is None else 1, 0.0 if stop is None else stop
        )

    def set(self, values):
        """Sets name -> value with the call that matches each variable's type; returns the
        worst status."""
        worst = OK
        for name, value in values.items():
            vr, kind, _, _ = self.model.variables[name]
            # Enumerations are set as Integers (FMI 2.0 2.1.7).
            if kind in ("Integer", "Enumeration"):
                status = self.lib.fmi2SetInteger(self.c, vr_array([vr]), 1, int_array([value]))
            elif kind == "Boolean":
                flag = (fmi2Boolean * 1)(1 if value else 0)
                status = self.lib.fmi2SetBoolean(self.c, vr_array([vr]), 1, flag)
            else:
                status = self.lib.fmi2SetReal(self.c, vr_array([vr]), 1, real_array([value]))
            worst = max(worst, status)
        return worst

    def get_reals(self, names):
        refs = [self.model.vr(n) for n in names]
        out = (fmi2Real * len(refs))()
        status = self.lib.fmi2GetReal(self.c, vr_array(refs), len(refs), out)
        if status != OK:
            raise RuntimeError(
                f"fmi2GetReal: {STATUS_NAMES[status]}: {self.log.errors_of(self.name)}")
        return list(out)

    def start(self, values=None, stop=None):
        """instantiated -> stepComplete with `values` set in instantiated."""
        assert self.setup(0.0, stop) == OK
        assert self.set(values or {}) == OK, self.log.errors_of(self.name)
        assert self.lib.fmi2EnterInitializationMode(self.c) == OK
        status = self.lib.fmi2ExitInitializationMode(self.c)
        assert status == OK, self.log.errors_of(self.name)
        return self

    def step(self, h):
        status = self.lib.fmi2DoStep(self.c, self.time, h, 1)
        if status == OK:
            self.time += h
        return status

    def get_state(self):
        state = fmi2FMUstate()
        status = self.lib.fmi2GetFMUstate(self.c, byref(state))
        assert status == OK, self.log.errors_of(self.name)
        return state

    def free_state(self, state):
        assert self.lib.fmi2FreeFMUstate(self.c, byref(state)) == OK
        assert not state.value

    def serialize(self, state):
        size = c_size_t()
        assert self.lib.fmi2SerializedFMUstateSize(self.c, state, byref(size)) == OK
        buffer = (ctypes.c_char * size.value)()
        assert self.lib.fmi2SerializeFMUstate(self.c, state, buffer, size.value) == OK
        return bytes(buffer)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.free()


def rss_kib():
    """Resident set size of this process in KiB (/proc/self/statm, 2nd field, in pages)."""
    with open("/proc/self/statm") as statm:
        pages = int(statm.read().split()[1])
    return pages * os.sysconf("SC_PAGE_SIZE") // 1024


def proc_status_kib(field):
    """A field of /proc/self/status in KiB, e.g. VmHWM (peak resident) or VmPeak (peak virtual)."""
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith(field + ":"):
                return int(line.split()[1])
    raise KeyError(field)
