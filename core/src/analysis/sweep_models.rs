//! The model at each value of a sweep (root locus, fan diagram, stability scan).
//!
//! A value of most keys is set in the scenario, which is then checked and built again: a TOML
//! round trip of the whole scenario, its validation and the multibody tree, about a tenth of a
//! point of the 58-state helicopter's locus. The rotor-speed set-point, the key of every fan
//! diagram and stability scan, is a live parameter of the model: it is built once and the
//! set-point changed in a copy at each value, which is the same model (the tests hold the two
//! ways to the same points, bit for bit). The scenario is then checked at the sweep's least and
//! greatest values before any point, as a timeline's ramp is checked at its ends: the
//! set-point's valid range is an interval, so every value between them is valid too.

use super::AnalysisError;
use super::studies::{
    Operating, OperatingPoint, operating_point, operating_point_of, scenario_err,
};
use crate::models::{AnyModel, Model};
use crate::scenario::Scenario;

/// How a sweep over one scenario key gets its model at each value.
pub(crate) enum SweepModels {
    /// The scenario with the key set to the value, built at each value.
    Rebuilt {
        /// The scenario without the swept value.
        base: Scenario,
        /// The swept key.
        key: String,
    },
    /// The model's rotor-speed set-point, changed live in a copy of the model built once.
    LiveSpeed {
        /// The scenario without the swept value.
        base: Scenario,
        /// The model built at the sweep's first value (valid at its last, too).
        model: AnyModel,
        /// The model's rotor-speed key.
        key: &'static str,
    },
}

/// `s` with `key` set to `value`.
fn with_value(s: &Scenario, key: &str, value: f64) -> Result<Scenario, AnalysisError> {
    let mut sc = s.clone();
    sc.set(key, &format!("{value:e}")).map_err(scenario_err)?;
    Ok(sc)
}

impl SweepModels {
    /// The models of a sweep of `s` over `key` through `values`: live when `key` is the model's
    /// rotor-speed key, every value is finite and the scenario builds at the least and the
    /// greatest value, else rebuilt at each value (which then reports a bad value where the
    /// sweep reaches it). `live = false` always rebuilds (for tests).
    pub(crate) fn new(s: &Scenario, key: &str, values: &[f64], live: bool) -> Self {
        let rebuilt = || SweepModels::Rebuilt {
            base: s.clone(),
            key: key.to_owned(),
        };
        if !live || values.is_empty() || !values.iter().all(|v| v.is_finite()) {
            return rebuilt();
        }
        let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let build =
            |v: f64| with_value(s, key, v).and_then(|sc| AnyModel::new(&sc).map_err(scenario_err));
        let Ok(model) = build(lo) else {
            return rebuilt();
        };
        match model.capabilities().rotor_speed_key {
            Some(speed) if speed == key && build(hi).is_ok() => SweepModels::LiveSpeed {
                base: s.clone(),
                model,
                key: speed,
            },
            _ => rebuilt(),
        }
    }

    /// The scenario without the swept value (the rest of every value's scenario).
    pub(crate) fn base(&self) -> &Scenario {
        match self {
            SweepModels::Rebuilt { base, .. } | SweepModels::LiveSpeed { base, .. } => base,
        }
    }

    /// The scenario at `value`.
    pub(crate) fn scenario_at(&self, value: f64) -> Result<Scenario, AnalysisError> {
        match self {
            SweepModels::Rebuilt { base, key } => with_value(base, key, value),
            SweepModels::LiveSpeed { base, key, .. } => with_value(base, key, value),
        }
    }

    /// Whether the models are changed live (not rebuilt).
    #[cfg(test)]
    pub(crate) fn is_live(&self) -> bool {
        matches!(self, SweepModels::LiveSpeed { .. })
    }

