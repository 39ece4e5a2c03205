//! The page as plain data: no `web_sys`, no `js_sys`, no DOM. Every module
//! here is tested natively.
//!
//! [`state`] holds the page state, its messages and `update`; the feature
//! modules hold what a feature computes or says ([`overlay`], [`design`],
//! [`design_form`], [`path_lab`], [`tour`], [`glossary`], [`readouts`]); [`wire`] is what
//! crosses to the web workers; [`gesture`] turns pointer events into
//! selections, drags and pinches; [`panels`] builds the panels' scenes and
//! draws them on any plotters backend.

pub mod class_map;
pub mod class_panel;
pub mod dealer;
pub mod design;
pub mod design_form;
pub mod general_panels;
pub mod gesture;
pub mod glossary;
pub mod hash;
pub mod joint_stops;
pub mod legends;
pub mod map_axes;
pub mod map_base;
pub mod overlay;
pub mod panels;
pub mod path_lab;
pub mod readouts;
pub mod robot_edit;
pub mod section_view;
pub mod selection;
pub mod state;
pub mod tour;
pub mod wire;
