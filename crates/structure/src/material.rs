//! Linear isotropic elastic material.

use crate::error::{invalid, StructureError};

/// Linear isotropic elastic material of one element group.
///
/// Units are whatever the caller uses consistently (the project works dimensionless,
/// docs/PHYSICS.md, "Units and scales").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// Density, > 0.
    pub rho: f64,
    /// Young's modulus, > 0.
    pub e: f64,
    /// Poisson's ratio, in (-1, 0.5).
    pub nu: f64,
}

/// Largest ratio of Lame's first parameter to the shear modulus: the element integration adds
/// lambda's volumetric term and mu's deviatoric term into one matrix, and the deviatoric part
/// must stay above rounding (the same 1e9 as the moduli of one wall, `fmu::rules::MODULUS`).
pub const MAX_LAMBDA_OVER_MU: f64 = 1e9;

/// The Poisson's ratio at [`MAX_LAMBDA_OVER_MU`]: nu = R / (2 (R + 1)).
pub const NU_MAX: f64 = 0.4999999995;

impl Material {
    /// Build and validate a material.
    pub fn new(rho: f64, e: f64, nu: f64) -> Result<Self, StructureError> {
        let m = Self { rho, e, nu };
        m.validate("material")?;
        Ok(m)
    }

    /// Check the ranges; `name` prefixes the parameter names in the message.
    pub fn validate(&self, name: &str) -> Result<(), StructureError> {
        if !(self.rho.is_finite() && self.rho > 0.0) {
            return Err(invalid(format!("{name}.rho"), self.rho, "> 0 and finite"));
        }
        self.validate_elastic(name)
    }

    /// The elastic constants' part of [`Material::validate`] (for a material whose density is
    /// given elsewhere or not needed).
    pub fn validate_elastic(&self, name: &str) -> Result<(), StructureError> {
        if !(self.e.is_finite() && self.e > 0.0) {
            return Err(invalid(format!("{name}.e"), self.e, "> 0 and finite"));
        }
        if !(self.nu.is_finite() && self.nu > -1.0 && self.nu < 0.5) {
            return Err(invalid(format!("{name}.nu"), self.nu, "in (-1, 0.5)"));
        }
        if self.lambda() > MAX_LAMBDA_OVER_MU * self.mu() {
            return Err(invalid(
                format!("{name}.nu"),
                self.nu,
                &format!(
                    "at most {NU_MAX} (lambda / mu = 2 nu / (1 - 2 nu) at most \
                     {MAX_LAMBDA_OVER_MU:e}: each element sums its volumetric term, lambda, and \
                     its shear term, mu, into one stiffness; beyond, the shear part is lost to \
                     rounding and the stiffness is no longer positive definite)"
                ),
            ));
        }
        Ok(())
    }

    /// Lame's first parameter.
    pub fn lambda(&self) -> f64 {
        self.e * self.nu / ((1.0 + self.nu) * (1.0 - 2.0 * self.nu))
    }

    /// Shear modulus.
    pub fn mu(&self) -> f64 {
        self.e / (2.0 * (1.0 + self.nu))
    }

    /// Bulk modulus.
    pub fn bulk(&self) -> f64 {
        self.e / (3.0 * (1.0 - 2.0 * self.nu))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_bad_values_with_named_message() {
        let e = Material::new(1.0, 1.0, 0.5).unwrap_err().to_string();
        assert!(
            e.contains("material.nu") && e.contains("0.5") && e.contains("(-1, 0.5)"),
            "{e}"
        );
        let e = Material::new(1.0, -2.0, 0.3).unwrap_err().to_string();
        assert!(e.contains("material.e") && e.contains("-2"), "{e}");
        let e = Material::new(0.0, 1.0, 0.3).unwrap_err().to_string();
        assert!(e.contains("material.rho"), "{e}");
        assert!(Material::new(1.0, 1.0, -1.0).is_err());
        assert!(Material::new(1.0, f64::NAN, 0.0).is_err());
        assert!(Material::new(1.0, 1.0, 0.499).is_ok());
        // nearly incompressible: refused at the bound the element integration allows, with it
        // (0.4999999999 passed and failed in the factorisation, "matrix not positive definite")
        let e = Material::new(1.0, 1.0, 0.4999999999)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("material.nu") && e.contains("at most 0.4999999995"),
            "{e}"
        );
        assert!(Material::new(1.0, 1.0, 0.499999999).is_ok());
        let r = MAX_LAMBDA_OVER_MU;
        assert!((NU_MAX - r / (2.0 * (r + 1.0))).abs() < 1e-15);
    }
}
