//! The model side of the export layer: what a model provides, in plain Rust (no C types).
//!
//! A model describes its variables once ([`ModelDescription`]), answers get/set by value reference,
//! initialises, steps, and hands out its state as a cloneable value and as versioned bytes. The
//! runtime in [`crate::runtime`] does everything FMI-specific around it: the call-sequence table,
//! null-pointer and value-reference checks, causality rules, logging and panic containment.

use std::fmt;
use std::path::{Path, PathBuf};

/// FMI value reference.
pub type ValueRef = u32;

/// Position of `vr` in an array variable `name[1..=n]` whose value references are
/// `base .. base + n` (the layout the project's FMUs use for their interface arrays).
pub fn array_index(vr: ValueRef, base: ValueRef, n: usize) -> Option<usize> {
    (vr >= base && vr < base + n as u32).then(|| (vr - base) as usize)
}

/// Name of the Boolean parameter that switches fmi2GetDirectionalDerivative from the
/// communication-point derivative (false, the FMI 2.0 meaning) to the derivative of the step just
/// taken (true), see [`ModelDescription::provide_derivatives`].
pub const STEP_JACOBIAN: &str = "step_jacobian";
/// Its value reference (of type Boolean).
pub const STEP_JACOBIAN_VR: ValueRef = 3000;

/// Base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarType {
    /// FMI base type `Real`.
    Real,
    /// FMI base type `Integer`.
    Integer,
    /// FMI base type `Boolean`.
    Boolean,
    /// FMI base type `String`.
    String,
}

impl VarType {
    /// Element name in modelDescription.xml.
    pub fn xml_name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }
}

/// FMI 2.0 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// causality `parameter`.
    Parameter,
    /// causality `calculatedParameter`.
    CalculatedParameter,
    /// causality `input`.
    Input,
    /// causality `output`.
    Output,
    /// causality `local`.
    Local,
    /// causality `independent`.
    Independent,
}

impl Causality {
    /// The attribute value (or element name) in modelDescription.xml.
    pub fn xml_name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// variability `constant`.
    Constant,
    /// variability `fixed`.
    Fixed,
    /// variability `tunable`.
    Tunable,
    /// variability `discrete`.
    Discrete,
    /// variability `continuous`.
    Continuous,
}

impl Variability {
    /// The attribute value (or element name) in modelDescription.xml.
    pub fn xml_name(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// FMI 2.0 `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    /// initial `exact`.
    Exact,
    /// initial `approx`.
    Approx,
    /// initial `calculated`.
    Calculated,
}

impl Initial {
    /// The attribute value (or element name) in modelDescription.xml.
    pub fn xml_name(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

/// A start value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A value of type Real.
    Real(f64),
    /// A value of type Integer.
    Integer(i32),
    /// A value of type Boolean.
    Boolean(bool),
    /// A value of type String.
    String(String),
}

impl Value {
    /// The base type of the value.
    pub fn var_type(&self) -> VarType {
        match self {
            Value::Real(_) => VarType::Real,
            Value::Integer(_) => VarType::Integer,
            Value::Boolean(_) => VarType::Boolean,
            Value::String(_) => VarType::String,
        }
    }
}

/// One scalar variable of the model. Arrays are scalars named `name[i]`, 1-based.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Name (arrays: `base[i]`, 1-based).
    pub name: String,
    /// Value reference.
    pub vr: ValueRef,
    /// Base type.
    pub ty: VarType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// The `initial` attribute, if written.
    pub initial: Option<Initial>,
    /// Start value (parameters and inputs).
    pub start: Option<Value>,
    /// Description text.
    pub description: String,
    /// Unit name, declared in UnitDefinitions.
    pub unit: Option<String>,
    /// Output dependencies (value references of inputs this output depends on directly);
    /// `None` means "unknown, depends on everything" and is written without the attribute.
    pub dependencies: Option<Vec<ValueRef>>,
}

impl Variable {
    fn new(name: &str, vr: ValueRef, ty: VarType, causality: Causality, var: Variability) -> Self {
        Variable {
            name: name.to_owned(),
            vr,
            ty,
            causality,
            variability: var,
            initial: None,
            start: None,
            description: String::new(),
            unit: None,
            dependencies: None,
        }
    }

    /// A tunable or fixed parameter with a start value (`initial="exact"` implied).
    pub fn parameter(name: &str, vr: ValueRef, start: Value, variability: Variability) -> Self {
        let mut v = Variable::new(
            name,
            vr,
            start.var_type(),
            Causality::Parameter,
            variability,
        );
        v.start = Some(start);
        v
    }

