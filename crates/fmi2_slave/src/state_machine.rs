//! The FMI 2.0 Co-Simulation call-sequence table, in one place (after the state masks of the
//! Modelica Reference-FMUs). Every entry point asks [`allowed`] before doing anything.

/// States of a Co-Simulation slave (FMI 2.0 standard 4.2.4). Steps are synchronous, so there is no
/// `StepInProgress` / `StepCanceled`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MachineState {
    /// The slave state Instantiated.
    Instantiated,
    /// The slave state InitializationMode.
    InitializationMode,
    /// The slave state StepComplete.
    StepComplete,
    /// After fmi2Discard from fmi2DoStep: outputs can be read, the slave reports terminated.
    StepFailed,
    /// The slave state Terminated.
    Terminated,
    /// After a model error (fmi2Error from a model call).
    Error,
    /// After a panic or another unrecoverable fault: only fmi2FreeInstance is legal.
    Fatal,
    /// FMI 3.0's Configuration Mode (fmi3EnterConfigurationMode from Instantiated): only
    /// structural parameters may be set. FMI 2.0 instances never enter it.
    ConfigurationMode,
}

impl MachineState {
    const fn bit(self) -> u8 {
        match self {
            MachineState::Instantiated => 1 << 0,
            MachineState::InitializationMode => 1 << 1,
            MachineState::StepComplete => 1 << 2,
            MachineState::StepFailed => 1 << 3,
            MachineState::Terminated => 1 << 4,
            MachineState::Error => 1 << 5,
            MachineState::Fatal => 1 << 6,
            MachineState::ConfigurationMode => 1 << 7,
        }
    }

    /// The state name used in log messages.
    pub fn name(self) -> &'static str {
        match self {
            MachineState::Instantiated => "Instantiated",
            MachineState::InitializationMode => "InitializationMode",
            MachineState::StepComplete => "StepComplete",
            MachineState::StepFailed => "StepFailed",
            MachineState::Terminated => "Terminated",
            MachineState::Error => "Error",
            MachineState::Fatal => "Fatal",
            MachineState::ConfigurationMode => "ConfigurationMode",
        }
    }
}

/// Every function of the common and Co-Simulation interfaces that takes an instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    /// The call(s) fmi2SetDebugLogging.
    SetDebugLogging,
    /// The call(s) fmi2FreeInstance.
    FreeInstance,
    /// The call(s) fmi2SetupExperiment.
    SetupExperiment,
    /// The call(s) fmi2EnterInitializationMode.
    EnterInitializationMode,
    /// The call(s) fmi2ExitInitializationMode.
    ExitInitializationMode,
    /// The call(s) fmi2Terminate.
    Terminate,
    /// The call(s) fmi2Reset.
    Reset,
    /// The call(s) fmi2GetValue.
    GetValue,
    /// The call(s) fmi2SetValue.
    SetValue,
    /// Setting a parameter of variability `fixed` (legal only before the end of initialisation).
    SetFixedParameter,
    /// Setting a `tunable` parameter or an input.
    SetTunable,
    /// The call(s) fmi2GetFmuState.
    GetFmuState,
    /// The call(s) fmi2SetFmuState.
    SetFmuState,
    /// The call(s) fmi2FreeFmuState.
    FreeFmuState,
    /// The call(s) fmi2SerializeFmuState.
    SerializeFmuState,
    /// The call(s) fmi2DeSerializeFmuState.
    DeSerializeFmuState,
    /// The call(s) fmi2GetDirectionalDerivative.
    GetDirectionalDerivative,
    /// The call(s) fmi2SetRealInputDerivatives.
    SetRealInputDerivatives,
    /// The call(s) fmi2GetRealOutputDerivatives.
    GetRealOutputDerivatives,
    /// The call(s) fmi2DoStep.
    DoStep,
    /// The call(s) fmi2CancelStep.
    CancelStep,
    /// The call(s) fmi2GetStatus.
    GetStatus,
    /// fmi3EnterConfigurationMode.
    EnterConfigurationMode,
    /// fmi3ExitConfigurationMode.
    ExitConfigurationMode,
    /// Setting an FMI 3.0 structural parameter (fmi3SetUInt64 of a size).
    SetStructuralParameter,
    /// Getting an FMI 3.0 structural parameter or the independent variable.
    GetStructural,
    /// A function of the standard this FMU does not provide (answered with an error in any
    /// state but Fatal).
    NotProvided,
}

