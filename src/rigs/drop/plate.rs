//! The target plate of the free-fall rig: its material (the rig's hardened steel, a rigid
//! wall or another elastic body), its inclination for oblique impacts, its size, and the
//! elastic-wave criteria of Eqs. 51–52.
//!
//! The plate's surface passes through the lab origin. Inclined by Θ, its outward normal
//! is n = (sin Θ, cos Θ) and the down-slope tangent t = (cos Θ, −sin Θ); a granule
//! falling vertically meets it at the impact angle Θ from the normal and slides towards
//! +x.

use crate::contact::geometry::ElasticBody;
use crate::impact::effects::Wall;
use crate::math::Real;

/// The plate's material.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PlateMaterial {
    /// E2 → ∞ (no compliance, no waves).
    Rigid,
    /// An elastic plate with its density (the rig's steel by default).
    Elastic {
        /// E2 and ν2.
        body: ElasticBody,
        /// ρ2, kg/m³.
        density: Real,
    },
}

/// The target plate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plate {
    /// Material.
    pub material: PlateMaterial,
    /// Inclination Θ, rad.
    pub inclination: Real,
    /// Thickness δ, m.
    pub thickness: Real,
    /// Width and length B, m.
    pub width: Real,
}

pub use crate::impact::effects::WaveCheck;

impl Plate {
    /// Outward unit normal n, lab frame.
    pub fn normal(&self) -> [Real; 2] {
        [self.inclination.sin(), self.inclination.cos()]
    }

    /// Down-slope unit tangent t, lab frame.
    pub fn tangent(&self) -> [Real; 2] {
        [self.inclination.cos(), -self.inclination.sin()]
    }

    /// Distance from a sphere of radius `radius` centred at `p` to the plate surface
    /// (negative in contact), m.
    pub fn gap(&self, p: [Real; 2], radius: Real) -> Real {
        let n = self.normal();
        n[0] * p[0] + n[1] * p[1] - radius
    }

    /// (normal, tangential) components of a lab vector.
    pub fn components(&self, v: [Real; 2]) -> (Real, Real) {
        let (n, t) = (self.normal(), self.tangent());
        (n[0] * v[0] + n[1] * v[1], t[0] * v[0] + t[1] * v[1])
    }

    /// The lab vector of (normal, tangential) components.
    pub fn lab(&self, normal: Real, tangential: Real) -> [Real; 2] {
        let (n, t) = (self.normal(), self.tangent());
        [normal * n[0] + tangential * t[0], normal * n[1] + tangential * t[1]]
    }

    /// The wave criteria for a contact lasting `contact_time` (s); `None` for a rigid
    /// plate.
    pub fn wave_check(&self, contact_time: Real) -> Option<WaveCheck> {
        self.wall().map(|w| w.wave_check(contact_time))
    }

    /// The plate as an elastic target of finite size; `None` for a rigid plate.
    pub fn wall(&self) -> Option<Wall> {
        match self.material {
            PlateMaterial::Elastic { body, density } => Some(Wall {
                body,
                density,
                thickness: self.thickness,
                width: self.width,
            }),
            PlateMaterial::Rigid => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal_and_tangent_are_an_orthonormal_frame() {
        let p = Plate {
            material: PlateMaterial::Rigid,
            inclination: 0.6,
            thickness: 0.03,
            width: 0.21,
        };
        let (n, t) = (p.normal(), p.tangent());
        assert!((n[0] * t[0] + n[1] * t[1]).abs() < 1e-15);
        assert!((n[0].hypot(n[1]) - 1.0).abs() < 1e-15);
        // a vertical fall hits at the inclination from the normal, sliding down-slope
        let (vn, vt) = p.components([0.0, -1.0]);
        assert!((vn + 0.6f64.cos()).abs() < 1e-15 && (vt - 0.6f64.sin()).abs() < 1e-15);
        let back = p.lab(vn, vt);
        assert!(back[0].abs() < 1e-15 && (back[1] + 1.0).abs() < 1e-15);
    }
}
