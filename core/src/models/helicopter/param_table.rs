//! The `[helicopter]` section's parameter table: every numeric key with its label, unit, allowed
//! range, panel group and help, relative to the section. It is the one place the helicopter's
//! ranges are spelled: validation checks each table where it applies (the stand's on a stand, the
//! tail rotor's with it on, hinge stops and per-blade overrides where given), the page's panel
//! reads its labels and units, and `rotorlab params helicopter` prints it. The rules between keys
//! (inertia triangles, stops in order, a stand heavier than its hub) stay in `validate.rs`.

use super::params::MAX_BLADES;
use crate::scenario::ParamInfo;
use std::f64::consts::PI;

const fn p(
    key: &'static str,
    label: &'static str,
    unit: &'static str,
    range: (f64, f64, bool),
    group: &'static str,
    help: &'static str,
) -> ParamInfo {
    ParamInfo {
        key,
        label,
        unit,
        min: range.0,
        max: range.1,
        min_open: range.2,
        group,
        help,
    }
}

// Ranges: (lower, upper, lower end excluded).
const MASS: (f64, f64, bool) = (0.0, 1e6, true);
const INERTIA: (f64, f64, bool) = (0.0, 1e9, true);
const LENGTH: (f64, f64, bool) = (0.0, 100.0, true);
const POSITION: (f64, f64, bool) = (-100.0, 100.0, false);
const STIFFNESS: (f64, f64, bool) = (0.0, 1e10, false);
const DAMPING: (f64, f64, bool) = (0.0, 1e9, false);
const ANGLE: (f64, f64, bool) = (-PI, PI, false);
const INITIAL_ANGLE: (f64, f64, bool) = (-1.5, 1.5, false);
const PITCH: (f64, f64, bool) = (-0.8, 0.8, false);
const GAIN: (f64, f64, bool) = (0.0, 1e10, false);
const DELTA3: (f64, f64, bool) = (-1.2, 1.2, false);
const OFFSET: (f64, f64, bool) = (0.0, 10.0, false);
const HUB_RADIUS: (f64, f64, bool) = (0.0, 10.0, true);
const BLADE_MASS: (f64, f64, bool) = (0.0, 1e4, true);
const BLADE_LENGTH: (f64, f64, bool) = (0.0, 50.0, true);
const CHORD: (f64, f64, bool) = (0.0, 5.0, true);
const BLADE_INERTIA: (f64, f64, bool) = (0.0, 1e6, true);
const HUB_HEIGHT: (f64, f64, bool) = (-20.0, 20.0, false);
const STAND_START: (f64, f64, bool) = (-1.0, 1.0, false);
const GEARING: (f64, f64, bool) = (0.0, 50.0, true);
const ALPHA: (f64, f64, bool) = (-100.0, 100.0, false);
const TAU_D: (f64, f64, bool) = (1e-4, 10.0, false);
const TORQUE: (f64, f64, bool) = (0.0, f64::INFINITY, true);
const COUNT: (f64, f64, bool) = (1.0, MAX_BLADES as f64, false);
const MAIN_SPEED: (f64, f64, bool) = (-500.0, 500.0, false);
const TAIL_SPEED: (f64, f64, bool) = (-2000.0, 2000.0, false);

const FUSELAGE_GROUP: &str = "Fuselage";
const STAND_GROUP: &str = "Stand";
const ROTOR_GROUP: &str = "Rotor";
const TAIL_GROUP: &str = "Tail rotor";
const BLADES_GROUP: &str = "Blades";

