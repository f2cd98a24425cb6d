#![forbid(unsafe_code)]
//! placeholder
pub mod elliptic;
pub mod geometry;
pub mod kernel;
pub mod bem;
pub mod linalg;
pub mod quadrature;
