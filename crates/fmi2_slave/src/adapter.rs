//! The common body of the project's FMU models: an [`Adapter`] declares its configuration (read
//! once), its variable [`Table`] and the model-specific calls; [`Fmu`] implements [`Model`] for
//! it once (loading, the table lookups of get/set, reset, the sealed state serialisation of
//! [`crate::bytes`]), so that adapters do not repeat that machinery.

use crate::bytes::{self, Decode, Encode};
use crate::model::{
    Causality, InstantiateContext, Log, Model, ModelDescription, ModelError, StepOutcome, ValueRef,
    VarType,
};
use crate::table::Table;
use std::path::Path;
use std::sync::Arc;

/// The FMU state of an adapter: cheap to clone, serialised by [`Encode`] / [`Decode`].
pub trait AdapterState: Clone + Send + Encode + Decode + 'static {
    /// The model time of the state.
    fn time(&self) -> f64;
}

/// The first non-finite value among named arrays, as `name[i] = value` (`None`: all finite):
/// the one rule behind the adapters' state and output checks.
pub fn first_non_finite<'a>(
    fields: impl IntoIterator<Item = (&'a str, &'a [f64])>,
) -> Option<String> {
    fields.into_iter().find_map(|(name, xs)| {
        let i = xs.iter().position(|x| !x.is_finite())?;
        Some(if xs.len() == 1 {
            format!("{name} = {}", xs[i])
        } else {
            format!("{name}[{}] = {}", i + 1, xs[i])
        })
    })
}

/// Refuse a directional derivative other than of the `of` array with respect to the `wrt` array
/// (each adapter's derivative covers its one interface pair); `of` and `wrt` carry the keys and
/// their names for the message.
pub fn check_derivative_pair<K: Copy + PartialEq + std::fmt::Debug>(
    unknowns: &[(K, usize)],
    knowns: &[(K, usize)],
    of: (K, &str),
    wrt: (K, &str),
) -> Result<(), ModelError> {
    if let Some(&(k, _)) = unknowns.iter().find(|(k, _)| *k != of.0) {
        return Err(ModelError::new(format!(
            "only the derivatives of {}[i] are provided, not of {k:?}",
            of.1
        )));
    }
    if let Some(&(k, _)) = knowns.iter().find(|(k, _)| *k != wrt.0) {
        return Err(ModelError::new(format!(
            "only derivatives with respect to {}[j] are provided, not to {k:?}",
            wrt.1
        )));
    }
    Ok(())
}

/// Check that the array `name` has `n` elements, all finite (a state read back from bytes or
/// taken from another instance).
pub fn check_array(name: &str, xs: &[f64], n: usize) -> Result<(), String> {
    if xs.len() != n {
        return Err(format!(
            "{name} has {} elements, this instance has {n}",
            xs.len()
        ));
    }
    match first_non_finite([(name, xs)]) {
        Some(bad) => Err(format!("{bad} is not finite")),
        None => Ok(()),
    }
}

/// The FMU state of an [`Fmu`]: the adapter's state plus the value of every Real parameter (an
/// FMU state holds all variables, FMI 2.0 standard 2.1.8, so a fresh instance restores the
/// parameters a state was computed with).
#[derive(Debug, Clone)]
pub struct WithParameters<S> {
    /// The Real parameters in modelDescription order (arrays expanded).
    pub params: Vec<f64>,
    /// The adapter's state.
    pub model: S,
}

impl<S: AdapterState> Encode for WithParameters<S> {
    fn encode(&self, w: &mut crate::bytes::Writer) {
        w.put(&self.params).put(&self.model);
    }
}

impl<S: AdapterState> Decode for WithParameters<S> {
    fn decode(r: &mut crate::bytes::Reader<'_>) -> Result<Self, String> {
        Ok(WithParameters {
            params: r.get()?,
            model: r.get()?,
        })
    }
}