    /// A calculated parameter (computed at exit of initialisation, e.g. interface node coordinates).
    pub fn calculated_parameter(name: &str, vr: ValueRef, ty: VarType) -> Self {
        let mut v = Variable::new(
            name,
            vr,
            ty,
            Causality::CalculatedParameter,
            Variability::Fixed,
        );
        v.initial = Some(Initial::Calculated);
        v
    }

    /// A continuous (Real) or discrete (other types) input with its start value.
    pub fn input(name: &str, vr: ValueRef, start: Value) -> Self {
        let var = if start.var_type() == VarType::Real {
            Variability::Continuous
        } else {
            Variability::Discrete
        };
        let mut v = Variable::new(name, vr, start.var_type(), Causality::Input, var);
        v.start = Some(start);
        v
    }

    /// An output computed by the model (`initial="calculated"`, no start value).
    pub fn output(name: &str, vr: ValueRef, ty: VarType) -> Self {
        let var = if ty == VarType::Real {
            Variability::Continuous
        } else {
            Variability::Discrete
        };
        let mut v = Variable::new(name, vr, ty, Causality::Output, var);
        v.initial = Some(Initial::Calculated);
        v.dependencies = Some(Vec::new());
        v
    }

    /// With this description.
    pub fn with_description(mut self, d: &str) -> Self {
        self.description = d.to_owned();
        self
    }

    /// With this unit.
    pub fn with_unit(mut self, u: &str) -> Self {
        self.unit = Some(u.to_owned());
        self
    }

    /// With these output dependencies (`None`: unknown).
    pub fn with_dependencies(mut self, deps: Option<Vec<ValueRef>>) -> Self {
        self.dependencies = deps;
        self
    }

    /// The `initial` attribute as modelDescription.xml writes it (FMI 2.0 and 3.0 alike): none
    /// for inputs (exact, the only value allowed) and for exact parameters (the default).
    pub fn written_initial(&self) -> Option<Initial> {
        self.initial.filter(|&init| {
            self.causality != Causality::Input
                && !(self.causality == Causality::Parameter && init == Initial::Exact)
        })
    }

    /// May the host set this variable at all (FMI 2.0 standard 2.2.7)?
    pub fn is_settable(&self) -> bool {
        matches!(self.causality, Causality::Parameter | Causality::Input)
            && self.variability != Variability::Constant
    }
}

/// A unit declared in `UnitDefinitions` (a name only: our quantities are dimensionless or SI).
#[derive(Debug, Clone, PartialEq)]
pub struct Unit {
    /// Name (arrays: `base[i]`, 1-based).
    pub name: String,
}

/// The default experiment of the modelDescription.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DefaultExperiment {
    /// startTime.
    pub start_time: f64,
    /// stopTime.
    pub stop_time: f64,
    /// stepSize (the communication step a plain host uses).
    pub step_size: f64,
    /// tolerance, if any.
    pub tolerance: Option<f64>,
}

/// Everything needed to write modelDescription.xml and to run the checks of the runtime.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelDescription {
    /// modelName.
    pub model_name: String,
    /// modelIdentifier (the binary is `<id>.so`).
    pub model_identifier: String,
    /// Description text.
    pub description: String,
    /// generationTool.
    pub generation_tool: String,
    /// version.
    pub version: String,
    /// canInterpolateInputs: the model uses input derivatives.
    pub can_interpolate_inputs: bool,
    /// providesDirectionalDerivative: the model answers fmi2GetDirectionalDerivative
    /// ([`Model::directional_derivative`]).
    pub provides_directional_derivative: bool,
    /// Model-defined log categories (name, description), in addition to the standard ones.
    pub log_categories: Vec<(String, String)>,
    /// DefaultExperiment.
    pub default_experiment: DefaultExperiment,
    /// Every scalar variable, in modelDescription order.
    pub variables: Vec<Variable>,
    /// The text of the resources that configure the model (the embedded scene, in its canonical
    /// form), empty if none: not written into modelDescription.xml, but part of the GUID, so that
    /// FMUs with equal variables but other resources (another scene) have other GUIDs.
    pub resources_identity: String,
    /// The named sizes of the model's arrays ([`Self::declare_size`]): FMI 3.0 declares each as a
    /// structural parameter and the arrays it sizes as array variables with a `<Dimension>` that
    /// refers to it; FMI 2.0 does not see them (its arrays are scalars `name[i]`).
    pub sizes: Vec<ArraySize>,
}

