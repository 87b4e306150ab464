"""One process-wide log capture for every test that drives an FMU.

fmpy's native logger proxy (addLoggerProxy) does the printf formatting of the FMU's variadic
logger calls and forwards the finished text to ONE Python callable, kept in a global: the last
registered one. So every test module shares this single callback struct (registered once, when
this module is first imported) and tells messages apart by instance name; FMUs instantiated
with fmpy's default callbacks log here too.
"""

from ctypes import byref

from fmpy import calloc, free
from fmpy.fmi2 import (
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy


class LogCapture:
    def __init__(self):
        self.records = []  # (instance name, status, category, message)
        # Kept as attributes: ctypes callbacks must outlive every call the FMU makes.
        self._logger = fmi2CallbackLoggerTYPE(self._log)
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = self._logger
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(self.callbacks))

    def _log(self, env, instance_name, status, category, message):
        self.records.append(
            (
                instance_name.decode("utf-8", "replace") if instance_name else None,
                status,
                category.decode("utf-8", "replace") if category else None,
                message.decode("utf-8", "replace") if message else None,
            )
        )

    def of(self, instance_name):
        return [r for r in self.records if r[0] == instance_name]

    def errors_of(self, instance_name):
        # fmi2Error = 3, fmi2Fatal = 4
        return [r for r in self.of(instance_name) if r[1] >= 3]


LOG = LogCapture()