/// The fuselage, its landing gear and its holds: checked whatever the mount.
pub const FUSELAGE: &[ParamInfo] = &[
    p("fuselage.mass", "Fuselage mass", "kg", MASS, FUSELAGE_GROUP, "Mass of the fuselage; the rotor's hub and blades are counted separately."),
    p("fuselage.ixx", "Fuselage roll inertia I_xx", "kg·m²", INERTIA, FUSELAGE_GROUP, "Principal moment of inertia about the body x axis (forward), at the CG."),
    p("fuselage.iyy", "Fuselage pitch inertia I_yy", "kg·m²", INERTIA, FUSELAGE_GROUP, "Principal moment of inertia about the body y axis (left), at the CG."),
    p("fuselage.izz", "Fuselage yaw inertia I_zz", "kg·m²", INERTIA, FUSELAGE_GROUP, "Principal moment of inertia about the body z axis (up), at the CG."),
    p("fuselage.length", "Fuselage length", "m", LENGTH, FUSELAGE_GROUP, "Length of the drawn fuselage box (drawing only)."),
    p("fuselage.width", "Fuselage width", "m", LENGTH, FUSELAGE_GROUP, "Width of the drawn fuselage box (drawing only)."),
    p("fuselage.height", "Fuselage height", "m", LENGTH, FUSELAGE_GROUP, "Height of the drawn fuselage box (drawing only)."),
    p("fuselage.sensor_x", "Accelerometer x", "m", POSITION, FUSELAGE_GROUP, "Position of the accelerometer (channels acc_pt_*) from the CG along body x."),
    p("fuselage.sensor_y", "Accelerometer y", "m", POSITION, FUSELAGE_GROUP, "Position of the accelerometer (channels acc_pt_*) from the CG along body y."),
    p("fuselage.sensor_z", "Accelerometer z", "m", POSITION, FUSELAGE_GROUP, "Position of the accelerometer (channels acc_pt_*) from the CG along body z."),
    p("fuselage.gear.x.stiffness", "Gear spring x", "N/m", STIFFNESS, FUSELAGE_GROUP, "Landing-gear spring on the fuselage's translation along body x (mount \"gear\")."),
    p("fuselage.gear.x.damping", "Gear damper x", "N·s/m", DAMPING, FUSELAGE_GROUP, "Landing-gear damper on the fuselage's translation along body x (mount \"gear\")."),
    p("fuselage.gear.y.stiffness", "Gear spring y", "N/m", STIFFNESS, FUSELAGE_GROUP, "Landing-gear spring on the fuselage's translation along body y (mount \"gear\")."),
    p("fuselage.gear.y.damping", "Gear damper y", "N·s/m", DAMPING, FUSELAGE_GROUP, "Landing-gear damper on the fuselage's translation along body y (mount \"gear\")."),
    p("fuselage.gear.z.stiffness", "Gear spring z", "N/m", STIFFNESS, FUSELAGE_GROUP, "Landing-gear spring on the fuselage's translation along body z (mount \"gear\")."),
    p("fuselage.gear.z.damping", "Gear damper z", "N·s/m", DAMPING, FUSELAGE_GROUP, "Landing-gear damper on the fuselage's translation along body z (mount \"gear\")."),
    p("fuselage.gear.roll.stiffness", "Gear spring roll", "N·m/rad", STIFFNESS, FUSELAGE_GROUP, "Landing-gear spring on the fuselage's roll (mount \"gear\")."),
    p("fuselage.gear.roll.damping", "Gear damper roll", "N·m·s/rad", DAMPING, FUSELAGE_GROUP, "Landing-gear damper on the fuselage's roll (mount \"gear\")."),
    p("fuselage.gear.pitch.stiffness", "Gear spring pitch", "N·m/rad", STIFFNESS, FUSELAGE_GROUP, "Landing-gear spring on the fuselage's pitch (mount \"gear\")."),
    p("fuselage.gear.pitch.damping", "Gear damper pitch", "N·m·s/rad", DAMPING, FUSELAGE_GROUP, "Landing-gear damper on the fuselage's pitch (mount \"gear\")."),
    p("fuselage.gear.yaw.stiffness", "Gear spring yaw", "N·m/rad", STIFFNESS, FUSELAGE_GROUP, "Landing-gear spring on the fuselage's yaw (mount \"gear\")."),
    p("fuselage.gear.yaw.damping", "Gear damper yaw", "N·m·s/rad", DAMPING, FUSELAGE_GROUP, "Landing-gear damper on the fuselage's yaw (mount \"gear\")."),
    p("fuselage.hold.x.kp", "Hold x kp", "(loop units)", GAIN, FUSELAGE_GROUP, "The proportional gain of the PID that holds the fuselage's world x (mount \"free\", paper 000 §4)."),
    p("fuselage.hold.x.ki", "Hold x ki", "(loop units)", GAIN, FUSELAGE_GROUP, "The integral gain of the PID that holds the fuselage's world x (mount \"free\", paper 000 §4)."),
    p("fuselage.hold.x.kd", "Hold x kd", "(loop units)", GAIN, FUSELAGE_GROUP, "The derivative gain of the PID that holds the fuselage's world x (mount \"free\", paper 000 §4)."),
    p("fuselage.hold.x.target", "Hold x target", "m", POSITION, FUSELAGE_GROUP, "The world x the hold keeps the fuselage at."),
    p("fuselage.hold.y.kp", "Hold y kp", "(loop units)", GAIN, FUSELAGE_GROUP, "The proportional gain of the PID that holds the fuselage's world y (mount \"free\", paper 000 §4)."),
    p("fuselage.hold.y.ki", "Hold y ki", "(loop units)", GAIN, FUSELAGE_GROUP, "The integral gain of the PID that holds the fuselage's world y (mount \"free\", paper 000 §4)."),
    p("fuselage.hold.y.kd", "Hold y kd", "(loop units)", GAIN, FUSELAGE_GROUP, "The derivative gain of the PID that holds the fuselage's world y (mount \"free\", paper 000 §4)."),
    p("fuselage.hold.y.target", "Hold y target", "m", POSITION, FUSELAGE_GROUP, "The world y the hold keeps the fuselage at."),
    p("fuselage.hold.z.kp", "Hold z kp", "(loop units)", GAIN, FUSELAGE_GROUP, "The proportional gain of the PID that holds the fuselage's world z (mount \"free\", paper 000 §4)."),
    p("fuselage.hold.z.ki", "Hold z ki", "(loop units)", GAIN, FUSELAGE_GROUP, "The integral gain of the PID that holds the fuselage's world z (mount \"free\", paper 000 §4)."),
    p("fuselage.hold.z.kd", "Hold z kd", "(loop units)", GAIN, FUSELAGE_GROUP, "The derivative gain of the PID that holds the fuselage's world z (mount \"free\", paper 000 §4)."),
    p("fuselage.hold.z.target", "Hold z target", "m", POSITION, FUSELAGE_GROUP, "The world z the hold keeps the fuselage at."),
    p("fuselage.hold.roll.kp", "Hold roll kp", "(loop units)", GAIN, FUSELAGE_GROUP, "The proportional gain of the PID that holds the fuselage's world roll (mount \"free\", paper 000 §4)."),
    p("fuselage.hold.roll.ki", "Hold roll ki", "(loop units)", GAIN, FUSELAGE_GROUP, "The integral gain of the PID that holds the fuselage's world roll (mount \"free\", paper 000 §4)."),
    p("fuselage.hold.roll.kd", "Hold roll kd", "(loop units)", GAIN, FUSELAGE_GROUP, "The derivative gain of the PID that holds the fuselage's world roll (mount \"free\", paper 000 §4)."),
    p("fuselage.hold.roll.target", "Hold roll target", "rad", ANGLE, FUSELAGE_GROUP, "The world roll the hold keeps the fuselage at."),
    p("fuselage.hold.pitch.kp", "Hold pitch kp", "(loop units)", GAIN, FUSELAGE_GROUP, "The proportional gain of the PID that holds the fuselage's world pitch (mount \"free\", paper 000 §4)."),
    p("fuselage.hold.pitch.ki", "Hold pitch ki", "(loop units)", GAIN, FUSELAGE_GROUP, "The integral gain of the PID that holds the fuselage's world pitch (mount \"free\", paper 000 §4)."),
    p("fuselage.hold.pitch.kd", "Hold pitch kd", "(loop units)", GAIN, FUSELAGE_GROUP, "The derivative gain of the PID that holds the fuselage's world pitch (mount \"free\", paper 000 §4)."),
    p("fuselage.hold.pitch.target", "Hold pitch target", "rad", ANGLE, FUSELAGE_GROUP, "The world pitch the hold keeps the fuselage at."),
    p("fuselage.hold.yaw.kp", "Hold yaw kp", "(loop units)", GAIN, FUSELAGE_GROUP, "The proportional gain of the PID that holds the fuselage's world yaw (mount \"free\", paper 000 §4)."),
    p("fuselage.hold.yaw.ki", "Hold yaw ki", "(loop units)", GAIN, FUSELAGE_GROUP, "The integral gain of the PID that holds the fuselage's world yaw (mount \"free\", paper 000 §4)."),
    p("fuselage.hold.yaw.kd", "Hold yaw kd", "(loop units)", GAIN, FUSELAGE_GROUP, "The derivative gain of the PID that holds the fuselage's world yaw (mount \"free\", paper 000 §4)."),
    p("fuselage.hold.yaw.target", "Hold yaw target", "rad", ANGLE, FUSELAGE_GROUP, "The world yaw the hold keeps the fuselage at."),
];

