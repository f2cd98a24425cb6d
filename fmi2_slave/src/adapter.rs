//! The common body of the project's FMU models: an [`Adapter`] declares its configuration (read
//! once), its variable [`Table`] and the model-specific calls; [`Fmu`] implements [`Model`] for
//! it once (loading, the table lookups of get/set, reset, the sealed state serialisation of
//! [`crate::bytes`]), so that adapters do not repeat that machinery.

use crate::bytes::{self, Decode, Encode};
use crate::model::{
    InstantiateContext, Log, Model, ModelDescription, ModelError, StepOutcome, ValueRef, VarType,
};
use crate::table::Table;
use std::path::Path;
use std::sync::Arc;

/// The FMU state of an adapter: cheap to clone, serialised by [`Encode`] / [`Decode`].
pub trait AdapterState: Clone + Send + Encode + Decode + 'static {
    /// The model time of the state.
    fn time(&self) -> f64;
}

/// A validated configuration: what an adapter reads once from the FMU's resources.
pub trait Config: Send + Sync + 'static {
    /// The key type of the variable table.
    type Key: Copy + 'static;
    /// The variable table and the modelDescription whose variables are the table's.
    fn declared(&self) -> (&Table<Self::Key>, &ModelDescription);
}

/// The model-specific part of an FMU model; [`Fmu`] does the rest.
pub trait Adapter: Sized + Send + 'static {
    /// The configuration it is built from.
    type Config: Config;
    /// Its FMU state (cheap to clone, serialised by [`Encode`] / [`Decode`]).
    type State: AdapterState;
    /// The identity sealed into serialised states (the modelIdentifier).
    const IDENTIFIER: &'static str;
    /// The version of the serialised state body.
    const STATE_FORMAT_VERSION: u32;

    /// Read and validate the resources (once per instance; once per process in-process).
    fn configure(resources: Option<&Path>) -> Result<Self::Config, ModelError>;
    /// A new instance with the parameters at their start values.
    fn new(cfg: &Arc<Self::Config>) -> Result<Self, ModelError>;
    /// Read a Real variable (`i`: position in an array, 0 for scalars).
    fn real(&self, key: <Self::Config as Config>::Key, i: usize) -> Option<f64>;
    /// Write a Real variable; `false` if it cannot be set.
    fn set_real(
        &mut self,
        key: <Self::Config as Config>::Key,
        i: usize,
        x: f64,
    ) -> Result<bool, ModelError>;
    /// Read a Boolean variable.
    fn boolean(&self, _key: <Self::Config as Config>::Key, _i: usize) -> Option<bool> {
        None
    }
    /// A first or higher derivative of a Real input.
    fn set_input_derivative(
        &mut self,
        key: <Self::Config as Config>::Key,
        i: usize,
        order: i32,
        x: f64,
    ) -> Result<(), ModelError> {
        let _ = (key, i, x);
        Err(ModelError::new(format!(
            "input derivatives of order {order} are not supported"
        )))
    }
    /// The experiment's start time.
    fn start_at(&mut self, t: f64);
    /// Compute the initial state.
    fn initialise(&mut self, log: &dyn Log) -> Result<(), ModelError>;
    /// One communication step.
    fn step(&mut self, t: f64, h: f64, log: &dyn Log) -> Result<StepOutcome, ModelError>;
    /// The FMU state (its time is the model's time).
    fn state(&self) -> &Self::State;
    /// Restore an FMU state.
    fn restore(&mut self, s: &Self::State);
}

/// An [`Adapter`] with its shared configuration: the [`Model`] the FMU crates export.
pub struct Fmu<A: Adapter> {
    cfg: Arc<A::Config>,
    model: A,
}

impl<A: Adapter> Fmu<A> {
    /// An instance of a configuration (the in-process path builds it from the master's scene).
    pub fn from_config(cfg: A::Config) -> Result<(ModelDescription, Self), ModelError> {
        let cfg = Arc::new(cfg);
        let model = A::new(&cfg)?;
        Ok((cfg.declared().1.clone(), Fmu { cfg, model }))
    }

    /// The adapter.
    pub fn adapter(&self) -> &A {
        &self.model
    }

    fn find(
        &self,
        vr: ValueRef,
        ty: VarType,
    ) -> Result<(<A::Config as Config>::Key, usize), ModelError> {
        self.cfg
            .declared()
            .0
            .find(vr, ty)
            .ok_or_else(|| ModelError::new(format!("no {ty:?} variable {vr}")))
    }
}

impl<A: Adapter> Model for Fmu<A> {
    type State = A::State;
    const STATE_FORMAT_VERSION: u32 = A::STATE_FORMAT_VERSION;

    fn describe(resources: Option<&Path>) -> Result<ModelDescription, ModelError> {
        Ok(A::configure(resources)?.declared().1.clone())
    }

    fn instantiate(ctx: InstantiateContext<'_>) -> Result<Self, ModelError> {
        Ok(Self::load(ctx.resources.as_deref(), ctx.instance_name)?.1)
    }

    fn load(resources: Option<&Path>, _: &str) -> Result<(ModelDescription, Self), ModelError> {
        Self::from_config(A::configure(resources)?)
    }

    fn get_real(&self, vr: ValueRef) -> Result<f64, ModelError> {
        let (key, i) = self.find(vr, VarType::Real)?;
        self.model
            .real(key, i)
            .ok_or_else(|| ModelError::new(format!("no Real variable {vr}")))
    }

    fn set_real(&mut self, vr: ValueRef, value: f64) -> Result<(), ModelError> {
        let (key, i) = self.find(vr, VarType::Real)?;
        match self.model.set_real(key, i, value)? {
            true => Ok(()),
            false => Err(ModelError::new(format!("Real variable {vr} cannot be set"))),
        }
    }

    fn get_boolean(&self, vr: ValueRef) -> Result<bool, ModelError> {
        let (key, i) = self.find(vr, VarType::Boolean)?;
        self.model
            .boolean(key, i)
            .ok_or_else(|| ModelError::new(format!("no Boolean variable {vr}")))
    }

    fn set_real_input_derivative(
        &mut self,
        vr: ValueRef,
        order: i32,
        value: f64,
    ) -> Result<(), ModelError> {
        let (key, i) = self
            .find(vr, VarType::Real)
            .map_err(|_| ModelError::new(format!("vr {vr} is not an input")))?;
        self.model.set_input_derivative(key, i, order, value)
    }

    fn setup_experiment(&mut self, start: f64, _stop: Option<f64>, _tolerance: Option<f64>) {
        self.model.start_at(start);
    }

    fn exit_initialization_mode(&mut self, log: &dyn Log) -> Result<(), ModelError> {
        self.model.initialise(log)
    }

    fn do_step(&mut self, t: f64, h: f64, log: &dyn Log) -> Result<StepOutcome, ModelError> {
        self.model.step(t, h, log)
    }

    fn reset(&mut self) -> Result<(), ModelError> {
        self.model = A::new(&self.cfg)?;
        Ok(())
    }

    fn time(&self) -> f64 {
        self.model.state().time()
    }

    fn get_state(&self) -> A::State {
        self.model.state().clone()
    }

    fn set_state(&mut self, state: &A::State) {
        self.model.restore(state);
    }

    fn serialize_state(state: &A::State) -> Vec<u8> {
        bytes::seal_value(A::IDENTIFIER, A::STATE_FORMAT_VERSION, state)
    }

    fn deserialize_state(b: &[u8]) -> Result<A::State, ModelError> {
        bytes::open_value(A::IDENTIFIER, A::STATE_FORMAT_VERSION, b).map_err(ModelError::new)
    }
}
