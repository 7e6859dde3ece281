//! Numerical building blocks of the physics core: quadrature and root finding.
//! The impact engine adds its integrators and event location here.

pub mod budget;
pub mod cumulative;
pub mod gauss_legendre;
pub mod least_squares;
pub mod ode;
pub mod optimize;
pub mod quadrature;
pub mod random;
pub mod roots;
pub mod special;
