#![forbid(unsafe_code)]
//! placeholder
pub mod elliptic;
pub mod kernel;
pub mod quadrature;
