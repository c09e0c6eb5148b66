"""The FMI 3.0 FMU driven call by call through fmpy's FMU3Slave and
FMU3Model: every call out of state, a NaN or out-of-range value, an
unknown or mistyped value reference and a wrong array size is refused with
fmi3Error and a message naming the variable; FMU states restore bit for
bit, also a state serialized by the 2.0 FMU; instances in threads are
independent."""

import ctypes
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import fmi3Error

from fmu_driver import UnpackedFmu
from fmu3_driver import UnpackedFmu3

PROBES = ["resonator1.ay", "bearing1.Fy", "rotor.y"]


@pytest.fixture
def fmu(fmu3_path):
    unpacked = UnpackedFmu3(fmu3_path)
    yield unpacked
    unpacked.close()


def expect_error(instance, call, *needles):
    with pytest.raises(FMICallException) as raised:
        call()
    assert raised.value.status == fmi3Error
    assert instance.logged(*needles), instance.messages


def run(instance, steps, h=2e-5, t=0.0):
    rows = []
    for _ in range(steps):
        event, terminate, early, last = instance.fmu.doStep(t, h)
        assert (event, terminate, early) == (False, False, False)
        # lastSuccessfulTime is the FMU's time, where the next step starts.
        assert last == instance.fmu.getFloat64([0])[0] and abs(last - (t + h)) < 1e-12
        t = last
        rows.append(instance.get(PROBES))
    return np.array(rows)


def test_wrong_token_and_event_mode_are_refused_with_a_message(fmu):
    wrong = fmu.instance("wrong-token", token="{00000000-0000-0000-0000-000000000000}", instantiate=False)
    with pytest.raises(Exception, match="Failed to instantiate"):
        wrong.instantiate()
    assert wrong.logged("instantiationToken {00000000-0000-0000-0000-000000000000} does not match")
    event_mode = fmu.instance("event-mode", instantiate=False)
    with pytest.raises(Exception, match="Failed to instantiate"):
        event_mode.instantiate(eventModeUsed=True)
    assert event_mode.logged("eventModeUsed", "hasEventMode=\"false\""), event_mode.messages


def test_calls_out_of_state_are_refused(fmu):
    cs = fmu.instance("out-of-state")
    expect_error(cs, lambda: cs.fmu.doStep(0.0, 1e-3), "fmi3DoStep: not allowed in state Instantiated")
    cs.fmu.reset()
    expect_error(cs, lambda: cs.get(["rotor.x"]), "fmi3GetFloat64: not allowed in state Instantiated")
    cs.fmu.reset()
    cs.initialize()
    expect_error(cs, lambda: cs.fmu.enterInitializationMode(), "fmi3EnterInitializationMode: not allowed in state StepComplete")
    cs.fmu.reset()
    cs.initialize()
    expect_error(cs, lambda: cs.fmu.updateDiscreteStates(), "fmi3UpdateDiscreteStates: not allowed")
    cs.fmu.reset()
    cs.initialize()
    expect_error(cs, lambda: cs.fmu.enterStepMode(), "fmi3EnterStepMode: not allowed")
    cs.fmu.reset()
    expect_error(cs, lambda: cs.fmu.enterConfigurationMode(), "no structural parameters")
    cs.free()

    me = fmu.instance("me-out-of-state", model_exchange=True)
    states = (ctypes.c_double * 18)()
    expect_error(me, lambda: me.fmu.setContinuousStates(states, 18), "fmi3SetContinuousStates: not allowed in state Instantiated")
    me.fmu.reset()
    me.initialize()
    expect_error(me, lambda: me.fmu.completedIntegratorStep(), "fmi3CompletedIntegratorStep: not allowed in state EventMode")
    me.free()


def test_bad_values_and_references_are_named(fmu):
    cs = fmu.instance("bad-values")
    expect_error(cs, lambda: cs.set({"rotor.mass": float("nan")}), "rotor.mass must be a finite number, got NaN")
    cs.fmu.reset()
    expect_error(cs, lambda: cs.set({"rotor.mass": -3.0}), "rotor.mass must be > 0, got -3")
    cs.fmu.reset()
    expect_error(cs, lambda: cs.fmu.setFloat64([4242], [1.0]), "unknown value reference 4242")
    cs.fmu.reset()
    expect_error(cs, lambda: cs.fmu.setInt32([cs.vr("rotor.mass")], [1]), "rotor.mass (value reference", "is of type Float64, not Int32")
    cs.fmu.reset()
    expect_error(cs, lambda: cs.fmu.setFloat64([cs.vr("bearing.ballCount")], [8.0]), "bearing.ballCount", "is of type Int32, not Float64")
    cs.fmu.reset()
    expect_error(cs, lambda: cs.fmu.setUInt8([cs.vr("rotor.mass")], [1]), "is of type Float64, not UInt8")
    cs.fmu.reset()
    expect_error(cs, lambda: cs.fmu.setFloat64([0], [1.0]), "time (value reference 0) is the independent variable")
    cs.fmu.reset()
    cs.initialize()
    vrs = [cs.vr("rotor.x"), cs.vr("rotor.y")]
    expect_error(cs, lambda: cs.fmu.getFloat64(vrs, nValues=3), "nValues = 3, but the 2 value references hold 2 values")
    cs.fmu.reset()
    cs.initialize()
    expect_error(cs, lambda: cs.set({"bearing.pitchDiameter": 0.05}),
                 "bearing.pitchDiameter is a fixed parameter and can only be set before fmi3ExitInitializationMode")
    # Readable after the error, and a reset starts over.
    assert np.all(np.isfinite(cs.get(["rotor.x", "resonator1.ay"])))
    cs.fmu.reset()
    cs.initialize({"bearing1.outer.depth": 2e-3})
    cs.fmu.doStep(0.0, 1e-3)
    expect_error(cs, lambda: cs.fmu.doStep(0.5, 1e-3), "currentCommunicationPoint 0.5 is not the time of the FMU")
    cs.free()