/// A validated configuration: what an adapter reads once from the FMU's resources.
pub trait Config: Send + Sync + 'static {
    /// The key type of the variable table.
    type Key: Copy + Send + Sync + 'static;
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
    /// The directional derivative of the step just taken (see [`Model::directional_derivative`]):
    /// `dz = (d unknowns / d knowns) dv`, the variables as table keys. Only called when the
    /// description declares `provides_directional_derivative`.
    #[allow(clippy::type_complexity)]
    fn directional_derivative(
        &mut self,
        unknowns: &[(<Self::Config as Config>::Key, usize)],
        knowns: &[(<Self::Config as Config>::Key, usize)],
        dv: &[f64],
        dz: &mut [f64],
    ) -> Result<(), ModelError> {
        let _ = (unknowns, knowns, dv, dz);
        Err(ModelError::new(
            "directional derivatives are not provided by this model",
        ))
    }
    /// The experiment's start time.
    fn start_at(&mut self, t: f64);
    /// Compute the initial state.
    fn initialise(&mut self, log: &dyn Log) -> Result<(), ModelError>;
    /// One communication step.
    fn step(&mut self, t: f64, h: f64, log: &dyn Log) -> Result<StepOutcome, ModelError>;
    /// The FMU state (its time is the model's time).
    fn state(&self) -> &Self::State;
    /// Check that a state fits this instance: array lengths, finite values, tags (a state read
    /// from bytes, or one of another instance). Called before [`Adapter::restore`].
    fn check_state(&self, s: &Self::State) -> Result<(), String>;
    /// Restore an FMU state that passed [`Adapter::check_state`], with the parameters already
    /// set to the state's: rebuild what the state needs (the solver of a fresh instance, or of
    /// other parameters), so that the next step continues exactly.
    fn restore(&mut self, s: &Self::State) -> Result<(), ModelError>;
    /// The first non-finite value of the state after a completed step, named (see
    /// [`first_non_finite`]); the declared outputs are checked by the runtime itself, see
    /// [`Model::non_finite`].
    fn non_finite(&self) -> Option<String>;
}

/// An [`Adapter`] with its shared configuration: the [`Model`] the FMU crates export.
pub struct Fmu<A: Adapter> {
    cfg: Arc<A::Config>,
    model: A,
    /// The Real parameters (key, array position), in modelDescription order.
    params: Vec<(<A::Config as Config>::Key, usize)>,
    /// The unknowns of the last fmi2GetDirectionalDerivative with their keys, and the knowns'
    /// keys: a master asks for a Jacobian column by column, the same unknowns with one known
    /// each (a table search per reference and call was about 3 % of an implicit run).
    derivative_keys: DerivativeKeys<<A::Config as Config>::Key>,
    /// The Boolean parameter `step_jacobian` of a model that provides derivatives: false, the
    /// directional derivative is the communication point's (zero); true, the step's.
    step_jacobian: bool,
}

/// The resolved value references of a directional derivative.
struct DerivativeKeys<K> {
    unknown_vrs: Vec<ValueRef>,
    unknowns: Vec<(K, usize)>,
    knowns: Vec<(K, usize)>,
}

impl<A: Adapter> Fmu<A> {
    /// An instance of a configuration (an FMU's, read from its resources).
    pub fn from_config(cfg: A::Config) -> Result<(ModelDescription, Self), ModelError> {
        Self::from_shared(Arc::new(cfg))
    }

