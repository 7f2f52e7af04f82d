//! Root locus over a parameter: one eigen-analysis per parameter value, with branches tracked
//! from step to step so each mode is one continuous line. The sweep is sliceable: one
//! [`LocusSweep::step`] per call, so an interactive front end can run it a slice per frame;
//! [`LocusSweep::finish`] runs the rest with the values' models and eigen-decompositions on
//! every core (they do not depend on each other) and the tracking in order.
//!
//! Branch tracking: cost c_{ji} = \|λ_i − λ_j\| / s + w_v (1 − \|v_jᴴ v_i\|) between branch j of
//! the previous step and eigenpair i of this one (s the mean \|λ\| of the previous step, w_v = 1),
//! minimized over one-to-one assignments (Hungarian algorithm).

use super::assignment::min_cost_assignment;
use super::parallel::for_each_ordered;
use super::{AnalysisError, C64, DofInfo, Mode, eigen_decomposition, modes::mode_from_eigenvector};
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// How the parameter values are spaced.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Spacing {
    /// Evenly spaced values.
    Linear,
    /// Evenly spaced logarithms (both ends must be positive).
    Log,
}

/// The parameter values of a sweep.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SweepSpec {
    /// The swept parameter's key (e.g. a scenario key "rotor.omega_set").
    pub param: String,
    /// First value, in the parameter's unit.
    pub from: f64,
    /// Last value, in the parameter's unit.
    pub to: f64,
    /// Number of values, at least 1 (1 gives just `from`).
    pub steps: usize,
    /// Linear or logarithmic spacing.
    pub spacing: Spacing,
}

/// The most values a sweep may have (root locus, fan diagram, stability scan): checked before
/// any value is computed or stored.
pub const MAX_SWEEP_POINTS: usize = 10_000;

impl SweepSpec {
    /// The parameter values, or a named error for no steps, non-finite ends, or log spacing
    /// with an end that is not positive.
    pub fn values(&self) -> Result<Vec<f64>, AnalysisError> {
        if self.steps == 0 {
            return Err(AnalysisError::EmptySweep {
                param: self.param.clone(),
            });
        }
        if self.steps > MAX_SWEEP_POINTS {
            return Err(AnalysisError::OutOfRange {
                name: format!("{} (number of values)", self.param),
                value: self.steps as f64,
                range: format!("[1, {MAX_SWEEP_POINTS}]"),
            });
        }
        for (name, v) in [("from", self.from), ("to", self.to)] {
            let ok = v.is_finite() && (self.spacing == Spacing::Linear || v > 0.0);
            if !ok {
                return Err(AnalysisError::OutOfRange {
                    name: format!("{} ({name})", self.param),
                    value: v,
                    range: if self.spacing == Spacing::Log {
                        "(0, ∞) for log spacing".into()
                    } else {
                        "finite".into()
                    },
                });
            }
        }
        let n = self.steps;
        if n == 1 {
            return Ok(vec![self.from]);
        }
        Ok((0..n)
            .map(|k| {
                let s = k as f64 / (n - 1) as f64;
                match self.spacing {
                    Spacing::Linear => self.from + s * (self.to - self.from),
                    Spacing::Log => (self.from.ln() + s * (self.to.ln() - self.from.ln())).exp(),
                }
            })
            .collect())
    }
}

/// What the model callback returns for one parameter value.
#[derive(Clone, Debug)]
pub struct LocusModel {
    /// The state matrix A at this parameter value.
    pub a: DMatrix<f64>,
    /// DOF descriptions for labels (may be empty: labels then say "state").
    pub dofs: Vec<DofInfo>,
    /// Rotor speed Ω for per-rev figures and normalization, rad/s (0 if none).
    pub omega: f64,
    /// `a` is a multi-blade system whose cyclic modes are to be shown at their rotating-frame
    /// frequencies (see [`super::Frame::RotatingFromMultiBlade`]).
    pub rotating_view: bool,
}

/// One point of the locus: the parameter value and the modes in branch order.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LocusPoint {
    /// Parameter value.
    pub param: f64,
    /// Rotor speed at this point, rad/s.
    pub omega: f64,
    /// `modes[b]` is branch b, the same mode from point to point.
    pub modes: Vec<Mode>,
}

impl LocusPoint {
    /// Eigenvalues divided by Ω, (σ/Ω, ω/Ω) per branch; `None` when Ω = 0.
    pub fn normalized(&self) -> Option<Vec<(f64, f64)>> {
        if self.omega.abs() > 0.0 {
            Some(
                self.modes
                    .iter()
                    .map(|m| (m.re / self.omega, m.im / self.omega))
                    .collect(),
            )
        } else {
            None
        }
    }
}