/// The ground-resonance stand: checked on a stand (`fuselage.mount = "stand"`).
pub const STAND: &[ParamInfo] = &[
    p("stand.mass_x", "Stand mass x", "kg", MASS, STAND_GROUP, "Effective mass of the stand in x, the hub's included (the Hammond rotor's M_x)."),
    p("stand.stiffness_x", "Stand spring x", "N/m", STIFFNESS, STAND_GROUP, "Spring of the stand in x."),
    p("stand.damping_x", "Stand damper x", "N·s/m", DAMPING, STAND_GROUP, "Damper of the stand in x."),
    p("stand.x0", "Stand start x", "m", STAND_START, STAND_GROUP, "Initial displacement of the stand in x."),
    p("stand.mass_y", "Stand mass y", "kg", MASS, STAND_GROUP, "Effective mass of the stand in y, the hub's included (the Hammond rotor's M_y)."),
    p("stand.stiffness_y", "Stand spring y", "N/m", STIFFNESS, STAND_GROUP, "Spring of the stand in y."),
    p("stand.damping_y", "Stand damper y", "N·s/m", DAMPING, STAND_GROUP, "Damper of the stand in y."),
    p("stand.y0", "Stand start y", "m", STAND_START, STAND_GROUP, "Initial displacement of the stand in y."),
];

