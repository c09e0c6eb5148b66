"""Builds the run-up system of RunUp.ssp as a container FMU with fmpy's
container support (fmpy.container_fmu): the two FMUs of the package, its
connections and its parameter set, read from the package's
SystemStructure.ssd, so that the SSP and the container are one system.

    python examples/runup/container.py target/fmu/RunUp.ssp target/fmu/RunUp.fmu [step_size]

The container steps its components with a fixed internal step (the
container's communication step must be a multiple of it) and exposes the
drive's and the bearing's outputs, the bearing's inputs (to see what it
was given) and the bound parameters with their start values.
"""

import sys
import tempfile
import zipfile
from pathlib import Path

import attrs
from fmpy import read_model_description
from fmpy.container_fmu import Configuration
from fmpy.container_fmu.cli import create_container_fmu
from fmpy.container_fmu.config import Component, Connection
from fmpy.model_description import (CoSimulation, DefaultExperiment, ModelDescription, ModelVariable,
                                    Unknown)
from fmpy.ssp.ssd import find_components, read_ssd


def ssp_parameters(ssd):
    """The system-level parameter set of the SSD as {(component, variable): value text}."""
    parameters = {}
    for binding in ssd.system.parameterBindings:
        for parameter_set in binding.parameterValues:
            for p in parameter_set.parameters:
                component, variable = p.name.split('.', 1)
                # Kept as text: the container's configuration wants the
                # start values as the modelDescription.xml spells them.
                parameters[(component, variable)] = p.value
    return parameters


def build_container(ssp_path, output, step_size, workdir):
    """Writes the container FMU `output` and returns its path."""
    workdir = Path(workdir)
    ssd = read_ssd(str(ssp_path))
    with zipfile.ZipFile(ssp_path) as archive:
        archive.extractall(workdir / 'ssp')

    components = {}
    descriptions = {}
    for element in find_components(ssd.system):
        filename = workdir / 'ssp' / element.source
        description = read_model_description(str(filename))
        descriptions[element.name] = {v.name: v for v in description.modelVariables}
        components[element.name] = Component(name=element.name, filename=filename,
                                             modelDescription=description)

    def connector(component, name):
        # fmpy 0.3.32 writes a connection's type as the component variable
        # has it, and the container reads only the FMI 3 names, so an FMI 2
        # "Real" is passed as "Float64" (only type and value reference are
        # written).
        v = descriptions[component][name]
        return attrs.evolve(v, type='Float64') if v.type == 'Real' else v

    connections = []
    for c in ssd.system.connections:
        connections.append(Connection(
            startElement=components[c.startElement],
            startConnectors=[connector(c.startElement, c.startConnector)],
            endElement=components[c.endElement],
            endConnectors=[connector(c.endElement, c.endConnector)]))

    # The container reserves value reference 0 for the independent
    # variable time and serves the mapped variables from 1 on.
    variables = [ModelVariable(name='time', valueReference=0, type='Real', causality='independent',
                               variability='continuous', description='Simulation time')]
    mappings = {}

    def expose(component, name, causality, start=None):
        v = descriptions[component][name]
        exposed = ModelVariable(
            name=f'{component}.{name}', valueReference=len(variables), type=v.type,
            causality=causality,
            variability='fixed' if causality == 'parameter' else v.variability,
            initial='exact' if causality == 'parameter' else 'calculated',
            start=start, unit=None, description=v.description)
        variables.append(exposed)
        mappings[exposed] = [(components[component], v)]

    for (component, name), value in ssp_parameters(ssd).items():
        expose(component, name, 'parameter', start=value)
    for component, table in descriptions.items():
        for name, v in table.items():
            if v.causality == 'output':
                expose(component, name, 'output')
    for c in ssd.system.connections:
        expose(c.endElement, c.endConnector, 'output')

    description = ModelDescription(
        fmiVersion='2.0', modelName='RunUp', instantiationToken='{7b1e4c52-5f0a-4c1e-9d6a-52756e557031}',
        description='RunUp.ssp as a container FMU', generationTool='examples/runup/container.py',
        coSimulation=CoSimulation(modelIdentifier='container_fmu', fixedInternalStepSize=step_size),
        defaultExperiment=DefaultExperiment(startTime='0', stopTime='5', stepSize=str(step_size)),
        modelVariables=variables)
    outputs = [Unknown(index=i + 1, variable=v) for i, v in enumerate(variables) if v.causality == 'output']
    description.outputs = outputs
    description.initialUnknowns = outputs

    configuration = Configuration(parallelDoStep=False, modelDescription=description,
                                  components=list(components.values()), connections=connections,
                                  variableMappings=mappings)
    create_container_fmu(configuration, workdir / 'container', Path(output))
    return Path(output)


if __name__ == '__main__':
    ssp, out = sys.argv[1], sys.argv[2]
    step = float(sys.argv[3]) if len(sys.argv) > 3 else 1e-4
    with tempfile.TemporaryDirectory() as tmp:
        (Path(tmp) / 'container').mkdir()
        print(build_container(ssp, out, step, tmp))
