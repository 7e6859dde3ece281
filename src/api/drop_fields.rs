//! The drop routes' fields that take one of several shapes (`camera`: true, false or an
//! object; `air`: a name or a fluid; `target`: a name or a plate whose `type` is a name or
//! an elastic body), deserialized straight from the request's bytes into types, so that
//! every field is read with the body's own rules (whole numbers written `139.0` count,
//! unknown fields are refused at their pointer).

use serde::de::{self, Deserializer, MapAccess, Visitor};
use serde::{Deserialize, de::value::MapAccessDeserializer};
use std::fmt;

/// `camera`: `true` (the default camera), `false` (none) or the camera's settings.
#[derive(Clone, Copy, Debug)]
pub enum CameraChoice {
    /// `true` or `false`.
    On(bool),
    /// An object.
    Spec(CameraSpec),
}

/// `air`: `"air"`, `"vacuum"` or a fluid of the user's own.
#[derive(Clone, Copy, Debug)]
pub enum AirChoice {
    /// The library's air at 25 °C.
    Air,
    /// No fluid.
    Vacuum,
    /// A fluid of the user's own.
    Fluid(FluidSpec),
}

/// A fluid of the user's own.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FluidSpec {
    /// Density, kg/m³.
    pub density_kg_m3: f64,
    /// Dynamic viscosity, Pa·s.
    pub viscosity_pa_s: f64,
}

/// `target`: a name (the plate's type) or the plate.
#[derive(Clone, Copy, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TargetSpec {
    /// `steel` (default), `rigid` or an elastic body.
    #[serde(rename = "type")]
    pub kind: Option<PlateKind>,
    /// Inclination of the plate, degrees (default 0).
    pub inclination_deg: Option<f64>,
    /// Thickness, m (default the library's).
    pub thickness_m: Option<f64>,
    /// Width, m (default the library's).
    pub width_m: Option<f64>,
}

/// The plate's material.
#[derive(Clone, Copy, Debug)]
pub enum PlateKind {
    /// The rig's hardened steel plate.
    Steel,
    /// A rigid plate.
    Rigid,
    /// An elastic body of the user's own.
    Elastic(ElasticPlateSpec),
}

/// An elastic plate of the user's own.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ElasticPlateSpec {
    /// Young's modulus, Pa.
    pub youngs_modulus_pa: f64,
    /// Poisson's ratio.
    pub poisson_ratio: f64,
    /// Density, kg/m³.
    pub density_kg_m3: f64,
}

/// A `Deserialize` for a field that is a name, a boolean or an object.
macro_rules! name_or_object {
    ($ty:ty, $expecting:literal, names: { $($name:literal => $value:expr),* $(,)? }, object: |$m:ident| $object:expr, bool: $bool:expr) => {
        impl<'de> Deserialize<'de> for $ty {
            fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                struct V;
                impl<'de> Visitor<'de> for V {
                    type Value = $ty;
                    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                        f.write_str($expecting)
                    }
                    fn visit_str<E: de::Error>(self, s: &str) -> Result<$ty, E> {
                        match s {
                            $($name => Ok($value),)*
                            _ => Err(E::invalid_value(de::Unexpected::Str(s), &self)),
                        }
                    }
                    fn visit_bool<E: de::Error>(self, b: bool) -> Result<$ty, E> {
                        let f: fn(bool) -> Option<$ty> = $bool;
                        f(b).ok_or_else(|| E::invalid_type(de::Unexpected::Bool(b), &self))
                    }
                    fn visit_map<A: MapAccess<'de>>(self, $m: A) -> Result<$ty, A::Error> {
                        $object
                    }
                }
                d.deserialize_any(V)
            }
        }
    };
}

name_or_object!(
    CameraChoice,
    "an object, true or false",
    names: {},
    object: |m| CameraSpec::deserialize(MapAccessDeserializer::new(m)).map(CameraChoice::Spec),
    bool: |b| Some(CameraChoice::On(b))
);

name_or_object!(
    AirChoice,
    "\"air\", \"vacuum\" or an object with density_kg_m3 and viscosity_pa_s",
    names: { "air" => AirChoice::Air, "vacuum" => AirChoice::Vacuum },
    object: |m| FluidSpec::deserialize(MapAccessDeserializer::new(m)).map(AirChoice::Fluid),
    bool: |_| None
);

name_or_object!(
    PlateKind,
    "\"steel\", \"rigid\" or an elastic body object",
    names: { "steel" => PlateKind::Steel, "rigid" => PlateKind::Rigid },
    object: |m| ElasticPlateSpec::deserialize(MapAccessDeserializer::new(m)).map(PlateKind::Elastic),
    bool: |_| None
);

/// `target` as a name or an object.
#[derive(Clone, Copy, Debug)]
pub struct Target(pub TargetSpec);

name_or_object!(
    Target,
    "an object or \"steel\"/\"rigid\"",
    names: {
        "steel" => Target(TargetSpec { kind: Some(PlateKind::Steel), ..TargetSpec::default() }),
        "rigid" => Target(TargetSpec { kind: Some(PlateKind::Rigid), ..TargetSpec::default() }),
    },
    object: |m| TargetSpec::deserialize(MapAccessDeserializer::new(m)).map(Target),
    bool: |_| None
);

/// The camera of a request.
#[derive(Clone, Copy, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CameraSpec {
    /// Frames per second (default 4000).
    pub fps: Option<f64>,
    /// Width, px (default 512).
    pub width_px: Option<u64>,
    /// Height, px (default 256).
    pub height_px: Option<u64>,
    /// Pixel size in the object plane, m (default 60 µm).
    pub pixel_size_m: Option<f64>,
    /// Where the impact point is in the frame.
    pub field_of_view: Option<FieldOfView>,
    /// Exposure, s (default 10 µs).
    pub exposure_s: Option<f64>,
    /// Sensor noise, grey levels (default 2).
    pub noise: Option<f64>,
    /// Seed of the noise and the trigger phase (default 1).
    pub seed: Option<u64>,
    /// A marker on the granule (default true).
    pub marker: Option<bool>,
    /// Frames per fit on each side of the impact (default: 2.5 ms of flight, 10 frames at
    /// 4000 fps).
    pub fit_frames: Option<usize>,
    /// Film only this many frames on each side of the impact (default: every frame in
    /// the field of view).
    pub frames_around_impact: Option<usize>,
}

/// The image position of the impact point.
#[derive(Clone, Copy, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FieldOfView {
    /// Column, px (default: the middle).
    pub target_column_px: Option<f64>,
    /// Row, px (default: 85 % of the height, the plate in the lower part).
    pub target_row_px: Option<f64>,
}
