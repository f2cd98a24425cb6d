//! The FMI 3.0 Co-Simulation face of the export layer.
//!
//! One shared library serves both standards: [`crate::export_fmu!`] emits the fmi2* and the
//! fmi3* symbols, and the packer writes the modelDescription.xml of the standard asked for
//! (`bubble-cosim pack --fmi-version 3`). An FMI 3.0 instance is the same [`Instance`] as an
//! FMI 2.0 one, made by fmi3InstantiateCoSimulation; every fmi3* function that the standards
//! share is the FMI 2.0 code of [`crate::runtime`] after a translation here:
//!
//! - **Array variables** ([`view`]): an array's value reference stands for its elements, the
//!   FMI 2.0 scalars `vr .. vr + n`, so fmi3GetFloat64 of `p` is fmi2GetReal of `p[1]..p[n]`;
//!   `nValues` must count every element. The sizes are structural parameters (UInt64) whose only
//!   value is the one the embedded scene gives; `time` is the independent variable.
//! - **Differences of the standards**: fmi3EnterInitializationMode carries the experiment
//!   (fmi2SetupExperiment), the resource location is a path (not a URI), the logger takes the
//!   message as text, there are no input derivatives, and the end of the bubble (a step the model
//!   cannot complete: the collapse) is an early return with `terminateSimulation` where the host
//!   allows early return, otherwise fmi3Discard with `terminateSimulation` and
//!   `lastSuccessfulTime` (docs/FMI_HOSTS.md, "FMI 3.0").
//! - **What is not provided** answers fmi3Error with a message: Model Exchange and Scheduled
//!   Execution, Event Mode (`hasEventMode = false`), clocks, adjoint derivatives, output
//!   derivatives, intermediate update, and the types the models have no variables of.
//!
//! Status values are the same numbers in both standards (OK 0 .. Fatal 4), so an FMI 2.0 status
//! is returned as the FMI 3.0 one.

mod exports;
pub mod runtime;
mod values;
pub mod view;
pub mod xml;

use crate::runtime::{Api, Instance};
use std::borrow::Cow;
use view::View;

/// What an FMI 3.0 instance has beyond an FMI 2.0 one.
pub struct Fmi3Part {
    /// The FMI 3.0 variables.
    pub view: View,
    /// The host's `earlyReturnAllowed` of fmi3InstantiateCoSimulation.
    pub early_return_allowed: bool,
}

impl<M: crate::Model> Instance<M> {
    /// The FMI 3.0 part of an instance made by fmi3InstantiateCoSimulation.
    pub(crate) fn fmi3(&self) -> Option<&Fmi3Part> {
        match &self.api {
            Api::Fmi3(p) => Some(p),
            Api::Fmi2 => None,
        }
    }
}

/// The FMI 3.0 name of the function the shared FMI 2.0 code names (for messages).
pub fn name_of(fmi2_name: &str) -> Cow<'_, str> {
    let fixed = match fmi2_name {
        "fmi2GetReal" => "fmi3GetFloat64",
        "fmi2SetReal" => "fmi3SetFloat64",
        "fmi2GetInteger" => "fmi3GetInt32",
        "fmi2SetInteger" => "fmi3SetInt32",
        "fmi2GetFMUstate" => "fmi3GetFMUState",
        "fmi2SetFMUstate" => "fmi3SetFMUState",
        "fmi2FreeFMUstate" => "fmi3FreeFMUState",
        "fmi2SerializedFMUstateSize" => "fmi3SerializedFMUStateSize",
        "fmi2SerializeFMUstate" => "fmi3SerializeFMUState",
        "fmi2DeSerializeFMUstate" => "fmi3DeserializeFMUState",
        "fmi2SetupExperiment" => "fmi3EnterInitializationMode",
        "fmi2Instantiate" => "fmi3InstantiateCoSimulation",
        other => {
            return match other.strip_prefix("fmi2") {
                Some(rest) => Cow::Owned(format!("fmi3{rest}")),
                None => Cow::Borrowed(other),
            }
        }
    };
    Cow::Borrowed(fixed)
}

/// Names of the 75 functions of FMI 3.0 (every interface type: a host looks up those of the
/// interface it uses, some look up all).
pub const FMI3_FUNCTIONS: [&str; 75] = [
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
    "fmi3ActivateModelPartition",
];