/// The main rotor: hub, hinges, controls, speed law and the shared blade.
pub const ROTOR: &[ParamInfo] = &[
    p("rotor.hub_height", "Hub height", "m", HUB_HEIGHT, ROTOR_GROUP, "Height of the hub above the fuselage CG (paper 000 Table 1)."),
    p("rotor.hub_mass", "Hub mass", "kg", MASS, ROTOR_GROUP, "Mass of the hub."),
    p("rotor.hub_inertia", "Hub inertia", "kg·m²", INERTIA, ROTOR_GROUP, "Polar moment of inertia of the hub (and the rotor-side drive) about the shaft."),
    p("rotor.hub_radius", "Hub radius", "m", HUB_RADIUS, ROTOR_GROUP, "Radius of the drawn hub (drawing only)."),
    p("rotor.hinge_offset", "Hinge offset e", "m", OFFSET, ROTOR_GROUP, "Distance from the shaft to the flap hinge."),
    p("rotor.lag_offset", "Lag-hinge offset", "m", OFFSET, ROTOR_GROUP, "Distance from the flap hinge out to the lag hinge."),
    p("rotor.flap.stiffness", "Flap spring", "N·m/rad", STIFFNESS, ROTOR_GROUP, "Spring of the flap hinge."),
    p("rotor.flap.damping", "Flap damper", "N·m·s/rad", DAMPING, ROTOR_GROUP, "Viscous damper of the flap hinge."),
    p("rotor.flap.stop_stiffness", "Flap stop spring", "N·m/rad", STIFFNESS, ROTOR_GROUP, "Penalty stiffness of the flap hinge's stops (when given)."),
    p("rotor.flap.stop_damping", "Flap stop damper", "N·m·s/rad", DAMPING, ROTOR_GROUP, "Penalty damping of the flap hinge's stops."),
    p("rotor.lag.stiffness", "Lag spring", "N·m/rad", STIFFNESS, ROTOR_GROUP, "Spring of the lag hinge."),
    p("rotor.lag.damping", "Lag damper", "N·m·s/rad", DAMPING, ROTOR_GROUP, "Viscous damper of the lag hinge."),
    p("rotor.lag.stop_stiffness", "Lag stop spring", "N·m/rad", STIFFNESS, ROTOR_GROUP, "Penalty stiffness of the lag hinge's stops (when given)."),
    p("rotor.lag.stop_damping", "Lag stop damper", "N·m·s/rad", DAMPING, ROTOR_GROUP, "Penalty damping of the lag hinge's stops."),
    p("rotor.feather.stiffness", "Feather spring", "N·m/rad", STIFFNESS, ROTOR_GROUP, "Spring of the feather hinge: the pitch link."),
    p("rotor.feather.damping", "Feather damper", "N·m·s/rad", DAMPING, ROTOR_GROUP, "Viscous damper of the feather hinge."),
    p("rotor.feather.stop_stiffness", "Feather stop spring", "N·m/rad", STIFFNESS, ROTOR_GROUP, "Penalty stiffness of the feather hinge's stops (when given)."),
    p("rotor.feather.stop_damping", "Feather stop damper", "N·m·s/rad", DAMPING, ROTOR_GROUP, "Penalty damping of the feather hinge's stops."),
    p("rotor.collective", "Collective pitch", "rad", PITCH, ROTOR_GROUP, "Collective pitch command of the blades."),
    p("rotor.delta3", "Pitch-flap coupling δ3", "rad", DELTA3, ROTOR_GROUP, "Pitch-flap coupling angle (needs free flap and feather hinges)."),
    p("rotor.speed.omega0", "Rotor speed at t = 0", "rad/s", MAIN_SPEED, ROTOR_GROUP, "Rotor speed at the start of the run."),
    p("rotor.speed.alpha", "Spin-up rate α", "rad/s²", ALPHA, ROTOR_GROUP, "Ramp rate of the speed reference (mode \"ramp\")."),
    p("rotor.speed.omega_set", "Rotor speed Ω", "rad/s", MAIN_SPEED, ROTOR_GROUP, "Speed the reference ramps to and holds."),
    p("rotor.speed.kp", "Speed PID kp", "N·m·s/rad", GAIN, ROTOR_GROUP, "Proportional gain of the drive's speed PID (torque between support and hub)."),
    p("rotor.speed.ki", "Speed PID ki", "N·m/rad", GAIN, ROTOR_GROUP, "Integral gain of the speed PID."),
    p("rotor.speed.kd", "Speed PID kd", "N·m·s²/rad", GAIN, ROTOR_GROUP, "Derivative gain of the speed PID."),
    p("rotor.speed.tau_d", "Speed PID filter", "s", TAU_D, ROTOR_GROUP, "Time constant of the speed PID's derivative filter."),
    p("rotor.speed.torque_limit", "Drive torque limit", "N·m", TORQUE, ROTOR_GROUP, "Largest drive torque the speed PID may apply."),
    p("rotor.blade_count", "Blades", "blades", COUNT, ROTOR_GROUP, "Number of blades."),
    p("rotor.blade.mass", "Blade mass", "kg", BLADE_MASS, ROTOR_GROUP, "Mass of each blade (per-blade overrides in blades.N)."),
    p("rotor.blade.length", "Blade length", "m", BLADE_LENGTH, ROTOR_GROUP, "Length of the drawn blade from its root (drawing only)."),
    p("rotor.blade.chord", "Blade chord", "m", CHORD, ROTOR_GROUP, "Chord of the drawn blade (drawing only)."),
    p("rotor.blade.cg_radius", "Blade CG radius", "m", BLADE_LENGTH, ROTOR_GROUP, "Distance from the last hinge to the blade's CG."),
    p("rotor.blade.i_feather", "Blade feather inertia", "kg·m²", BLADE_INERTIA, ROTOR_GROUP, "Moment of inertia about the blade's span axis, at its CG."),
    p("rotor.blade.i_flap", "Blade flap inertia", "kg·m²", BLADE_INERTIA, ROTOR_GROUP, "Moment of inertia about the blade's chord axis, at its CG."),
    p("rotor.blade.i_lag", "Blade lag inertia", "kg·m²", BLADE_INERTIA, ROTOR_GROUP, "Moment of inertia about the blade's normal axis, at its CG."),
    p("rotor.blade.flap0", "Initial flap", "rad", INITIAL_ANGLE, ROTOR_GROUP, "Flap angle of every blade at t = 0."),
    p("rotor.blade.lag0", "Initial lag", "rad", INITIAL_ANGLE, ROTOR_GROUP, "Lag angle of every blade at t = 0."),
];