def test_a_null_instance_is_an_error(fmu):
    """No instance, so nobody to log to: the status is all a master gets.
    A NULL instanceEnvironment, on the other hand, is the master's to pass
    (fmpy passes one): the instance works and logs through it."""
    library = ctypes.CDLL(f"{fmu.directory}/binaries/x86_64-linux/BearingRotor.so")
    null = ctypes.c_void_p()
    do_step = library.fmi3DoStep
    do_step.restype = ctypes.c_int
    flag, time = ctypes.c_bool(), ctypes.c_double()
    assert do_step(null, ctypes.c_double(0.0), ctypes.c_double(1e-3), ctypes.c_bool(True),
                   ctypes.byref(flag), ctypes.byref(flag), ctypes.byref(flag), ctypes.byref(time)) == fmi3Error
    library.fmi3Terminate.restype = ctypes.c_int
    assert library.fmi3Terminate(null) == fmi3Error
    library.fmi3FreeInstance(null)
    cs = fmu.instance("null-environment")
    cs.initialize()
    expect_error(cs, lambda: cs.fmu.doStep(0.5, 1e-3), "fmi3DoStep: currentCommunicationPoint 0.5")
    cs.free()


def test_arrays_time_and_event_indicators(fmu):
    me = fmu.instance("arrays", model_exchange=True)
    me.initialize()
    indicators = me.vr("eventIndicators")
    n = me.fmu.getNumberOfEventIndicators()
    assert n == 18  # 3 per defect (leading edge, trailing edge, contact), 6 defects
    values = me.fmu.getFloat64([0, indicators, me.vr("rotor.x")], nValues=n + 2)
    assert values[0] == 0.0
    z = (ctypes.c_double * n)()
    me.fmu.getEventIndicators(z, n)
    assert values[1:n + 1] == list(z)
    assert me.fmu.getNumberOfContinuousStates() == 18
    expect_error(me, lambda: me.fmu.getFloat64([indicators], nValues=1), f"nValues = 1, but the 1 value references hold {n} values")
    me.free()


def test_fmu_states_restore_bit_for_bit_also_from_the_2_0_fmu(fmu, fmu_path, weight_outer):
    cs = fmu.instance("state")
    cs.initialize(weight_outer["parameters"])
    run(cs, 500)
    state = cs.fmu.getFMUState()
    serialized = cs.fmu.serializeFMUState(state)
    first = run(cs, 500, t=500 * 2e-5)
    cs.fmu.setFMUState(state)
    again = run(cs, 500, t=500 * 2e-5)
    assert np.array_equal(first, again)
    cs.fmu.freeFMUState(state)

    other = fmu.instance("other")
    restored = other.fmu.deserializeFMUState(serialized)
    other.fmu.setFMUState(restored)
    assert np.array_equal(run(other, 500, t=500 * 2e-5), first)
    other.free()

    # The 2.0 FMU serializes the same state format for the same model.
    fmu2 = UnpackedFmu(fmu_path)
    try:
        slave = fmu2.slave("state-2.0")
        slave.initialize(weight_outer["parameters"])
        t = 0.0
        for _ in range(500):
            slave.slave.doStep(t, 2e-5)
            t += 2e-5
        bytes_2 = slave.slave.serializeFMUstate(slave.slave.getFMUstate())
        slave.free()
    finally:
        fmu2.close()
    from3 = fmu.instance("from-2.0")
    from3.fmu.setFMUState(from3.fmu.deserializeFMUState(bytes_2))
    assert np.array_equal(run(from3, 500, t=500 * 2e-5), first)
    expect_error(from3, lambda: from3.fmu.deserializeFMUState(bytes_2[:-1]), "fmi3DeserializeFMUState")
    from3.free()
    cs.free()


def test_instances_in_threads_are_independent(fmu, weight_outer):
    alone = fmu.instance("alone")
    alone.initialize(weight_outer["parameters"])
    reference = run(alone, 1000)
    alone.free()

    # fmpy's constructor loads the library with a chdir into the FMU and back,
    # which is process-wide: constructed in threads, one thread can "restore"
    # another's directory and leave the process in the FMU folder that the
    # fixture then deletes. So the libraries are loaded here, and each thread
    # instantiates, initializes and runs its own instance.
    instances = [fmu.instance(f"thread-{k}", instantiate=False) for k in range(8)]

    def one(k):
        instance = instances[k]
        instance.instantiate()
        instance.initialize(weight_outer["parameters"] if k % 2 == 0 else {"shaft.speed": 40.0})
        rows = run(instance, 1000)
        instance.free()
        return rows

    with ThreadPoolExecutor(max_workers=4) as pool:
        results = list(pool.map(one, range(8)))
    for k, rows in enumerate(results):
        assert np.array_equal(rows, reference) == (k % 2 == 0), k