    /// An instance of a shared configuration (the in-process path: the configuration of the
    /// master's plan, converted from its scene once).
    pub fn from_shared(cfg: Arc<A::Config>) -> Result<(ModelDescription, Self), ModelError> {
        let model = A::new(&cfg)?;
        let (table, desc) = cfg.declared();
        let params = desc
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Parameter && v.ty == VarType::Real)
            .map(|v| {
                table.find(v.vr, VarType::Real).ok_or_else(|| {
                    ModelError::new(format!("parameter {} is not in the table", v.name))
                })
            })
            .collect::<Result<_, _>>()?;
        let derivative_keys = DerivativeKeys {
            unknown_vrs: Vec::new(),
            unknowns: Vec::new(),
            knowns: Vec::new(),
        };
        Ok((
            desc.clone(),
            Fmu {
                cfg,
                model,
                params,
                derivative_keys,
                step_jacobian: false,
            },
        ))
    }

    fn param_values(&self) -> Vec<f64> {
        self.params
            .iter()
            .map(|&(k, i)| self.model.real(k, i).unwrap_or(f64::NAN))
            .collect()
    }

    /// Is `vr` the Boolean parameter `step_jacobian` (declared by
    /// [`ModelDescription::provide_derivatives`])?
    fn is_step_jacobian(&self, vr: ValueRef) -> bool {
        let desc = self.cfg.declared().1;
        vr == crate::model::STEP_JACOBIAN_VR
            && desc
                .variable(vr, VarType::Boolean)
                .is_some_and(|v| v.name == crate::model::STEP_JACOBIAN)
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
    type State = WithParameters<A::State>;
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
        if self.is_step_jacobian(vr) {
            return Ok(self.step_jacobian);
        }
        let (key, i) = self.find(vr, VarType::Boolean)?;
        self.model
            .boolean(key, i)
            .ok_or_else(|| ModelError::new(format!("no Boolean variable {vr}")))
    }

    fn set_boolean(&mut self, vr: ValueRef, value: bool) -> Result<(), ModelError> {
        if self.is_step_jacobian(vr) {
            self.step_jacobian = value;
            return Ok(());
        }
        Err(ModelError::new(format!(
            "Boolean variable {vr} cannot be set"
        )))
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

    fn directional_derivative(
        &mut self,
        unknowns: &[ValueRef],
        knowns: &[ValueRef],
        dv: &[f64],
        dz: &mut [f64],
    ) -> Result<(), ModelError> {
        if !self.step_jacobian {
            // FMI 2.0: the derivative at one communication point. Inputs set without a step change
            // no output (no output depends on an input, `<ModelStructure>`), so it is zero.
            dz.fill(0.0);
            return Ok(());
        }
        let table = self.cfg.declared().0;
        let find = |vr: ValueRef| {
            table
                .find(vr, VarType::Real)
                .ok_or_else(|| ModelError::new(format!("no {:?} variable {vr}", VarType::Real)))
        };
        let d = &mut self.derivative_keys;
        if d.unknown_vrs != unknowns {
            d.unknowns = unknowns
                .iter()
                .map(|&vr| find(vr))
                .collect::<Result<_, _>>()?;
            d.unknown_vrs = unknowns.to_vec();
        }
        d.knowns.clear();
        for &vr in knowns {
            d.knowns.push(find(vr)?);
        }
        self.model
            .directional_derivative(&d.unknowns, &d.knowns, dv, dz)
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

    fn non_finite(&self) -> Option<String> {
        self.model.non_finite()
    }

    fn reset(&mut self) -> Result<(), ModelError> {
        self.model = A::new(&self.cfg)?;
        self.step_jacobian = false;
        Ok(())
    }

    fn time(&self) -> f64 {
        self.model.state().time()
    }

    fn get_state(&self) -> WithParameters<A::State> {
        WithParameters {
            params: self.param_values(),
            model: self.model.state().clone(),
        }
    }

    /// In-process restore of a snapshot of this instance.
    ///
    /// # Panics
    /// If the snapshot does not fit (only a caller mixing up instances); the runtime uses
    /// [`Model::restore_state`], which refuses such a state with an error.
    fn set_state(&mut self, state: &WithParameters<A::State>) {
        if let Err(e) = self.restore_state(state) {
            panic!("set_state: {e}");
        }
    }

    fn check_state(&self, state: &WithParameters<A::State>) -> Result<(), ModelError> {
        check_array("the parameters", &state.params, self.params.len())
            .and_then(|()| self.model.check_state(&state.model))
            .map_err(|e| ModelError::new(format!("the state does not fit this instance: {e}")))
    }

    fn restore_state(&mut self, state: &WithParameters<A::State>) -> Result<(), ModelError> {
        self.check_state(state)?;
        let now = self.param_values();
        for (j, &(k, i)) in self.params.iter().enumerate() {
            let x = state.params[j];
            if x.to_bits() != now[j].to_bits() && !self.model.set_real(k, i, x)? {
                return Err(ModelError::new(format!(
                    "parameter {j} of the state cannot be set"
                )));
            }
        }
        match self.model.restore(&state.model) {
            Ok(()) => Ok(()),
            Err(e) => {
                // Leave the parameters as they were.
                for (j, &(k, i)) in self.params.iter().enumerate() {
                    let _ = self.model.set_real(k, i, now[j]);
                }
                Err(e)
            }
        }
    }

    fn serialize_state(state: &WithParameters<A::State>) -> Vec<u8> {
        bytes::seal_value(A::IDENTIFIER, A::STATE_FORMAT_VERSION, state)
    }

    fn deserialize_state(b: &[u8]) -> Result<WithParameters<A::State>, ModelError> {
        bytes::open_value(A::IDENTIFIER, A::STATE_FORMAT_VERSION, b).map_err(ModelError::new)
    }
}