/// The main rotor's hinge stops: optional, checked when given.
pub const ROTOR_STOPS: &[ParamInfo] = &[
    p("rotor.flap.lower", "Flap lower stop", "rad", ANGLE, ROTOR_GROUP, "Lower stop of the flap hinge (optional)."),
    p("rotor.flap.upper", "Flap upper stop", "rad", ANGLE, ROTOR_GROUP, "Upper stop of the flap hinge (optional)."),
    p("rotor.lag.lower", "Lag lower stop", "rad", ANGLE, ROTOR_GROUP, "Lower stop of the lag hinge (optional)."),
    p("rotor.lag.upper", "Lag upper stop", "rad", ANGLE, ROTOR_GROUP, "Upper stop of the lag hinge (optional)."),
    p("rotor.feather.lower", "Feather lower stop", "rad", ANGLE, ROTOR_GROUP, "Lower stop of the feather hinge (optional)."),
    p("rotor.feather.upper", "Feather upper stop", "rad", ANGLE, ROTOR_GROUP, "Upper stop of the feather hinge (optional)."),
];

/// The tail rotor's speed law: checked with the tail rotor off too, so that no NaN or 1e300 stays in a link.
pub const TAIL_SPEED: &[ParamInfo] = &[
    p("tail_rotor.speed.omega0", "Tail speed at t = 0", "rad/s", TAIL_SPEED, TAIL_GROUP, "Rotor speed at the start of the run."),
    p("tail_rotor.speed.alpha", "Tail spin-up rate", "rad/s²", ALPHA, TAIL_GROUP, "Ramp rate of the speed reference (mode \"ramp\")."),
    p("tail_rotor.speed.omega_set", "Tail speed set-point", "rad/s", TAIL_SPEED, TAIL_GROUP, "Speed the reference ramps to and holds."),
    p("tail_rotor.speed.kp", "Speed PID kp", "N·m·s/rad", GAIN, TAIL_GROUP, "Proportional gain of the drive's speed PID (torque between support and hub)."),
    p("tail_rotor.speed.ki", "Speed PID ki", "N·m/rad", GAIN, TAIL_GROUP, "Integral gain of the speed PID."),
    p("tail_rotor.speed.kd", "Speed PID kd", "N·m·s²/rad", GAIN, TAIL_GROUP, "Derivative gain of the speed PID."),
    p("tail_rotor.speed.tau_d", "Speed PID filter", "s", TAU_D, TAIL_GROUP, "Time constant of the speed PID's derivative filter."),
    p("tail_rotor.speed.torque_limit", "Drive torque limit", "N·m", TORQUE, TAIL_GROUP, "Largest drive torque the speed PID may apply."),
];

