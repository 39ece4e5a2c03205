//! Small numerical tools the science is built on: angles on the circle, 1-D
//! root finding on samples, quadrature rules, the symmetric 3 × 3 eigen
//! solver and a union–find. Nothing here knows about manipulators.

pub mod angle;
pub mod eigen;
pub(crate) mod periodic;
pub mod quadrature;
pub(crate) mod roots;
pub(crate) mod unionfind;