/// A named size of arrays (FMI 3.0: a structural parameter of type UInt64).
#[derive(Debug, Clone, PartialEq)]
pub struct ArraySize {
    /// Name of the structural parameter, e.g. `n_interface`.
    pub name: String,
    /// Description text.
    pub description: String,
    /// Its value: the number of elements of every array it sizes.
    pub len: usize,
    /// The base names of the arrays it sizes (variables `base[1]..base[len]`).
    pub arrays: Vec<String>,
}

impl ModelDescription {
    /// The standard categories every FMU of the project declares, before the model's own.
    pub const STANDARD_LOG_CATEGORIES: [(&'static str, &'static str); 5] = [
        ("logStatusError", "Errors (always reported)"),
        ("logStatusWarning", "Warnings"),
        ("logStatusDiscard", "Steps the model could not complete"),
        ("logStatusFatal", "Fatal errors: the instance is unusable"),
        ("logAll", "Everything, including per-call tracing"),
    ];

    /// Declare the step derivatives of the Real output array `output` (variables named
    /// `output[i]`) with respect to the Real input array `input`, offered behind the Boolean
    /// parameter [`STEP_JACOBIAN`] (fixed, start false) and `providesDirectionalDerivative`.
    ///
    /// No `<ModelStructure>` dependency is declared: for Co-Simulation a dependency means that the
    /// output at a communication point changes with the input at the same point, and it does not
    /// (an input acts only through the next fmi2DoStep). With `step_jacobian` false (a standard
    /// host) fmi2GetDirectionalDerivative answers that communication-point derivative, zero; with
    /// it true it answers `d output(t + h) / d input` of the step just taken, the Jacobian of a
    /// master's step coupling (docs/FMI_HOSTS.md), see [`crate::Fmu`].
    pub fn provide_derivatives(&mut self, output: &str, input: &str) {
        let description = format!(
            "true: fmi2GetDirectionalDerivative answers d {output}[i] / d {input}[j] of the \
             communication step just taken (the outputs after the step, the inputs held over it); \
             false (the default, FMI 2.0): the derivative at one communication point, zero (an \
             input acts only through the next step, so no output depends on an input)"
        );
        self.variables.push(
            Variable::parameter(
                STEP_JACOBIAN,
                STEP_JACOBIAN_VR,
                Value::Boolean(false),
                Variability::Fixed,
            )
            .with_description(&description),
        );
        self.provides_directional_derivative = true;
    }

    /// Name the size `len` of the arrays `arrays` (base names of variables `base[1]..base[len]`)
    /// `name`: in FMI 3.0 a structural parameter (fixed by the embedded scene: a host may set it
    /// to its value only) that the arrays' `<Dimension>` refers to. Arrays not named here are
    /// written with a fixed dimension.
    pub fn declare_size(&mut self, name: &str, description: &str, len: usize, arrays: &[&str]) {
        self.sizes.push(ArraySize {
            name: name.to_owned(),
            description: description.to_owned(),
            len,
            arrays: arrays.iter().map(|a| (*a).to_owned()).collect(),
        });
    }

    /// All declared log categories: standard ones first, then the model's.
    pub fn all_log_categories(&self) -> Vec<(String, String)> {
        let mut v: Vec<(String, String)> = Self::STANDARD_LOG_CATEGORIES
            .iter()
            .map(|(a, b)| (a.to_string(), b.to_string()))
            .collect();
        v.extend(self.log_categories.iter().cloned());
        v
    }

    /// Units used by any variable, deduplicated in order of first use.
    pub fn units(&self) -> Vec<Unit> {
        let mut out: Vec<Unit> = Vec::new();
        for v in &self.variables {
            if let Some(u) = &v.unit {
                if !out.iter().any(|x| &x.name == u) {
                    out.push(Unit { name: u.clone() });
                }
            }
        }
        out
    }

    /// A deterministic GUID: a 128-bit FNV-1a hash of everything that identifies the FMU, the
    /// whole modelDescription.xml (written with an empty `guid` attribute: the GUID cannot hash
    /// itself) and [`Self::resources_identity`] (the embedded scene), formatted as
    /// `{8-4-4-4-12}`. Two builds of the same scene give the same GUID; any change of the
    /// modelDescription (variables, DefaultExperiment, description, version, ...) or of the
    /// embedded scene changes it.
    pub fn guid(&self) -> String {
        let mut h = Fnv128::new();
        h.write(crate::description::to_xml_with_guid(self, "").as_bytes());
        h.write(self.resources_identity.as_bytes());
        let x = h.finish();
        let hex = format!("{x:032x}");
        format!(
            "{{{}-{}-{}-{}-{}}}",
            &hex[0..8],
            &hex[8..12],
            &hex[12..16],
            &hex[16..20],
            &hex[20..32]
        )
    }