const I: u8 = MachineState::Instantiated.bit();
const N: u8 = MachineState::InitializationMode.bit();
const C: u8 = MachineState::StepComplete.bit();
const F: u8 = MachineState::StepFailed.bit();
const T: u8 = MachineState::Terminated.bit();
const E: u8 = MachineState::Error.bit();
const G: u8 = MachineState::ConfigurationMode.bit();

/// The table: which states allow each call.
const fn mask(call: Call) -> u8 {
    match call {
        Call::SetDebugLogging => I | N | C | F | T | E | G,
        Call::FreeInstance => I | N | C | F | T | E | G | MachineState::Fatal.bit(),
        Call::SetupExperiment => I,
        Call::EnterInitializationMode => I,
        Call::ExitInitializationMode => N,
        Call::Terminate => C | F | E,
        Call::Reset => I | N | C | F | T | E | G,
        Call::GetValue => N | C | F | T | E,
        Call::SetValue => I | N | C,
        Call::SetFixedParameter => I | N,
        Call::SetTunable => I | N | C,
        Call::GetFmuState => I | N | C | F | T | E,
        Call::SetFmuState => I | N | C | F | T | E,
        Call::FreeFmuState => I | N | C | F | T | E,
        Call::SerializeFmuState => I | N | C | F | T | E,
        Call::DeSerializeFmuState => I | N | C | F | T | E,
        Call::GetDirectionalDerivative => N | C | F | T | E,
        Call::SetRealInputDerivatives => I | N | C,
        Call::GetRealOutputDerivatives => C | F | T | E,
        Call::DoStep => C,
        // Steps are synchronous: there is never a step in progress to cancel.
        Call::CancelStep => 0,
        Call::GetStatus => C | F | T,
        Call::EnterConfigurationMode => I,
        Call::ExitConfigurationMode => G,
        Call::SetStructuralParameter => I | G,
        Call::GetStructural => I | N | C | F | T | E | G,
        Call::NotProvided => I | N | C | F | T | E | G,
    }
}

/// Is `call` legal in `state`?
pub const fn allowed(call: Call, state: MachineState) -> bool {
    mask(call) & state.bit() != 0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fatal_allows_only_free() {
        for call in [
            Call::SetDebugLogging,
            Call::GetValue,
            Call::SetValue,
            Call::DoStep,
            Call::Reset,
            Call::Terminate,
        ] {
            assert!(!allowed(call, MachineState::Fatal), "{call:?}");
        }
        assert!(allowed(Call::FreeInstance, MachineState::Fatal));
    }

    #[test]
    fn step_only_after_initialisation() {
        assert!(!allowed(Call::DoStep, MachineState::Instantiated));
        assert!(!allowed(Call::DoStep, MachineState::InitializationMode));
        assert!(allowed(Call::DoStep, MachineState::StepComplete));
        assert!(!allowed(Call::DoStep, MachineState::StepFailed));
        assert!(!allowed(Call::DoStep, MachineState::Terminated));
    }

    #[test]
    fn fixed_parameters_only_before_exit_init() {
        assert!(allowed(Call::SetFixedParameter, MachineState::Instantiated));
        assert!(allowed(
            Call::SetFixedParameter,
            MachineState::InitializationMode
        ));
        assert!(!allowed(
            Call::SetFixedParameter,
            MachineState::StepComplete
        ));
        assert!(allowed(Call::SetTunable, MachineState::StepComplete));
    }

    #[test]
    fn cancel_step_never_legal() {
        for s in [
            MachineState::Instantiated,
            MachineState::InitializationMode,
            MachineState::StepComplete,
            MachineState::StepFailed,
            MachineState::Terminated,
            MachineState::Error,
        ] {
            assert!(!allowed(Call::CancelStep, s));
        }
    }
}