/// |z| as √(re² + im²): the costs compare moduli of unit vectors' products and of
/// eigenvalues far from the overflow range, where `hypot`'s care (libm's, several times
/// slower) buys nothing.
fn modulus(z: C64) -> f64 {
    z.norm_sqr().sqrt()
}

/// The overlaps v_jᴴ w_i of the previous step's eigenvectors (columns of `prev`) with this
/// step's (columns of `cur`), by faer's vectorized complex product (nalgebra's generic one
/// for complex entries took a third of a 58-state locus).
fn overlaps(prev: &DMatrix<C64>, cur: &DMatrix<C64>) -> faer::Mat<C64> {
    let p = faer::MatRef::from_column_major_slice(prev.as_slice(), prev.nrows(), prev.ncols());
    let c = faer::MatRef::from_column_major_slice(cur.as_slice(), cur.nrows(), cur.ncols());
    p.adjoint() * c
}

/// The tracking costs c_{ji} (row j: branch j of the previous step, column i: eigenpair i of
/// this one, row-major n×n) from the previous eigenvalues `prev`, this step's `cur`, the overlaps
/// v_jᴴ w_i and the eigenvalue scale s. Built a column i at a time, where the previous values and
/// the overlaps are contiguous (so the moduli vectorize), then transposed.
fn tracking_costs(prev: &[C64], cur: &[C64], overlap: &faer::Mat<C64>, scale: f64) -> Vec<f64> {
    let n = prev.len();
    let (prev_re, prev_im): (Vec<f64>, Vec<f64>) = prev.iter().map(|l| (l.re, l.im)).unzip();
    let mut by_column = vec![0.0; n * n];
    for (i, out) in by_column.chunks_exact_mut(n.max(1)).enumerate().take(n) {
        let li = cur[i];
        let ov = overlap
            .col(i)
            .try_as_col_major()
            .expect("a faer Mat's columns are contiguous");
        let ov = ov.as_slice();
        for j in 0..n {
            let (dre, dim) = (li.re - prev_re[j], li.im - prev_im[j]);
            let dl = (dre * dre + dim * dim).sqrt() / scale;
            let sim = (ov[j].re * ov[j].re + ov[j].im * ov[j].im).sqrt();
            out[j] = dl + (1.0 - sim.min(1.0));
        }
    }
    let mut cost = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..n {
            cost[j * n + i] = by_column[i * n + j];
        }
    }
    cost
}

/// A root-locus sweep run one parameter value per [`step`](Self::step), or to the end by
/// [`finish`](Self::finish) (on every core natively).
pub struct LocusSweep<F> {
    spec: SweepSpec,
    values: Vec<f64>,
    next: usize,
    model: Arc<F>,
    prev: Option<(Vec<C64>, DMatrix<C64>)>,
    points: Vec<LocusPoint>,
    n: Option<usize>,
}

/// What one parameter value gives independently of the others: its model, eigenpairs and
/// labeled modes, in the eigen-solver's order (tracking puts them in branch order).
struct Evaluated {
    omega: f64,
    eig: super::EigenDecomposition,
    modes: Vec<Mode>,
}

/// The most parameter values [`LocusSweep::finish`] evaluates ahead of the one it tracks: a
/// bound on the memory held (each holds its eigenvectors and modes, about 80 KiB at 58 states).
const PARALLEL_WINDOW: usize = 64;

/// The model, eigen-decomposition and labeled modes at `value`.
fn evaluate<F: Fn(f64) -> Result<LocusModel, AnalysisError>>(
    model: &F,
    value: f64,
) -> Result<Evaluated, AnalysisError> {
    let lm = model(value)?;
    let eig = eigen_decomposition(&lm.a)?;
    let modes = (0..eig.values.len())
        .map(|i| {
            let v = eig.vectors.column(i);
            mode_from_eigenvector(
                v.as_slice(),
                eig.values[i],
                &lm.dofs,
                lm.omega,
                lm.rotating_view,
            )
        })
        .collect();
    Ok(Evaluated {
        omega: lm.omega,
        eig,
        modes,
    })
}

impl<F: Fn(f64) -> Result<LocusModel, AnalysisError> + Sync> LocusSweep<F> {
    /// A sweep over `spec`, calling `model(value)` for the state matrix at each value.
    pub fn new(spec: SweepSpec, model: F) -> Result<Self, AnalysisError> {
        let values = spec.values()?;
        Ok(Self {
            spec,
            values,
            next: 0,
            model: Arc::new(model),
            prev: None,
            points: Vec::new(),
            n: None,
        })
    }