    /// The variable with value reference `vr` and type `ty`.
    pub fn variable(&self, vr: ValueRef, ty: VarType) -> Option<&Variable> {
        self.variables.iter().find(|v| v.vr == vr && v.ty == ty)
    }

    /// Check the table for mistakes a host would reject (duplicate names or value references,
    /// inputs without start values, outputs with start values).
    pub fn check(&self) -> Result<(), ModelError> {
        let mut names = std::collections::HashSet::new();
        let mut vrs = std::collections::HashSet::new();
        for v in &self.variables {
            if !names.insert(v.name.as_str()) {
                return Err(ModelError::new(format!(
                    "duplicate variable name {}",
                    v.name
                )));
            }
            if !vrs.insert((v.vr, v.ty)) {
                return Err(ModelError::new(format!(
                    "duplicate value reference {} for {:?} ({})",
                    v.vr, v.ty, v.name
                )));
            }
            let needs_start = matches!(v.causality, Causality::Parameter | Causality::Input);
            if needs_start != v.start.is_some() {
                return Err(ModelError::new(format!(
                    "{}: parameters and inputs need a start value, calculated variables must not have one",
                    v.name
                )));
            }
            if let Some(s) = &v.start {
                if s.var_type() != v.ty {
                    return Err(ModelError::new(format!(
                        "{}: start value of the wrong type",
                        v.name
                    )));
                }
            }
        }
        Ok(())
    }
}

/// 128-bit FNV-1a (no dependency, stable across platforms).
struct Fnv128(u128);

impl Fnv128 {
    const OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
    const PRIME: u128 = 0x0000000001000000000000000000013B;
    fn new() -> Self {
        Fnv128(Self::OFFSET)
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 ^= b as u128;
            self.0 = self.0.wrapping_mul(Self::PRIME);
        }
        // Separator so that ("ab","c") and ("a","bc") differ.
        self.0 ^= 0xff;
        self.0 = self.0.wrapping_mul(Self::PRIME);
    }
    fn finish(&self) -> u128 {
        self.0
    }
}

/// An error a model reports; the runtime logs the message and returns fmi2Error.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelError {
    /// What went wrong (logged by the runtime).
    pub message: String,
}

impl ModelError {
    /// An error with this message.
    pub fn new(message: impl Into<String>) -> Self {
        ModelError {
            message: message.into(),
        }
    }
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for ModelError {}

/// How a step ended.
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    /// The step reached `t + h`.
    Complete,
    /// The model cannot continue (e.g. the bubble collapsed or its surface became invalid). The
    /// state stays at `last_time`; the runtime returns fmi2Discard and reports terminated.
    Discard {
        /// The time of the state the model stays at.
        last_time: f64,
        /// Why (logged with fmi2Discard).
        reason: String,
    },
}

/// Severity of a log message sent by a model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LogLevel {
    /// Severity Info.
    Info,
    /// Severity Warning.
    Warning,
    /// Severity Error.
    Error,
}

/// Where a model sends its messages; the runtime implements it on top of the host's callback and
/// the categories the host enabled. Models never see C types.
pub trait Log {
    /// Log `message` in `category` (one of the declared categories).
    fn log(&self, level: LogLevel, category: &str, message: &str);
    /// Is the category enabled? (lets a model skip formatting expensive messages)
    fn enabled(&self, category: &str) -> bool;
}

/// A logger that drops everything (for in-process use of a model).
pub struct NullLog;

impl Log for NullLog {
    fn log(&self, _: LogLevel, _: &str, _: &str) {}
    fn enabled(&self, _: &str) -> bool {
        false
    }
}

/// What the runtime gives a model at instantiation.
pub struct InstantiateContext<'a> {
    /// The instance name the host gave.
    pub instance_name: &'a str,
    /// The FMU's `resources/` folder, decoded from the resource location URI.
    pub resources: Option<PathBuf>,
    /// Description text.
    pub description: &'a ModelDescription,
}

