//! Why a fixed-step run blew up: the fastest mode against the step. RK4 is stable for a mode λ
//! only while h·λ lies in its stability region, which reaches |h λ| ≈ 2.78 on the negative real
//! axis and 2√2 ≈ 2.83 on the imaginary axis; a spring too stiff for the step has |λ| h beyond
//! that and grows by orders of magnitude a step, whatever joint the first NaN lands on.
//!
//! | symbol | meaning | unit |
//! |---|---|---|
//! | λ | eigenvalue of the linearization (state matrix) | 1/s |
//! | h | the step `run.dt` | s |

use super::{AnalysisError, Linearizable, LinearizeOptions, modes_of, state_jacobian};
use crate::integrate::System;
use crate::models::helicopter::{HINGE_GUARD_GUESS, Helicopter, Simulation};
use nalgebra::DMatrix;

/// |h λ| up to which RK4 is stable for every direction of λ in the left half plane that matters
/// here (the real-axis limit 2.785, rounded down).
pub const RK4_STABLE_STEP_TIMES_RATE: f64 = 2.78;

/// The fastest mode of a model and the step RK4 can take with it.
#[derive(Clone, Debug, PartialEq)]
pub struct StepLimit {
    /// The fastest mode's label (e.g. "blade 1 flap").
    pub label: String,
    /// Its |λ|, 1/s.
    pub rate: f64,
    /// The largest stable RK4 step, 2.78 / |λ|, s.
    pub max_step: f64,
}

impl StepLimit {
    /// A sentence for a run at step `dt` (s) that stopped: whether the step explains it.
    pub fn explain(&self, dt: f64) -> Option<String> {
        (self.rate * dt > RK4_STABLE_STEP_TIMES_RATE).then(|| {
            format!(
                "the step run.dt = {dt} s is too large for the fastest mode ({}, |λ| = {:.4} 1/s): \
                 RK4 is stable only while |λ|·dt ≤ {RK4_STABLE_STEP_TIMES_RATE}, here {:.1}. \
                 Use run.dt ≤ {:.3e} s (half that for accuracy), or the dopri5 integrator",
                self.label,
                crate::scenario::readable(self.rate),
                self.rate * dt,
                self.max_step,
            )
        })
    }
}

/// The fastest mode of `heli` linearized at time `t` (s) and state `x`, and its RK4 step limit.
pub fn step_limit(heli: &Helicopter, t: f64, x: &[f64]) -> Result<StepLimit, AnalysisError> {
    let mut h = heli.clone();
    let n = h.tangent_len();
    let mut a = DMatrix::zeros(n, n);
    let rel = LinearizeOptions::default().rel_step;
    state_jacobian(&mut h, t, x, rel, |s, j| s.tangent_scale(x, j), &mut a)?;
    let omega = h.rotor_speed(x);
    let modes = modes_of(&a, &h.dofs(), omega)?;
    let fastest = modes
        .iter()
        .max_by(|p, q| p.re.hypot(p.im).total_cmp(&q.re.hypot(q.im)))
        .ok_or_else(|| AnalysisError::Unsupported("a model without states".into()))?;
    let rate = fastest.re.hypot(fastest.im);
    Ok(StepLimit {
        label: fastest.label.clone(),
        rate,
        max_step: RK4_STABLE_STEP_TIMES_RATE / rate.max(f64::MIN_POSITIVE),
    })
}

/// Why a fixed-step run of `heli` at step `dt` stopped, if the step explains it: the fastest mode
/// at the initial state and at the last good state `x` (time `t`), the faster of the two.
pub fn explain_stop(heli: &Helicopter, dt: f64, t: f64, x: &[f64]) -> Option<String> {
    let x0 = heli.initial_state();
    let at_start = step_limit(heli, 0.0, &x0).ok();
    let at_stop = if x.iter().all(|v| v.is_finite()) {
        step_limit(heli, t, x).ok()
    } else {
        None
    };
    [at_start, at_stop]
        .into_iter()
        .flatten()
        .max_by(|p, q| p.rate.total_cmp(&q.rate))?
        .explain(dt)
}