    /// Whether every value has been done.
    pub fn is_done(&self) -> bool {
        self.next >= self.values.len()
    }

    /// (done, total) steps.
    pub fn progress(&self) -> (usize, usize) {
        (self.next, self.values.len())
    }

    /// The sweep specification.
    pub fn spec(&self) -> &SweepSpec {
        &self.spec
    }

    /// The points computed so far.
    pub fn points(&self) -> &[LocusPoint] {
        &self.points
    }

    /// Takes the finished (or partial) locus.
    pub fn into_points(self) -> Vec<LocusPoint> {
        self.points
    }

    /// Computes the next parameter value; `Ok(None)` once done.
    pub fn step(&mut self) -> Result<Option<&LocusPoint>, AnalysisError> {
        let Some(&value) = self.values.get(self.next) else {
            return Ok(None);
        };
        let evaluated = evaluate(&*self.model, value)?;
        self.accept(value, evaluated)?;
        Ok(self.points.last())
    }

    /// Computes every remaining value, the values' models and eigen-decompositions on every
    /// core (one thread in wasm), and tracks the branches in order: the same points, bit for
    /// bit, as [`step`](Self::step) to the end. On an error, the points before the failing value
    /// are kept, as with `step`.
    pub fn finish(&mut self) -> Result<(), AnalysisError> {
        self.finish_on(super::parallel::worker_threads())
    }

    /// [`finish`](Self::finish) on `threads` threads (1: on the caller's thread only): the
    /// values evaluated on `threads` workers, each tracked on the caller's thread as soon as it
    /// and the values before it are in, at most [`PARALLEL_WINDOW`] ahead.
    pub fn finish_on(&mut self, threads: usize) -> Result<(), AnalysisError> {
        let model = Arc::clone(&self.model);
        let model: &F = &model;
        let values = self.values[self.next..].to_vec();
        for_each_ordered(
            &values,
            threads,
            PARALLEL_WINDOW,
            |&v| evaluate(model, v),
            |k, evaluated| self.accept(values[k], evaluated?),
        )
    }

    /// Tracks the branches of the evaluated `value` from the previous point and stores it.
    fn accept(&mut self, value: f64, ev: Evaluated) -> Result<(), AnalysisError> {
        let Evaluated { omega, eig, modes } = ev;
        let n = eig.values.len();
        if let Some(n0) = self.n
            && n0 != n
        {
            return Err(AnalysisError::DimensionMismatch {
                what: format!("state matrix at {} = {value}", self.spec.param),
                expected: n0,
                got: n,
            });
        }
        self.n = Some(n);
        let order: Vec<usize> = match &self.prev {
            None => {
                let mut o: Vec<usize> = (0..n).collect();
                o.sort_by(|&a, &b| {
                    let (x, y) = (eig.values[a], eig.values[b]);
                    x.im.abs()
                        .total_cmp(&y.im.abs())
                        .then(x.re.total_cmp(&y.re))
                        .then(y.im.total_cmp(&x.im))
                });
                o
            }
            Some((pv, pvec)) => {
                let scale =
                    (pv.iter().map(|l| modulus(*l)).sum::<f64>() / n.max(1) as f64).max(1e-9);
                let overlap = overlaps(pvec, &eig.vectors);
                min_cost_assignment(&tracking_costs(pv, &eig.values, &overlap, scale), n)
            }
        };
        let mut slots: Vec<Option<Mode>> = modes.into_iter().map(Some).collect();
        let mut branch_modes = Vec::with_capacity(n);
        let mut vals = Vec::with_capacity(n);
        let mut vecs = DMatrix::<C64>::zeros(n, n);
        for (b, &i) in order.iter().enumerate() {
            branch_modes.push(slots[i].take().expect("an assignment is a permutation"));
            vals.push(eig.values[i]);
            vecs.set_column(b, &eig.vectors.column(i));
        }
        self.prev = Some((vals, vecs));
        self.points.push(LocusPoint {
            param: value,
            omega,
            modes: branch_modes,
        });
        self.next += 1;
        Ok(())
    }

    /// Runs every remaining value ([`finish`](Self::finish)) and returns the locus.
    pub fn run(mut self) -> Result<Vec<LocusPoint>, AnalysisError> {
        self.finish()?;
        Ok(self.points)
    }
}
