//! Classic fixed-step Runge–Kutta 4.

use super::system::{IntegrationError, System, check_len, component_label, first_non_finite};

/// Classic 4th-order Runge–Kutta with preallocated stage storage (no allocation per step).
///
/// x(t+h) = x + h/6 (k1 + 2 k2 + 2 k3 + k4), then [`System::project`].
#[derive(Clone, Debug)]
pub struct Rk4 {
    k1: Vec<f64>,
    k2: Vec<f64>,
    k3: Vec<f64>,
    k4: Vec<f64>,
    tmp: Vec<f64>,
}

impl Rk4 {
    /// Scratch for a system with `n` state entries.
    pub fn new(n: usize) -> Self {
        Rk4 {
            k1: vec![0.0; n],
            k2: vec![0.0; n],
            k3: vec![0.0; n],
            k4: vec![0.0; n],
            tmp: vec![0.0; n],
        }
    }

    /// The state length this scratch was built for.
    pub fn len(&self) -> usize {
        self.k1.len()
    }

    /// True for a zero-length system.
    pub fn is_empty(&self) -> bool {
        self.k1.is_empty()
    }

    /// One step of size `h` (s, finite and > 0) from time `t` (s). On error `x` is left exactly as
    /// it was (the last good state).
    pub fn step<S: System + ?Sized>(
        &mut self,
        sys: &mut S,
        t: f64,
        x: &mut [f64],
        h: f64,
    ) -> Result<(), IntegrationError> {
        self.check(sys, x, h)?;
        sys.derivative(t, x, &mut self.k1).map_err(at(t))?;
        self.finish(sys, t, x, h)
    }

    /// [`Rk4::step`] with its first stage k1 = f(t, x) given (`first`, `state_len` long): the
    /// derivative an output sample of the same (t, x) has just computed, so a run that records
    /// every step evaluates the model four times a step, not five. `sys` still checks the state
    /// ([`System::admissible`]) as its derivative would. The result is bit for bit the one of
    /// [`Rk4::step`] when `first` is f(t, x).
    pub fn step_with_first_stage<S: System + ?Sized>(
        &mut self,
        sys: &mut S,
        t: f64,
        x: &mut [f64],
        h: f64,
        first: &[f64],
    ) -> Result<(), IntegrationError> {
        self.check(sys, x, h)?;
        check_len("first.len()", first.len(), self.k1.len())?;
        sys.admissible(x).map_err(at(t))?;
        self.k1.copy_from_slice(first);
        self.finish(sys, t, x, h)
    }

    /// The lengths of `x` and of the system, and a finite positive `h`.
    fn check<S: System + ?Sized>(
        &self,
        sys: &S,
        x: &[f64],
        h: f64,
    ) -> Result<(), IntegrationError> {
        let n = self.k1.len();
        check_len("x.len()", x.len(), n)?;
        check_len("state_len", sys.state_len(), n)?;
        if !(h.is_finite() && h > 0.0) {
            return Err(IntegrationError::InvalidArgument {
                name: "h",
                value: h,
                allowed: "(0, inf) s",
            });
        }
        Ok(())
    }

    /// Stages 2–4 and the update, with k1 in place.
    fn finish<S: System + ?Sized>(
        &mut self,
        sys: &mut S,
        t: f64,
        x: &mut [f64],
        h: f64,
    ) -> Result<(), IntegrationError> {
        let n = self.k1.len();
        let th = t + 0.5 * h;
        for i in 0..n {
            self.tmp[i] = x[i] + 0.5 * h * self.k1[i];
        }
        sys.derivative(th, &self.tmp, &mut self.k2)
            .map_err(at(th))?;
        for i in 0..n {
            self.tmp[i] = x[i] + 0.5 * h * self.k2[i];
        }
        sys.derivative(th, &self.tmp, &mut self.k3)
            .map_err(at(th))?;
        for i in 0..n {
            self.tmp[i] = x[i] + h * self.k3[i];
        }
        sys.derivative(t + h, &self.tmp, &mut self.k4)
            .map_err(at(t + h))?;
        let h6 = h / 6.0;
        for i in 0..n {
            self.tmp[i] = x[i] + h6 * (self.k1[i] + 2.0 * (self.k2[i] + self.k3[i]) + self.k4[i]);
        }
        sys.project(&mut self.tmp);
        if let Some(i) = first_non_finite(&self.tmp) {
            return Err(IntegrationError::NonFinite {
                time: t + h,
                component: component_label(sys, i),
            });
        }
        x.copy_from_slice(&self.tmp);
        Ok(())
    }
}

/// The integration error of a system error met at time `time` (s).
fn at(time: f64) -> impl FnOnce(super::SystemError) -> IntegrationError {
    move |e| IntegrationError::System { time, message: e.0 }
}