/// The tail rotor: checked when `tail_rotor.enabled`.
pub const TAIL: &[ParamInfo] = &[
    p("tail_rotor.gearing", "Tail gearing", "–", GEARING, TAIL_GROUP, "Tail-to-main speed ratio (paper 000 Table 1: 5.25)."),
    p("tail_rotor.x", "Tail hub x", "m", POSITION, TAIL_GROUP, "Tail hub position from the CG, body x (negative behind)."),
    p("tail_rotor.y", "Tail hub y", "m", POSITION, TAIL_GROUP, "Tail hub position, body y (the shaft points along +y)."),
    p("tail_rotor.z", "Tail hub z", "m", POSITION, TAIL_GROUP, "Tail hub position, body z."),
    p("tail_rotor.hub_mass", "Tail hub mass", "kg", MASS, TAIL_GROUP, "Mass of the tail hub."),
    p("tail_rotor.hub_inertia", "Tail hub inertia", "kg·m²", INERTIA, TAIL_GROUP, "Polar moment of inertia of the tail hub about its shaft."),
    p("tail_rotor.hub_radius", "Tail hub radius", "m", HUB_RADIUS, TAIL_GROUP, "Radius of the drawn tail hub (drawing only)."),
    p("tail_rotor.hinge_offset", "Tail hinge offset", "m", OFFSET, TAIL_GROUP, "Distance from the tail shaft to the flap hinge."),
    p("tail_rotor.flap.stiffness", "Tail flap spring", "N·m/rad", STIFFNESS, TAIL_GROUP, "Spring of the tail flap hinge."),
    p("tail_rotor.flap.damping", "Tail flap damper", "N·m·s/rad", DAMPING, TAIL_GROUP, "Viscous damper of the tail flap hinge."),
    p("tail_rotor.flap.stop_stiffness", "Tail flap stop spring", "N·m/rad", STIFFNESS, TAIL_GROUP, "Penalty stiffness of the tail flap hinge's stops (when given)."),
    p("tail_rotor.flap.stop_damping", "Tail flap stop damper", "N·m·s/rad", DAMPING, TAIL_GROUP, "Penalty damping of the tail flap hinge's stops."),
    p("tail_rotor.feather.stiffness", "Tail feather spring", "N·m/rad", STIFFNESS, TAIL_GROUP, "Spring of the tail feather hinge: its pitch link."),
    p("tail_rotor.feather.damping", "Tail feather damper", "N·m·s/rad", DAMPING, TAIL_GROUP, "Viscous damper of the tail feather hinge."),
    p("tail_rotor.feather.stop_stiffness", "Tail feather stop spring", "N·m/rad", STIFFNESS, TAIL_GROUP, "Penalty stiffness of the tail feather hinge's stops (when given)."),
    p("tail_rotor.feather.stop_damping", "Tail feather stop damper", "N·m·s/rad", DAMPING, TAIL_GROUP, "Penalty damping of the tail feather hinge's stops."),
    p("tail_rotor.collective", "Tail collective", "rad", PITCH, TAIL_GROUP, "Collective pitch of the tail blades."),
    p("tail_rotor.delta3", "Tail δ3", "rad", DELTA3, TAIL_GROUP, "Pitch-flap coupling of the tail rotor."),
    p("tail_rotor.blade_count", "Tail blades", "blades", COUNT, TAIL_GROUP, "Number of blades."),
    p("tail_rotor.blade.mass", "Tail blade mass", "kg", BLADE_MASS, TAIL_GROUP, "Mass of each blade (per-blade overrides in blades.N)."),
    p("tail_rotor.blade.length", "Tail blade length", "m", BLADE_LENGTH, TAIL_GROUP, "Length of the drawn blade from its root (drawing only)."),
    p("tail_rotor.blade.chord", "Tail blade chord", "m", CHORD, TAIL_GROUP, "Chord of the drawn blade (drawing only)."),
    p("tail_rotor.blade.cg_radius", "Tail blade CG radius", "m", BLADE_LENGTH, TAIL_GROUP, "Distance from the last hinge to the blade's CG."),
    p("tail_rotor.blade.i_feather", "Tail blade feather inertia", "kg·m²", BLADE_INERTIA, TAIL_GROUP, "Moment of inertia about the blade's span axis, at its CG."),
    p("tail_rotor.blade.i_flap", "Tail blade flap inertia", "kg·m²", BLADE_INERTIA, TAIL_GROUP, "Moment of inertia about the blade's chord axis, at its CG."),
    p("tail_rotor.blade.i_lag", "Tail blade lag inertia", "kg·m²", BLADE_INERTIA, TAIL_GROUP, "Moment of inertia about the blade's normal axis, at its CG."),
    p("tail_rotor.blade.flap0", "Tail initial flap", "rad", INITIAL_ANGLE, TAIL_GROUP, "Flap angle of every blade at t = 0."),
    p("tail_rotor.blade.lag0", "Tail initial lag", "rad", INITIAL_ANGLE, TAIL_GROUP, "Lag angle at t = 0 (unused: the tail blades have no lag hinge)."),
];

