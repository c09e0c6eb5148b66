"""Driving the FMI 3.0 FMU by hand through fmpy's FMU3Slave and FMU3Model,
with a logger that keeps the messages (FMI 3.0's logger formats nothing)."""

from fmpy.fmi3 import FMU3Model, FMU3Slave

from fmu_unpacked import KeptLog, Unpacked


class Logged(KeptLog):
    """One instance (Co-Simulation or Model Exchange) whose log messages
    are kept in `messages`."""

    def __init__(self, unzip_dir, model_description, name, model_exchange=False, token=None,
                 logging_on=False, instantiate=True):
        self.messages = []
        self.variables = {v.name: v for v in model_description.modelVariables}
        kind = FMU3Model if model_exchange else FMU3Slave
        interface = model_description.modelExchange if model_exchange else model_description.coSimulation
        self.fmu = kind(
            guid=token or model_description.instantiationToken,
            unzipDirectory=unzip_dir,
            modelIdentifier=interface.modelIdentifier,
            instanceName=name,
        )
        self.logging_on = logging_on
        if instantiate:
            self.instantiate()

    def instantiate(self, **kwargs):
        self.fmu.instantiate(loggingOn=self.logging_on, logMessage=self._log, **kwargs)

    def _log(self, environment, status, category, message):
        self.messages.append(message.decode("utf-8"))

    def set(self, values):
        for name, value in values.items():
            if self.variables[name].type == "Int32":
                self.fmu.setInt32([self.vr(name)], [int(value)])
            else:
                self.fmu.setFloat64([self.vr(name)], [float(value)])

    def initialize(self, parameters=None, start_time=0.0):
        self.set(parameters or {})
        self.fmu.enterInitializationMode(startTime=start_time)
        self.fmu.exitInitializationMode()

    def get(self, names):
        return self.fmu.getFloat64([self.vr(n) for n in names])

    def free(self):
        self.fmu.freeInstance()


class UnpackedFmu3(Unpacked):
    """The FMI 3.0 FMU extracted once; `instance` instantiates it."""

    def instance(self, name, **kwargs):
        return Logged(self.directory, self.model_description, name, **kwargs)