/// The model trait. Everything is plain Rust; the runtime checks value references, types,
/// causality and the call sequence before calling in, so a model only sees valid requests
/// (value references it declared, with the declared type, at a legal moment).
pub trait Model: Sized + Send + 'static {
    /// A snapshot of everything that evolves in time (cheap to clone: FMU state and rollback).
    type State: Clone + Send + 'static;
    /// Version of the serialised state format; bytes of another version are rejected.
    const STATE_FORMAT_VERSION: u32;

    /// The variable table for the FMU whose resources are in `resources` (the packed scene).
    /// Called by the packer (to write modelDescription.xml) and at instantiation (GUID check).
    fn describe(resources: Option<&Path>) -> Result<ModelDescription, ModelError>;

    /// Build an instance for the FMU whose resources are in `ctx.resources`.
    fn instantiate(ctx: InstantiateContext<'_>) -> Result<Self, ModelError>;

    /// Read the resources once and return the description together with an instance built from
    /// the same configuration; `fmi2Instantiate` and the master's in-process path call this. The
    /// default calls [`Model::describe`] and then [`Model::instantiate`] (two reads of the
    /// resources); a model whose resources are expensive to read overrides it.
    fn load(
        resources: Option<&Path>,
        instance_name: &str,
    ) -> Result<(ModelDescription, Self), ModelError> {
        let description = Self::describe(resources)?;
        let model = Self::instantiate(InstantiateContext {
            instance_name,
            resources: resources.map(Path::to_owned),
            description: &description,
        })?;
        Ok((description, model))
    }

    /// The value of a Real variable.
    fn get_real(&self, vr: ValueRef) -> Result<f64, ModelError>;
    /// Set a Real variable (a parameter or input).
    fn set_real(&mut self, vr: ValueRef, value: f64) -> Result<(), ModelError>;
    /// The value of an Integer variable.
    fn get_integer(&self, vr: ValueRef) -> Result<i32, ModelError> {
        Err(ModelError::new(format!("no Integer variable {vr}")))
    }
    /// Set an Integer variable.
    fn set_integer(&mut self, vr: ValueRef, _value: i32) -> Result<(), ModelError> {
        Err(ModelError::new(format!("no Integer variable {vr}")))
    }
    /// The value of a Boolean variable.
    fn get_boolean(&self, vr: ValueRef) -> Result<bool, ModelError> {
        Err(ModelError::new(format!("no Boolean variable {vr}")))
    }
    /// Set a Boolean variable.
    fn set_boolean(&mut self, vr: ValueRef, _value: bool) -> Result<(), ModelError> {
        Err(ModelError::new(format!("no Boolean variable {vr}")))
    }
    /// The value of a String variable.
    fn get_string(&self, vr: ValueRef) -> Result<String, ModelError> {
        Err(ModelError::new(format!("no String variable {vr}")))
    }
    /// Set a String variable.
    fn set_string(&mut self, vr: ValueRef, _value: &str) -> Result<(), ModelError> {
        Err(ModelError::new(format!("no String variable {vr}")))
    }
    /// Derivative of order `order` (>= 1) of a Real input, valid from the current time on.
    /// Only called when the description declares `can_interpolate_inputs`.
    fn set_real_input_derivative(
        &mut self,
        vr: ValueRef,
        order: i32,
        _value: f64,
    ) -> Result<(), ModelError> {
        Err(ModelError::new(format!(
            "input derivatives of order {order} are not supported (vr {vr})"
        )))
    }

    /// fmi2GetDirectionalDerivative: `dz = (d unknowns / d knowns) dv` of the step just taken
    /// (the linearised response of the last completed communication step to its inputs, the
    /// other inputs and the state at the step's start held). Only called when the description
    /// declares `provides_directional_derivative`; the adapters' [`crate::Fmu`] calls it only with
    /// the parameter [`STEP_JACOBIAN`] true and answers zero, the communication point's
    /// derivative, otherwise ([`ModelDescription::provide_derivatives`]); the runtime has checked that `unknowns` are
    /// Real outputs, `knowns` Real inputs and `dv` finite (`dv.len() == knowns.len()`,
    /// `dz.len() == unknowns.len()`).
    fn directional_derivative(
        &mut self,
        _unknowns: &[ValueRef],
        _knowns: &[ValueRef],
        _dv: &[f64],
        _dz: &mut [f64],
    ) -> Result<(), ModelError> {
        Err(ModelError::new(
            "directional derivatives are not provided by this model",
        ))
    }

    /// fmi2SetupExperiment: start time, stop time and tolerance if defined.
    fn setup_experiment(&mut self, _start: f64, _stop: Option<f64>, _tolerance: Option<f64>) {}
    /// fmi2EnterInitializationMode.
    fn enter_initialization_mode(&mut self, _log: &dyn Log) -> Result<(), ModelError> {
        Ok(())
    }
    /// Compute the initial state from the parameters set so far (docs/FMI_NOTES.md, "The shared
    /// library": parameters may be set before or inside Initialization Mode).
    fn exit_initialization_mode(&mut self, log: &dyn Log) -> Result<(), ModelError>;
    /// fmi2DoStep: advance from `t` to `t + h` (sub-stepping as the model needs).
    fn do_step(&mut self, t: f64, h: f64, log: &dyn Log) -> Result<StepOutcome, ModelError>;
    /// The first non-finite value of the state that the declared variables do not show, named
    /// (`None`: all finite). The runtime asks after every completed step, then reads every Real
    /// output and calculated parameter itself, and discards a step that left a non-finite value
    /// (fmi2Discard with it as the reason): never a non-finite state behind fmi2OK.
    fn non_finite(&self) -> Option<String> {
        None
    }
    /// Back to the state right after instantiation (parameters at their start values).
    fn reset(&mut self) -> Result<(), ModelError>;
    /// The model's current time.
    fn time(&self) -> f64;

    /// A snapshot of the state (fmi2GetFMUstate).
    fn get_state(&self) -> Self::State;
    /// Restore a snapshot (fmi2SetFMUstate). A model whose restore can fail (a state that does not
    /// fit, a solver to rebuild) overrides [`Model::restore_state`]; this infallible form is for
    /// in-process callers restoring their own snapshots.
    fn set_state(&mut self, state: &Self::State);
    /// Check that `state` fits this instance (lengths of its arrays, finite values) without
    /// changing anything; the runtime asks before accepting a deserialised state.
    fn check_state(&self, _state: &Self::State) -> Result<(), ModelError> {
        Ok(())
    }
    /// Restore a snapshot, refusing one that does not fit ([`Model::check_state`]) and rebuilding
    /// whatever the state needs (a fresh instance restores a state saved by another process);
    /// on an error the instance is unchanged. The runtime's fmi2SetFMUstate calls this.
    fn restore_state(&mut self, state: &Self::State) -> Result<(), ModelError> {
        self.check_state(state)?;
        self.set_state(state);
        Ok(())
    }
    /// The snapshot as bytes without pointers (fmi2SerializeFMUstate).
    fn serialize_state(state: &Self::State) -> Vec<u8>;
    /// Inverse of `serialize_state`; refuses bytes of another model, version or a corrupted state.
    fn deserialize_state(bytes: &[u8]) -> Result<Self::State, ModelError>;
}