    /// The operating point `at` of the model at `value`.
    pub(crate) fn operating_point(
        &self,
        value: f64,
        at: OperatingPoint,
    ) -> Result<Operating, AnalysisError> {
        match self {
            SweepModels::Rebuilt { .. } => operating_point(&self.scenario_at(value)?, at),
            SweepModels::LiveSpeed { model, key, .. } => {
                let mut m = model.clone();
                m.set_live(key, value).map_err(scenario_err)?;
                operating_point_of(m, at, &|| self.scenario_at(value))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::studies::{OMEGA_KEY, scenario_locus_with, stability_with};
    use super::super::{Frame, LocusPoint, Spacing, SweepSpec};
    use super::*;

    fn preset(name: &str, settings: &[(&str, &str)]) -> Scenario {
        let mut s = Scenario::preset(name).unwrap();
        for (k, v) in settings {
            s.set(k, v).unwrap();
        }
        s
    }

    fn spec(param: &str, from: f64, to: f64, steps: usize) -> SweepSpec {
        SweepSpec {
            param: param.into(),
            from,
            to,
            steps,
            spacing: Spacing::Linear,
        }
    }

    /// The locus both ways: (live?, points or error).
    fn both(
        s: &Scenario,
        sp: &SweepSpec,
        at: OperatingPoint,
        frame: Frame,
    ) -> [Result<Vec<LocusPoint>, String>; 2] {
        [true, false].map(|live| {
            scenario_locus_with(s, sp.clone(), at, frame, live)
                .and_then(|sw| sw.run())
                .map_err(|e| e.to_string())
        })
    }

    /// `key = value` settings of a preset.
    type Settings = &'static [(&'static str, &'static str)];

    const FULL: Settings = &[
        ("rotor.flap.mode", "free"),
        ("rotor.lag.mode", "free"),
        ("rotor.feather.mode", "free"),
        ("rotor.feather.stiffness", "1e5"),
        ("rotor.lag.damping", "2000"),
        ("tail_rotor.enabled", "true"),
    ];

    const FULL_CONSTANT: Settings = &[
        ("rotor.flap.mode", "free"),
        ("rotor.lag.mode", "free"),
        ("rotor.feather.mode", "free"),
        ("rotor.feather.stiffness", "1e5"),
        ("rotor.lag.damping", "2000"),
        ("tail_rotor.enabled", "true"),
        ("rotor.speed.mode", "constant"),
    ];

    /// A rotor-speed sweep with the set-point changed live gives the points of one that builds
    /// the scenario at every value, bit for bit: vacuum and in air, on a stand and on the
    /// ground-resonance hub, from the initial state and from equilibrium, in every frame.
    #[test]
    fn live_rotor_speed_gives_the_rebuilt_points() {
        let cases: [(&str, Settings, OperatingPoint); 6] = [
            ("seed-spinup", FULL, OperatingPoint::Initial),
            // As a fan diagram sweeps it: the rotor held at constant speed.
            ("seed-spinup", FULL_CONSTANT, OperatingPoint::Initial),
            ("seed-spinup", &[], OperatingPoint::Equilibrium),
            ("hammond-gr", &[], OperatingPoint::Equilibrium),
            ("seed-in-air", &[], OperatingPoint::Initial),
            ("five-blade-hover", &[], OperatingPoint::Initial),
        ];
        for (name, settings, at) in cases {
            let s = preset(name, settings);
            let sp = spec(OMEGA_KEY, 12.0, 40.0, 3);
            let values = sp.values().unwrap();
            assert!(
                SweepModels::new(&s, OMEGA_KEY, &values, true).is_live(),
                "{name}"
            );
            for frame in [
                Frame::Auto,
                Frame::Rotating,
                Frame::MultiBlade,
                Frame::RotatingFromMultiBlade,
            ] {
                let [live, rebuilt] = both(&s, &sp, at, frame);
                let live = live.unwrap_or_else(|e| panic!("{name} {frame:?}: {e}"));
                assert_eq!(live.len(), 3);
                assert_eq!(Ok(live), rebuilt, "{name} {at:?} {frame:?}");
            }
        }
    }

    /// The stability scan (equilibrium at each speed; Floquet where the multi-blade system is
    /// periodic) is the same both ways, for speeds in any order.
    #[test]
    fn live_stability_scan_gives_the_rebuilt_points() {
        for (name, settings) in [
            ("hammond-gr", &[][..]),
            ("seed-spinup", &[("rotor.lag.damping", "300")]),
        ] {
            let s = preset(name, settings);
            let omegas = [30.0, 10.0, 20.0];
            let live = stability_with(&s, &omegas, true).unwrap();
            assert_eq!(live, stability_with(&s, &omegas, false).unwrap(), "{name}");
            assert_eq!(live.len(), 3);
        }
    }

    /// Other keys, other models, non-finite values and a sweep that leaves the set-point's range
    /// are rebuilt at every value; the last stops at the same value with the same error either
    /// way.
    #[test]
    fn what_is_rebuilt_at_every_value() {
        let heli = preset("hammond-gr", &[]);
        assert!(!SweepModels::new(&heli, "rotor.lag.damping", &[1e3, 2e3], true).is_live());
        assert!(!SweepModels::new(&heli, OMEGA_KEY, &[10.0, f64::NAN], true).is_live());
        assert!(!SweepModels::new(&heli, OMEGA_KEY, &[], true).is_live());
        assert!(!SweepModels::new(&heli, OMEGA_KEY, &[10.0, 20.0], false).is_live());
        let trms = preset("trms-pid", &[]);
        assert!(!SweepModels::new(&trms, "control.pitch.kp", &[1.0, 2.0], true).is_live());
        // Ω_set is valid in [−500, 500] rad/s: the third of 400, 450, 500.5 is refused.
        let out = spec(OMEGA_KEY, 400.0, 500.5, 3);
        let values = out.values().unwrap();
        assert!(!SweepModels::new(&heli, OMEGA_KEY, &values, true).is_live());
        let [live, rebuilt] = both(&heli, &out, OperatingPoint::Initial, Frame::Auto);
        assert_eq!(live, rebuilt);
        let err = live.unwrap_err();
        assert!(err.contains("rotor.speed.omega_set"), "{err}");
    }
}
