//! Participants of a co-simulation behind one trait: an FMU loaded through the `fmi` crate
//! ([`crate::fmu::FmuParticipant`]) or the same model linked in-process ([`Local`]). The coupling
//! code sees only this trait, so both paths run the same sequence of calls and must agree to
//! round-off.

use fmi2_slave::{Model, ModelDescription, VarType};
use std::collections::HashMap;

/// Errors of a participant call.
#[derive(Debug, thiserror::Error)]
pub enum ParticipantError {
    #[error("{participant}: {call} failed: {message}")]
    Call {
        participant: String,
        call: &'static str,
        message: String,
    },
    #[error("{participant}: no variable named {name}")]
    UnknownVariable { participant: String, name: String },
    /// The file given as an FMU cannot be used as one (the user's to fix: exit 2).
    #[error("{participant}: {message}")]
    NotUsable {
        participant: String,
        message: String,
    },
    /// The pair file connects or sets what the FMUs cannot take (interface counts that differ, a
    /// parameter that is not one): the user's to fix (exit 2).
    #[error("{message}")]
    PairFile { message: String },
}

/// How a participant's step ended: the export layer's own type, so a model's outcome reaches the
/// coupling unchanged in-process and through an FMU (whose fmi2Discard the import turns back into
/// it).
pub use fmi2_slave::StepOutcome;

/// A handle to a saved participant state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StateHandle(pub usize);

/// What the coupling needs of a participant.
pub trait Participant {
    fn name(&self) -> &str;
    /// Value reference of a Real variable.
    fn real_vr(&self, name: &str) -> Option<u32>;
    /// Value reference of a Boolean variable.
    fn bool_vr(&self, name: &str) -> Option<u32>;
    /// Does the participant accept input derivatives (canInterpolateInputs)?
    fn can_interpolate_inputs(&self) -> bool;
    /// fmi2SetupExperiment + fmi2EnterInitializationMode.
    fn enter_initialization(&mut self, start: f64, stop: f64) -> Result<(), ParticipantError>;
    /// fmi2ExitInitializationMode.
    fn exit_initialization(&mut self) -> Result<(), ParticipantError>;
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), ParticipantError>;
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), ParticipantError>;
    fn get_boolean(&mut self, vr: u32) -> Result<bool, ParticipantError>;
    /// fmi2SetBoolean of one variable.
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), ParticipantError>;
    /// First-order input derivatives.
    fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        values: &[f64],
    ) -> Result<(), ParticipantError>;
    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, ParticipantError>;
    fn save_state(&mut self) -> Result<StateHandle, ParticipantError>;
    /// Overwrite a saved state with the current one.
    fn update_state(&mut self, s: StateHandle) -> Result<(), ParticipantError>;
    fn restore_state(&mut self, s: StateHandle) -> Result<(), ParticipantError>;
    fn terminate(&mut self) -> Result<(), ParticipantError>;
    /// The causality of a Real variable as its model description writes it (`parameter`,
    /// `input`, ...), when the participant knows it.
    fn real_causality(&self, _name: &str) -> Option<String> {
        None
    }
    /// Does it declare `providesDirectionalDerivative`?
    fn provides_directional_derivative(&self) -> bool {
        false
    }
    /// fmi2GetDirectionalDerivative: `dz = (d unknowns / d knowns) dv` of the step just taken.
    fn directional_derivative(
        &mut self,
        _unknowns: &[u32],
        _knowns: &[u32],
        _dv: &[f64],
        _dz: &mut [f64],
    ) -> Result<(), ParticipantError> {
        Err(ParticipantError::Call {
            participant: self.name().to_owned(),
            call: "fmi2GetDirectionalDerivative",
            message: "directional derivatives are not provided".into(),
        })
    }
}

/// Save a participant's state into `slot`: a new snapshot the first time, overwriting it after
/// (the implicit schemes save at every t_i; FMUs allocate a state only once).
pub fn save_into(
    p: &mut dyn Participant,
    slot: &mut Option<StateHandle>,
) -> Result<(), ParticipantError> {
    match *slot {
        Some(s) => p.update_state(s),
        None => {
            *slot = Some(p.save_state()?);
            Ok(())
        }
    }
}

/// Look up every name of a list of Real variables.
pub fn real_vrs(p: &dyn Participant, names: &[String]) -> Result<Vec<u32>, ParticipantError> {
    names
        .iter()
        .map(|n| {
            p.real_vr(n)
                .ok_or_else(|| ParticipantError::UnknownVariable {
                    participant: p.name().to_owned(),
                    name: n.clone(),
                })
        })
        .collect()
}

/// Name -> value reference maps of a model description.
pub(crate) fn name_maps(d: &ModelDescription) -> (HashMap<String, u32>, HashMap<String, u32>) {
    let mut reals = HashMap::new();
    let mut bools = HashMap::new();
    for v in &d.variables {
        match v.ty {
            VarType::Real => {
                reals.insert(v.name.clone(), v.vr);
            }
            VarType::Boolean => {
                bools.insert(v.name.clone(), v.vr);
            }
            _ => {}
        }
    }
    (reals, bools)
}

/// A model linked in-process and driven through the same [`Model`] trait the FMU exports, without
/// any FMI: the reference against which the FMU path is checked, and the way to measure the FMI
/// overhead.
pub struct Local<M: Model> {
    name: String,
    model: M,
    reals: HashMap<String, u32>,
    bools: HashMap<String, u32>,
    can_interpolate: bool,
    derivatives: bool,
    states: Vec<M::State>,
}

