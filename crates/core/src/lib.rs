//! # ortho3r-core
//!
//! Kinematics, singularities, workspace topology, classification and
//! performance indices of 3R orthogonal positioning manipulators (three
//! revolute joints, successive axes at right angles, no offset on the third
//! link), after Baili, Chablat and Wenger.
//!
//! A manipulator is a point `(d3, d4, r2)` with all lengths normalised by
//! `d2 = 1` ([`params::Manipulator`]). Angles are radians everywhere.
//!
//! ```
//! use ortho3r_core::{classify::classify, params::Manipulator, topology::geometry};
//! let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
//! assert_eq!(classify(&man).wt.label(), "WT3");
//! let g = geometry(&man);
//! assert_eq!((g.cusps, g.nodes, g.aspects), (4, 0, 2));
//! ```
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod classify;
pub mod design;
pub mod error;
pub mod general;
pub mod indices;
pub mod kinematics;
pub mod limits;
pub mod maps;
pub mod math;
#[cfg(feature = "nalgebra")]
pub mod na;
pub mod params;
pub mod path;
pub mod posture;
pub mod robot;
pub mod singular;
pub mod topology;

pub use error::{Error, Result};
pub use params::Manipulator;
pub use robot::Robot;

/// The README's Rust example, compiled and run as a doc test.
#[doc = include_str!("../../../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
