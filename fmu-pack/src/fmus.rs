//! The FMUs of the workspace: what `fmu-pack` builds, packs and checks for
//! each, all taken from the model crate's generated artefacts.

/// One FMU: its crate, its library and what its build script generated.
pub struct FmuSpec {
    /// The cargo package that builds the cdylib.
    pub package: &'static str,
    /// The library's crate name (`lib<library>.so`).
    pub library: &'static str,
    pub model_identifier: &'static str,
    pub guid: &'static str,
    pub model_description_xml: &'static str,
    /// The FMI 3.0 model description, for a library that exports the
    /// `fmi3…` functions too; `None` packs no 3.0 FMU.
    pub fmi3: Option<Fmi3Spec>,
    pub documentation_html: &'static str,
    /// How many ScalarVariables the table has.
    pub variable_count: usize,
}

/// What the FMI 3.0 FMU of a model has apart from the 2.0 one.
pub struct Fmi3Spec {
    pub instantiation_token: &'static str,
    pub model_description_xml: &'static str,
}

impl FmuSpec {
    /// `<modelIdentifier>.fmu`.
    pub fn file_name(&self) -> String {
        format!("{}.fmu", self.model_identifier)
    }
}

pub const BEARING_ROTOR: FmuSpec = FmuSpec {
    package: "bearing-rotor-fmu",
    library: "bearing_rotor_fmu",
    model_identifier: bearing_rotor::variables::MODEL_IDENTIFIER,
    guid: bearing_rotor::generated::GUID,
    model_description_xml: bearing_rotor::generated::MODEL_DESCRIPTION_XML,
    fmi3: Some(Fmi3Spec {
        instantiation_token: bearing_rotor::generated::INSTANTIATION_TOKEN,
        model_description_xml: bearing_rotor::generated::MODEL_DESCRIPTION3_XML,
    }),
    documentation_html: bearing_rotor::generated::DOCUMENTATION_HTML,
    variable_count: bearing_rotor::variables::VARIABLES.len(),
};

pub const DRIVETRAIN: FmuSpec = FmuSpec {
    package: "drivetrain-fmu",
    library: "drivetrain_fmu",
    model_identifier: drivetrain::variables::MODEL_IDENTIFIER,
    guid: drivetrain::generated::GUID,
    model_description_xml: drivetrain::generated::MODEL_DESCRIPTION_XML,
    fmi3: Some(Fmi3Spec {
        instantiation_token: drivetrain::generated::INSTANTIATION_TOKEN,
        model_description_xml: drivetrain::generated::MODEL_DESCRIPTION3_XML,
    }),
    documentation_html: drivetrain::generated::DOCUMENTATION_HTML,
    variable_count: drivetrain::variables::VARIABLES.len(),
};

/// Every FMU, in build order.
pub const ALL: [&FmuSpec; 2] = [&BEARING_ROTOR, &DRIVETRAIN];