impl<M: Model> Local<M> {
    /// Wrap a model instance and the description it was built from.
    pub fn new(name: &str, model: M, desc: &ModelDescription) -> Self {
        let (reals, bools) = name_maps(desc);
        Local {
            name: name.to_owned(),
            model,
            reals,
            bools,
            can_interpolate: desc.can_interpolate_inputs,
            derivatives: desc.provides_directional_derivative,
            states: Vec::new(),
        }
    }

    /// Describe and instantiate from a resources folder, like an FMU would.
    pub fn from_resources(
        name: &str,
        resources: &std::path::Path,
    ) -> Result<Self, ParticipantError> {
        let fail = |e: fmi2_slave::ModelError| ParticipantError::Call {
            participant: name.to_owned(),
            call: "instantiate",
            message: e.message,
        };
        let (desc, model) = M::load(Some(resources), name).map_err(fail)?;
        Ok(Self::new(name, model, &desc))
    }

    pub fn model(&self) -> &M {
        &self.model
    }

    fn fail(&self, call: &'static str, e: fmi2_slave::ModelError) -> ParticipantError {
        ParticipantError::Call {
            participant: self.name.clone(),
            call,
            message: e.message,
        }
    }
}

/// Logs model messages through the `log` crate, like an FMU's messages arrive through fmi-sys.
struct LogCrate;

impl fmi2_slave::Log for LogCrate {
    fn log(&self, level: fmi2_slave::LogLevel, category: &str, message: &str) {
        match level {
            fmi2_slave::LogLevel::Error => log::error!("{category}: {message}"),
            fmi2_slave::LogLevel::Warning => log::warn!("{category}: {message}"),
            fmi2_slave::LogLevel::Info => log::info!("{category}: {message}"),
        }
    }
    fn enabled(&self, _category: &str) -> bool {
        log::log_enabled!(log::Level::Debug)
    }
}

impl<M: Model> Participant for Local<M> {
    fn name(&self) -> &str {
        &self.name
    }
    fn real_vr(&self, name: &str) -> Option<u32> {
        self.reals.get(name).copied()
    }
    fn bool_vr(&self, name: &str) -> Option<u32> {
        self.bools.get(name).copied()
    }
    fn can_interpolate_inputs(&self) -> bool {
        self.can_interpolate
    }
    fn enter_initialization(&mut self, start: f64, stop: f64) -> Result<(), ParticipantError> {
        self.model.setup_experiment(start, Some(stop), None);
        self.model
            .enter_initialization_mode(&LogCrate)
            .map_err(|e| self.fail("enter_initialization_mode", e))
    }
    fn exit_initialization(&mut self) -> Result<(), ParticipantError> {
        self.model
            .exit_initialization_mode(&LogCrate)
            .map_err(|e| self.fail("exit_initialization_mode", e))
    }
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), ParticipantError> {
        for (&r, &v) in vrs.iter().zip(values) {
            self.model
                .set_real(r, v)
                .map_err(|e| self.fail("set_real", e))?;
        }
        Ok(())
    }
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), ParticipantError> {
        for (&r, v) in vrs.iter().zip(values.iter_mut()) {
            *v = self
                .model
                .get_real(r)
                .map_err(|e| self.fail("get_real", e))?;
        }
        Ok(())
    }
    fn get_boolean(&mut self, vr: u32) -> Result<bool, ParticipantError> {
        self.model
            .get_boolean(vr)
            .map_err(|e| self.fail("get_boolean", e))
    }
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), ParticipantError> {
        self.model
            .set_boolean(vr, value)
            .map_err(|e| self.fail("set_boolean", e))
    }
    fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        values: &[f64],
    ) -> Result<(), ParticipantError> {
        for (&r, &v) in vrs.iter().zip(values) {
            self.model
                .set_real_input_derivative(r, 1, v)
                .map_err(|e| self.fail("set_real_input_derivative", e))?;
        }
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, ParticipantError> {
        self.model
            .do_step(t, h, &LogCrate)
            .map_err(|e| self.fail("do_step", e))
    }
    fn save_state(&mut self) -> Result<StateHandle, ParticipantError> {
        self.states.push(self.model.get_state());
        Ok(StateHandle(self.states.len() - 1))
    }
    fn update_state(&mut self, s: StateHandle) -> Result<(), ParticipantError> {
        self.states[s.0] = self.model.get_state();
        Ok(())
    }
    fn restore_state(&mut self, s: StateHandle) -> Result<(), ParticipantError> {
        self.model
            .restore_state(&self.states[s.0])
            .map_err(|e| self.fail("restore_state", e))
    }
    fn terminate(&mut self) -> Result<(), ParticipantError> {
        Ok(())
    }
    fn provides_directional_derivative(&self) -> bool {
        self.derivatives
    }
    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv: &[f64],
        dz: &mut [f64],
    ) -> Result<(), ParticipantError> {
        let call = "fmi2GetDirectionalDerivative";
        if !self.derivatives {
            return Err(self.fail(
                call,
                fmi2_slave::ModelError::new("directional derivatives are not provided"),
            ));
        }
        self.model
            .directional_derivative(unknowns, knowns, dv, dz)
            .map_err(|e| self.fail(call, e))
    }
}