#[cfg(test)]
mod tests {
    use super::*;

    fn description() -> ModelDescription {
        ModelDescription {
            model_name: "m (scene a)".into(),
            model_identifier: "m".into(),
            description: "a test model".into(),
            generation_tool: "test".into(),
            version: "1.0".into(),
            can_interpolate_inputs: false,
            provides_directional_derivative: false,
            log_categories: Vec::new(),
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 1.0,
                step_size: 0.1,
                tolerance: None,
            },
            variables: Vec::new(),
            resources_identity: "[case]\nname = \"a\"\n".into(),
            sizes: Vec::new(),
        }
    }

    /// The GUID hashes the whole modelDescription and the resources: a change of anything a host
    /// can see in modelDescription.xml, or of the embedded scene alone, changes it; the
    /// modelDescription.xml carries it.
    #[test]
    fn the_guid_changes_with_the_model_description_and_the_resources() {
        let d = description();
        let g = d.guid();
        assert_eq!(g, description().guid(), "deterministic");
        assert_eq!(g.len(), 38);
        assert!(crate::description::to_xml(&d).contains(&format!("guid=\"{g}\"")));
        type Change = (&'static str, fn(&mut ModelDescription));
        let changes: [Change; 6] = [
            ("stopTime", |d| d.default_experiment.stop_time = 2.0),
            ("stepSize", |d| d.default_experiment.step_size = 0.05),
            ("description", |d| d.description.push('.')),
            ("modelName", |d| d.model_name = "m (scene b)".into()),
            ("a log category", |d| {
                d.log_categories.push(("logX".into(), "x".into()))
            }),
            ("the embedded scene only", |d| {
                d.resources_identity = "[case]\nname = \"b\"\n".into()
            }),
        ];
        for (what, change) in changes {
            let mut e = description();
            change(&mut e);
            assert_ne!(e.guid(), g, "{what} changed, the GUID did not");
        }
    }
}