/// The tail rotor's hinge stops: optional, checked when given with the tail rotor on.
pub const TAIL_STOPS: &[ParamInfo] = &[
    p("tail_rotor.flap.lower", "Tail flap lower stop", "rad", ANGLE, TAIL_GROUP, "Lower stop of the tail flap hinge (optional)."),
    p("tail_rotor.flap.upper", "Tail flap upper stop", "rad", ANGLE, TAIL_GROUP, "Upper stop of the tail flap hinge (optional)."),
    p("tail_rotor.feather.lower", "Tail feather lower stop", "rad", ANGLE, TAIL_GROUP, "Lower stop of the tail feather hinge (optional)."),
    p("tail_rotor.feather.upper", "Tail feather upper stop", "rad", ANGLE, TAIL_GROUP, "Upper stop of the tail feather hinge (optional)."),
];

/// Per-blade overrides, relative to `rotor.blades.N.` (and `tail_rotor.blades.N.`, whose lag fields are unused): optional, checked when given.
pub const BLADE_OVERRIDES: &[ParamInfo] = &[
    p("mass", "Blade mass", "kg", BLADE_MASS, BLADES_GROUP, "This blade's mass."),
    p("cg_radius", "Blade CG radius", "m", BLADE_LENGTH, BLADES_GROUP, "This blade's CG radius from its last hinge."),
    p("i_feather", "Blade feather inertia", "kg·m²", BLADE_INERTIA, BLADES_GROUP, "This blade's feather inertia at its CG."),
    p("i_flap", "Blade flap inertia", "kg·m²", BLADE_INERTIA, BLADES_GROUP, "This blade's flap inertia at its CG."),
    p("i_lag", "Blade lag inertia", "kg·m²", BLADE_INERTIA, BLADES_GROUP, "This blade's lag inertia at its CG."),
    p("flap0", "Initial flap", "rad", INITIAL_ANGLE, BLADES_GROUP, "This blade's flap angle at t = 0."),
    p("lag0", "Initial lag", "rad", INITIAL_ANGLE, BLADES_GROUP, "This blade's lag angle at t = 0."),
    p("pitch", "Pitch offset", "rad", PITCH, BLADES_GROUP, "This blade's pitch offset from the collective (a mistracked blade)."),
    p("flap_stiffness", "Flap spring", "N·m/rad", STIFFNESS, BLADES_GROUP, "This blade's flap spring."),
    p("flap_damping", "Flap damper", "N·m·s/rad", DAMPING, BLADES_GROUP, "This blade's flap damper."),
    p("lag_stiffness", "Lag spring", "N·m/rad", STIFFNESS, BLADES_GROUP, "This blade's lag spring."),
    p("lag_damping", "Lag damper", "N·m·s/rad", DAMPING, BLADES_GROUP, "This blade's lag damper (0 switches it off)."),
    p("flap_lower", "Flap lower stop", "rad", ANGLE, BLADES_GROUP, "This blade's lower flap stop."),
    p("flap_upper", "Flap upper stop", "rad", ANGLE, BLADES_GROUP, "This blade's upper flap stop."),
    p("lag_lower", "Lag lower stop", "rad", ANGLE, BLADES_GROUP, "This blade's lower lag stop."),
    p("lag_upper", "Lag upper stop", "rad", ANGLE, BLADES_GROUP, "This blade's upper lag stop."),
];

/// Every table with the condition it applies under, in the order validation checks them.
pub const TABLES: &[(&str, &[ParamInfo])] = &[
    ("always", FUSELAGE),
    ("on a stand (fuselage.mount = \"stand\")", STAND),
    ("always", ROTOR),
    ("when given", ROTOR_STOPS),
    ("always", TAIL_SPEED),
    ("with the tail rotor on (tail_rotor.enabled = true)", TAIL),
    ("when given, with the tail rotor on", TAIL_STOPS),
    ("when given, per blade: rotor.blades.N.KEY and tail_rotor.blades.N.KEY", BLADE_OVERRIDES),
];
