//! Getting, setting and serializing the FMU state of FMI 2.0 (section
//! 2.1.8; `canGetAndSetFMUstate="true"`, `canSerializeFMUstate="true"`),
//! the functions both versions share (`crate::fmu_state_macro`) under the
//! names of 2.0.

use crate::fmu_state_macro::fmu_state_functions;
use crate::types::*;

fmu_state_functions! {
    [c: fmi2Component] -> fmi2Status;
    FMUstate: fmi2FMUstate, fmi2Byte;
    fmi2GetFMUstate, fmi2SetFMUstate, fmi2FreeFMUstate,
    fmi2SerializedFMUstateSize, fmi2SerializeFMUstate, fmi2DeSerializeFMUstate;
}