/// Why the last [`Simulation::step`] of `sim` failed, if the step size explains it (fixed-step
/// runs only): the fastest mode and the step it allows, in a sentence.
pub fn step_size_cause(sim: &Simulation) -> Option<String> {
    if !sim.is_fixed_step() {
        return None;
    }
    explain_stop(sim.helicopter()?, sim.dt(), sim.time(), sim.state())
}

/// The message of a run of `sim` that stopped with `message`, with its cause: where the step
/// explains the stop, the step leads and the hinge guard's guess of a weak spring or damper
/// (which would be wrong: with the step too large, any stiffness blows up) is left out; otherwise
/// the message as it is.
pub fn stop_message(sim: &Simulation, message: &str) -> String {
    let Some(cause) = step_size_cause(sim) else {
        return message.to_owned();
    };
    let symptom = match message.find(HINGE_GUARD_GUESS) {
        Some(i) => {
            // From the sentence "The flap motion grew without bound: …" to the end of the guess
            // (a context note in parentheses after it is kept).
            let start = message[..i].rfind(". The ").unwrap_or(i);
            let end = message[i..]
                .find(" (evaluated")
                .map_or(message.len(), |j| i + j);
            format!("{}{}", &message[..start], &message[end..])
        }
        None => message.to_owned(),
    };
    format!("{symptom}. Cause: {cause}")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::Scenario;
    use crate::scenario::test_support::heli;

    /// A locked-lag blade on a fixed hub, at rest, with a very stiff flap spring: the fastest
    /// mode is the flap, λ = ±i√(K/I_β) with I_β = i_flap + m (e_lag + r_cg)² about the flap
    /// hinge (the CG lies r_cg beyond the lag hinge, which is e_lag beyond the flap hinge; no
    /// centrifugal stiffening at Ω = 0), so the RK4 step limit is 2.78 / √(K/I_β).
    #[test]
    fn the_step_limit_of_a_stiff_flap_spring_is_the_closed_form() {
        let mut s = Scenario::preset("balanced").unwrap();
        for (k, v) in [
            ("fuselage.mount", "fixed"),
            ("rotor.speed.mode", "constant"),
            ("rotor.speed.omega_set", "0"),
            ("rotor.speed.omega0", "0"),
            ("rotor.flap.mode", "free"),
            ("rotor.flap.stiffness", "1e8"),
            ("rotor.flap.damping", "0"),
            ("rotor.lag.mode", "locked"),
            ("rotor.feather.mode", "locked"),
        ] {
            s.set(k, v).unwrap();
        }
        s.validate().unwrap();
        let b = heli(&s).rotor.resolved_blade(0);
        let r = heli(&s).rotor.lag_offset + b.cg_radius;
        let i_beta = b.i_flap + b.mass * r * r;
        let heli = Helicopter::new(&s).unwrap();
        let lim = step_limit(&heli, 0.0, &heli.initial_state()).unwrap();
        let w = (1e8 / i_beta).sqrt();
        assert!(lim.label.contains("flap"), "{}", lim.label);
        assert!((lim.rate / w - 1.0).abs() < 1e-3, "{} vs {w}", lim.rate);
        assert!((lim.max_step - 2.78 / w).abs() < 1e-3 * lim.max_step);
        let msg = lim.explain(0.1).unwrap();
        assert!(msg.contains("too large") && msg.contains("flap"), "{msg}");
        assert_eq!(lim.explain(0.5 * lim.max_step), None);
    }

    /// A stiff flap spring at a large step: the stop message leads with the step, keeps what
    /// the run showed, and drops the hinge guard's guess of a weak spring.
    #[test]
    fn a_step_too_large_replaces_the_guess_of_a_weak_spring() {
        let mut s = Scenario::preset("balanced").unwrap();
        s.set("rotor.flap.stiffness", "1e8").unwrap();
        s.run.dt = 0.1;
        s.run.duration = 5.0;
        let mut sim = Simulation::new(&s).unwrap();
        let err = loop {
            if let Err(e) = sim.step() {
                break e;
            }
            assert!(sim.time() < 5.0, "the run did not stop");
        };
        let msg = stop_message(&sim, &err.to_string());
        assert!(
            msg.contains("Cause: the step run.dt = 0.1 s is too large"),
            "{msg}"
        );
        assert!(msg.contains("flap angle reached"), "{msg}");
        assert!(!msg.contains("too little flap stiffness"), "{msg}");
    }
}
