//! The browser glue: everything that touches the DOM. Events become
//! messages ([`events`]), [`app`] runs them through the model's `update` and
//! applies the result, [`view`] writes the DOM and draws the canvases,
//! [`export`] makes downloads. No state changes here outside `update`.

pub mod app;
pub mod canvas;
pub mod dom;
pub mod events;
pub(crate) mod export;
pub mod install;
pub mod text_canvas;
pub(crate) mod url;
pub mod view;
pub(crate) mod warm;
