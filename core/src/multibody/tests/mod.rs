//! Tests of the multibody engine against closed-form results and independent algorithms.

mod common;
mod cpu_dispatch;
mod cross_check;
mod held_configuration;
mod pendulum;
mod reactions;
mod rigid_body;
mod singular;
mod spring_mass;
mod system;
