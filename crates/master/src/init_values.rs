//! The values `bubble-cosim run` sets on the participants before their first step (today the
//! structure's calculated `m_if[i]`, mapped onto the fluid's interface nodes, set on the fluid in
//! Initialization Mode), recorded by running the master's own [`crate::coupling::initialise`] on
//! the models linked in-process (the code of the FMUs' binaries, no FMU loaded). `pack` writes
//! them into the SSP as parameter bindings, so that an SSP host starts where the master starts.

use crate::participant::{Participant, ParticipantError, StateHandle, StepOutcome};
use fmi2_slave::{ModelDescription, VarType};
use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;

/// The values set on one participant before its first step: (variable name, value), each
/// variable once with the last value set, in the order of the first set.
pub type Settings = Vec<(String, f64)>;

/// A participant that forwards every call and records the Real values set on it until it leaves
/// Initialization Mode.
struct Recorder {
    inner: Box<dyn Participant>,
    names: HashMap<u32, String>,
    log: Rc<RefCell<Settings>>,
    initialised: bool,
}

impl Recorder {
    fn wrap(
        inner: Box<dyn Participant>,
        d: &ModelDescription,
        log: Rc<RefCell<Settings>>,
    ) -> Box<dyn Participant> {
        let names = d
            .variables
            .iter()
            .filter(|v| v.ty == VarType::Real)
            .map(|v| (v.vr, v.name.clone()))
            .collect();
        Box::new(Recorder {
            inner,
            names,
            log,
            initialised: false,
        })
    }
}

impl Participant for Recorder {
    fn name(&self) -> &str {
        self.inner.name()
    }
    fn real_vr(&self, name: &str) -> Option<u32> {
        self.inner.real_vr(name)
    }
    fn bool_vr(&self, name: &str) -> Option<u32> {
        self.inner.bool_vr(name)
    }
    fn can_interpolate_inputs(&self) -> bool {
        self.inner.can_interpolate_inputs()
    }
    fn enter_initialization(&mut self, start: f64, stop: f64) -> Result<(), ParticipantError> {
        self.inner.enter_initialization(start, stop)
    }
    fn exit_initialization(&mut self) -> Result<(), ParticipantError> {
        self.initialised = true;
        self.inner.exit_initialization()
    }
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), ParticipantError> {
        if !self.initialised {
            let mut log = self.log.borrow_mut();
            for (vr, &x) in vrs.iter().zip(values) {
                let name = self
                    .names
                    .get(vr)
                    .cloned()
                    .unwrap_or_else(|| vr.to_string());
                match log.iter_mut().find(|(n, _)| *n == name) {
                    Some(slot) => slot.1 = x,
                    None => log.push((name, x)),
                }
            }
        }
        self.inner.set_real(vrs, values)
    }
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), ParticipantError> {
        self.inner.get_real(vrs, values)
    }
    fn get_boolean(&mut self, vr: u32) -> Result<bool, ParticipantError> {
        self.inner.get_boolean(vr)
    }
    /// Not recorded: the only Boolean the master sets is `step_jacobian`, for its own Jacobian
    /// coupling; an SSP host must get the standard derivative (the parameter's start value).
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), ParticipantError> {
        self.inner.set_boolean(vr, value)
    }
    fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        values: &[f64],
    ) -> Result<(), ParticipantError> {
        self.inner.set_input_derivatives(vrs, values)
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, ParticipantError> {
        self.inner.do_step(t, h)
    }
    fn save_state(&mut self) -> Result<StateHandle, ParticipantError> {
        self.inner.save_state()
    }
    fn update_state(&mut self, s: StateHandle) -> Result<(), ParticipantError> {
        self.inner.update_state(s)
    }
    fn restore_state(&mut self, s: StateHandle) -> Result<(), ParticipantError> {
        self.inner.restore_state(s)
    }
    fn terminate(&mut self) -> Result<(), ParticipantError> {
        self.inner.terminate()
    }
}

/// What the master sets on each participant of the plan's scene before the first step, in the order of
/// `descriptions` (the fluid's, then the structure's: the modelDescriptions `pack` writes, whose
/// variable names the values are given by), with the models in-process.
pub fn initial_settings(
    plan: &crate::plan::Plan,
    descriptions: &[&ModelDescription],
) -> Result<Vec<Settings>, ParticipantError> {
    let sys = crate::system::build(plan, &crate::system::Backend::InProcess)?;
    recorded(sys, descriptions, plan.scene.time.t_end)
}

/// What [`crate::coupling::initialise`] sets on the participants of `sys` (any backend: a test
/// compares the in-process values with those set through the packed FMUs).
pub fn recorded(
    mut sys: crate::system::System,
    descriptions: &[&ModelDescription],
    t_end: f64,
) -> Result<Vec<Settings>, ParticipantError> {
    let logs: Vec<Rc<RefCell<Settings>>> = descriptions.iter().map(|_| Rc::default()).collect();
    if let Some(d) = descriptions.first() {
        sys.fluid = Recorder::wrap(sys.fluid, d, logs[0].clone());
    }
    if let Some(d) = descriptions.get(1) {
        if let Some(mut s) = sys.structure.take() {
            s.participant = Recorder::wrap(s.participant, d, logs[1].clone());
            sys.structure = Some(s);
        }
    }
    crate::coupling::initialise(&mut sys, t_end)?;
    drop(sys);
    Ok(logs.iter().map(|l| l.borrow().clone()).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plan(name: &str, sets: &[&str]) -> crate::plan::Plan {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
        let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
        crate::plan::Plan::load(&root.join(format!("scenes/{name}.toml")), &sets).unwrap()
    }

    /// The fluid gets the structure's mass per area on every interface node, the structure
    /// nothing; the values are those of the structure model (equal node sets: the map is the
    /// identity).
    #[test]
    fn a_coupled_scene_sets_the_structure_mass_on_the_fluid() {
        for (name, sets) in [
            ("membrane_dz", &["bubble.panels=16"][..]),
            ("membrane_dz", &["structure.model=membrane"][..]),
            ("compliant_sphere", &[][..]),
        ] {
            let p = plan(name, sets);
            let d = p.descriptions();
            let got = initial_settings(&p, &d).unwrap();
            assert_eq!(got.len(), 2);
            let n = d[0]
                .variables
                .iter()
                .filter(|v| v.name.starts_with("vn["))
                .count();
            assert!(n > 0);
            let names: Vec<String> = got[0].iter().map(|(n, _)| n.clone()).collect();
            assert_eq!(names, crate::system::names::indexed("m_if", n), "{name}");
            assert!(
                got[0]
                    .iter()
                    .all(|(_, m)| m.is_finite() && *m > 0.0 && *m < 1e100),
                "{name}: {:?}",
                got[0]
            );
            assert!(got[1].is_empty(), "{name}: {:?}", got[1]);
        }
    }
}
