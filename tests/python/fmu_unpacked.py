"""What the FMI 2.0 and FMI 3.0 drivers (fmu_driver.py, fmu3_driver.py)
share: the FMU extracted once, and an instance's kept log messages and
variable lookups."""

import shutil
import tempfile

from fmpy import extract, read_model_description


class Unpacked:
    """The FMU extracted once into a temporary directory."""

    def __init__(self, fmu_path):
        self.model_description = read_model_description(fmu_path)
        self.directory = extract(fmu_path, tempfile.mkdtemp())

    def outputs(self):
        return [v.name for v in self.model_description.modelVariables if v.causality == "output"]

    def close(self):
        shutil.rmtree(self.directory, ignore_errors=True)


class KeptLog:
    """An instance's log messages, kept in `messages`, and its variables by
    name (set `messages` and `variables` in the constructor)."""

    def logged(self, *needles):
        return any(all(n in m for n in needles) for m in self.messages)

    def vr(self, name):
        return self.variables[name].valueReference
