//! Geometry of one vocal fold's coronal (x–y) section: the three layer curves.
//!
//! Coordinates (PARAMETERS.md): x runs inferior → superior (the flow direction),
//! y is the medial–lateral distance from the glottal midline. A fold occupies
//! `medial(x) ≤ y ≤ depth` for `0 ≤ x ≤ thickness`.

mod polyp;
mod profile;

pub use polyp::{closest_approach_x, PlacedPolyp, Polyp};

pub use profile::{
    LayerProfile, PolyPiece, ProfileError, DEFAULT_PROFILE_JSON, LOWER_CONSTRICTION_PROFILE_JSON,
    PARABOLIC_PROFILE_JSON,
};
