//! The `System` trait and the error types shared by the integrators.

/// Error a [`System`] reports from its derivative (e.g. a singular articulated inertia).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct SystemError(pub String);

/// A first-order ODE system ẋ = f(t, x), possibly on a manifold (unit quaternions in x).
pub trait System {
    /// Number of state entries.
    fn state_len(&self) -> usize;

    /// dx/dt at (t, x) into `dxdt` (both `state_len` long). Must not allocate.
    fn derivative(&mut self, t: f64, x: &[f64], dxdt: &mut [f64]) -> Result<(), SystemError>;

    /// Put x back on its manifold after a step (normalize quaternions). Default: no-op.
    fn project(&self, _x: &mut [f64]) {}

    /// The checks [`System::derivative`] makes of a state before evaluating it (a physical
    /// range, say), for a step whose first stage comes from an evaluation made elsewhere (see
    /// [`super::Rk4::step_with_first_stage`]). Default: none.
    fn admissible(&mut self, _x: &[f64]) -> Result<(), SystemError> {
        Ok(())
    }

    /// Dimension of the tangent space (state_len minus one per quaternion). Default `state_len`.
    fn tangent_len(&self) -> usize {
        self.state_len()
    }

    /// out = x ⊕ dx, with dx in the tangent space (`tangent_len` long). Default: out = x + dx.
    fn retract(&self, x: &[f64], dx: &[f64], out: &mut [f64]) {
        for ((o, a), b) in out.iter_mut().zip(x).zip(dx) {
            *o = a + b;
        }
    }

    /// out = x1 ⊖ x0 in the tangent space (`tangent_len` long). Default: out = x1 − x0.
    fn local_difference(&self, x0: &[f64], x1: &[f64], out: &mut [f64]) {
        for ((o, a), b) in out.iter_mut().zip(x1).zip(x0) {
            *o = a - b;
        }
    }

    /// Tangent dx/dt at (t, x): the derivative in tangent coordinates (for linearization).
    /// Default: calls [`System::derivative`] (valid when `tangent_len == state_len`).
    fn tangent_derivative(
        &mut self,
        t: f64,
        x: &[f64],
        out: &mut [f64],
    ) -> Result<(), SystemError> {
        self.derivative(t, x, out)
    }

    /// [`System::tangent_derivative`] that may keep the work of the previous evaluation which
    /// depends only on the configuration when `x` has the same configuration, e.g. for the
    /// columns of a Jacobian that move only velocities: the same derivative up to rounding.
    /// Default: [`System::tangent_derivative`].
    fn tangent_derivative_reusing(
        &mut self,
        t: f64,
        x: &[f64],
        out: &mut [f64],
    ) -> Result<(), SystemError> {
        self.tangent_derivative(t, x, out)
    }

    /// Name of state component `i` (for errors and exports). Default `"x{i}"`.
    fn state_name(&self, i: usize) -> String {
        format!("x{i}")
    }

    /// Name of tangent component `i`. Default `state_name(i)`.
    fn tangent_name(&self, i: usize) -> String {
        self.state_name(i)
    }
}

/// Why an integration stopped. The state is left at the last good value.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum IntegrationError {
    /// A state component became NaN or infinite.
    #[error("state {component} became non-finite at t = {time} s")]
    NonFinite {
        /// Time of the step that produced it, s.
        time: f64,
        /// Index and name of the first non-finite component, e.g. `"x12 (blade2.v0)"`.
        component: String,
    },
    /// The adaptive step size fell below `h_min` without meeting the tolerance.
    #[error("step size collapsed to {step:e} s at t = {time} s (error tolerance cannot be met)")]
    StepSizeCollapse {
        /// Time of the last good state, s.
        time: f64,
        /// The step size that was rejected, s.
        step: f64,
    },
    /// The system's derivative failed, or the system stopped the run (a state out of its range).
    #[error("{message} (evaluated at t = {time:.4} s)")]
    System {
        /// Time at which the derivative was evaluated, s.
        time: f64,
        /// The system's message.
        message: String,
    },
    /// The adaptive integrator took more than `max_steps` steps in one call.
    #[error("more than {steps} steps needed before t = {time} s")]
    TooManySteps {
        /// Time of the last good state, s.
        time: f64,
        /// The step budget that was exhausted.
        steps: usize,
    },
    /// An argument is out of range (step size, tolerance, slice length).
    #[error("{name} = {value} is outside the allowed range {allowed}")]
    InvalidArgument {
        /// Parameter name.
        name: &'static str,
        /// Value given.
        value: f64,
        /// The allowed range, written out.
        allowed: &'static str,
    },
}

/// Index of the first non-finite entry of `x`, if any.
#[inline]
pub fn first_non_finite(x: &[f64]) -> Option<usize> {
    x.iter().position(|v| !v.is_finite())
}

/// The component label for errors: `"x{i} ({name})"`, or `"x{i}"` when the name is the default.
pub(crate) fn component_label<S: System + ?Sized>(sys: &S, i: usize) -> String {
    let name = sys.state_name(i);
    let default = format!("x{i}");
    if name == default {
        default
    } else {
        format!("{default} ({name})")
    }
}

pub(crate) fn check_len(
    name: &'static str,
    got: usize,
    want: usize,
) -> Result<(), IntegrationError> {
    if got == want {
        Ok(())
    } else {
        Err(IntegrationError::InvalidArgument {
            name,
            value: got as f64,
            allowed: "the system's state_len (scratch built with another size)",
        })
    }
}
