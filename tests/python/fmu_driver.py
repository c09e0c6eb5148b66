"""Driving the FMU by hand through fmpy's FMU2Slave, with a logger that
keeps the messages (formatted by fmpy's native logger proxy, which applies
printf formatting to them)."""

from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.fmi1 import calloc, free
from fmpy.logging import addLoggerProxy
from ctypes import byref

from fmu_unpacked import KeptLog, Unpacked


class LoggedSlave(KeptLog):
    """One FMU2Slave instance whose log messages are kept in `messages`."""

    def __init__(self, unzip_dir, model_description, name, guid=None, logging_on=False, instantiate=True):
        self.messages = []
        self.variables = {v.name: v for v in model_description.modelVariables}
        self.slave = FMU2Slave(
            guid=guid or model_description.guid,
            unzipDirectory=unzip_dir,
            modelIdentifier=model_description.coSimulation.modelIdentifier,
            instanceName=name,
        )
        # Keep the ctypes objects alive as long as the instance.
        self._logger = fmi2CallbackLoggerTYPE(self._log)
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = self._logger
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(self.callbacks))
        self.logging_on = logging_on
        if instantiate:
            self.instantiate()

    def instantiate(self):
        self.slave.instantiate(callbacks=self.callbacks, loggingOn=self.logging_on)

    def _log(self, component, instance_name, status, category, message):
        self.messages.append(message.decode("utf-8"))

    def set(self, values):
        for name, value in values.items():
            if self.variables[name].type == "Integer":
                self.slave.setInteger([self.vr(name)], [int(value)])
            else:
                self.slave.setReal([self.vr(name)], [float(value)])

    def initialize(self, parameters=None):
        self.set(parameters or {})
        self.slave.setupExperiment(startTime=0.0)
        self.slave.enterInitializationMode()
        self.slave.exitInitializationMode()

    def get(self, names):
        return self.slave.getReal([self.vr(n) for n in names])

    def free(self):
        self.slave.freeInstance()


class UnpackedFmu(Unpacked):
    """The FMI 2.0 FMU extracted once; `slave` instantiates it."""

    def slave(self, name, **kwargs):
        return LoggedSlave(self.directory, self.model_description, name, **kwargs)
